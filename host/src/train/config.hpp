// The `imucal train` configuration (docs/training.md): which recordings, which
// calibration, which target, the network and the training options of thesis Tables 5.3, 5.5, 5.6
// and 5.8 under MATLAB's names in snake_case. Relative paths are relative to the config file.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "imucal/blob_layout.hpp"
#include "io/channels.hpp"
#include "io/readers/read_recording.hpp"
#include "train/loss.hpp"

namespace imucal::host::train {

struct LayerConfig {
  LayerType type = LayerType::kDense;
  int size = 0;                               // dense "out" / lstm "hidden_size"
  Activation activation = Activation::kNone;  // dense only
  double dropout = -1.0;                      // < 0: training.dropout (hidden layers only)
};

enum class TargetKind { kRate, kAngle };
enum class Optimizer { kAdam, kLm };

struct TrainConfig {
  std::string source;  // the config file, for messages
  std::string base_dir;
  // data
  std::vector<std::string> train_files;                          // all formats but imutk
  std::vector<std::pair<std::string, std::string>> imutk_files;  // imutk: {acc, gyro} per recording
  std::string format = "csv";                                    // any of readers::format_names()
  readers::ReadOptions read;  // data.gyro_units, accel_units, *_counts_per_*, rate_hz, column_names
  // "none", "fit" (least squares against the truth columns) or a CAL.json path
  std::string calibration = "none";
  // target
  TargetKind target = TargetKind::kRate;
  std::vector<std::string> target_columns;        // rate: one per output, e.g. true_gx true_gy true_gz
  std::string angle_column = kTrueHeadingColumn;  // angle: the heading, rad
  std::string angle_axis = kGyroColumns[2];       // angle: the output whose integral is the heading (gz)
  std::string mask = "auto";  // angle: "auto" (label if present, else still target), "label", "still", "none"
  double still_threshold = 1e-3;  // rad/s: |d theta/dt| below this is a held angle ("still")
  int mask_margin = 0;            // samples dropped at each edge of a held-angle segment
  // model
  std::vector<std::string> inputs;
  std::vector<std::string> outputs;
  NnMode mode = NnMode::kResidual;
  std::vector<LayerConfig> layers;
  // training options
  Optimizer optimizer = Optimizer::kAdam;
  int max_epochs = 30;
  int mini_batch_size = 32;    // windows per mini-batch (samples for dense-only nets)
  int sequence_length = 1000;  // samples per BPTT window (1 for dense-only nets)
  double initial_learn_rate = 0.001;
  bool piecewise = false;  // learn_rate_schedule "piecewise"
  double learn_rate_drop_factor = 0.1;
  int learn_rate_drop_period = 10;
  double dropout = 0.0;
  LossKind loss = LossKind::kMse;
  std::vector<double> split = {0.8, 0.2};  // train, validation[, test]: contiguous blocks
  int split_blocks = 1;                    // each recording cut into this many chunks, each split
  int validation_patience = 6;             // epochs without improvement; 0 = no early stopping
  std::uint64_t seed = 1;
  std::string init_from;  // model JSON whose weights and normalisation start training
  bool shuffle = true;    // shuffle windows every epoch
  bool stateful = false;  // LSTM state carried across consecutive windows
  double l2_regularization = 0.0;
  double gradient_threshold = 0.0;  // 0: no clipping
  int warmup = 0;                   // samples at each window start left out of the loss
  double mu = 1e-3, mu_dec = 0.1, mu_inc = 10.0, mu_max = 1e10;  // Levenberg-Marquardt
  std::string log;        // CSV log path; "" = MODEL.train.csv beside MODEL.json
  double rate_hz = 0.0;   // 0: from the recordings
  int sample_stride = 1;  // dense-only rate targets: every k-th sample of each part
};

// Throws InputError "CFG: 'training.max_epochs' must be ..." on any defect or unknown key.
TrainConfig parse_train_config(const nlohmann::json& j, const std::string& source);
TrainConfig read_train_config(const std::string& path);
std::string resolve_path(const TrainConfig& c, const std::string& path);

}  // namespace imucal::host::train
