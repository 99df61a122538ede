// Training data: recordings -> classical correction (Eq. 2.13/2.14: f = M_a^-1 (f^ - b_a),
// w = M_g^-1 (w^ - b_g - G f)) -> the network's inputs and targets, split into contiguous blocks
// (MATLAB's divideblock: each recording's first fraction trains, the next validates, the last
// tests), cut into windows of sequence_length samples, z-scored with statistics of the training
// blocks only. Units: inputs as in recordings (rad/s, m/s^2, deg C), angles rad, dt s.
// In network space (the targets the loss compares with, per output k):
//   residual: t_k = (true_k - corrected_k - mean_k) / std_k     replace: t_k = (true_k - mean_k) / std_k
// and a network output v maps back to  corrected_k [residual only] + mean_k + std_k v_k.
// Angle target: the rate statistics come from the heading's central difference d theta / dt.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "io/recording.hpp"
#include "model/calibration.hpp"
#include "train/config.hpp"

namespace imucal::host::train {

struct Series {
  std::string source;
  Eigen::MatrixXd x;       // n_in x N, corrected inputs
  Eigen::MatrixXd base;    // n_out x N, corrected output channels (the residual's base)
  Eigen::MatrixXd target;  // n_out x N: rate target, or the heading's derivative (angle), rad/s
  Eigen::VectorXd theta;   // angle target: heading, rad (empty for rate)
  Eigen::VectorXd dt;      // t_k - t_{k-1}, s; dt(0) = 0
  Eigen::VectorXd mask;    // 1 where the sample counts in the loss
};

struct Normalisation {
  Eigen::VectorXd in_mean, in_std, out_mean, out_std;
};

struct Window {
  std::size_t series = 0;
  Eigen::Index start = 0;
  Eigen::Index len = 0;
};

// windows[0] train, [1] validation, [2] test (empty when the split has fewer parts).
struct Windows {
  std::vector<Window> part[3];
};

// One mini-batch in the network's column order (t*B + b); padded steps have mask 0 and dt 0.
struct Batch {
  int T = 0, B = 0;
  Eigen::MatrixXd x;       // normalised inputs
  Eigen::MatrixXd target;  // normalised rate target
  Eigen::MatrixXd base;    // corrected outputs (physical)
  Eigen::VectorXd theta, dt, mask;
};

Series build_series(const Recording& rec, const Calibration& cal, const TrainConfig& cfg);
// blocks > 1: every recording is first cut into `blocks` equal chunks and each chunk is split, so
// validation and test interleave with training (e.g. every step level of a step-rates run seen).
Windows split_windows(const std::vector<Series>& series, const std::vector<double>& split,
                      int sequence_length, int blocks = 1);
Normalisation fit_normalisation(const std::vector<Series>& series, const std::vector<Window>& train,
                                const TrainConfig& cfg);
Batch make_batch(const std::vector<Series>& series, const std::vector<Window>& windows, std::size_t first,
                 std::size_t count, int T, const Normalisation& norm, const TrainConfig& cfg);

}  // namespace imucal::host::train
