// `imucal train --config CFG.json -o MODEL.json [--log LOG.csv] [--quiet]`: trains the network
// correction (host/src/train/, docs/training.md) and writes MODEL.json (`imucal.model`
// version 1) and, when the network fits the runtime's capacity, its blob MODEL.bin beside it.
// A CSV log (epoch, learn_rate, train_loss, train_rmse, validation_loss, validation_rmse) goes to
// --log, else training.log, else MODEL.train.csv. A progress bar is drawn only on a terminal.
// -o (and MODEL.bin) are opened before the training, so an unwritable path fails at once; the log
// is removed when the command fails or is interrupted (SIGINT/SIGTERM: io/temp_cleanup.hpp).
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/input_flags.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/temp_cleanup.hpp"
#include "model/blob_file.hpp"
#include "train/epoch_csv_log.hpp"
#include "train/model_export.hpp"
#include "train/progress_bar.hpp"
#include "train/trainer.hpp"

namespace imucal::host {
namespace {

struct TrainArgs {
  std::string config, output, log;
  bool quiet = false;
  InputFlags in;
};

// The input flags override the config's data keys (docs/training.md).
void apply_input_flags(const InputFlags& f, train::TrainConfig& cfg) {
  const readers::ReadOptions ro = read_options(f);
  if (f.format_given()) cfg.format = f.format;
  if (f.imutk_files_given()) {
    if (f.acc.empty() || f.gyro.empty()) throw InputError("train: --acc and --gyro go together (imutk)");
    cfg.format = "imutk";
    cfg.imutk_files = {{f.acc, f.gyro}};
  }
  if (cfg.format == "imutk" && cfg.imutk_files.empty()) {
    throw InputError(
        cfg.source +
        ": --format imutk needs --acc FILE --gyro FILE, or data.train entries {\"acc\": ..., \"gyro\": ...}");
  }
  if (f.units_given()) cfg.read.units = ro.units;
  if (f.rate_given()) {  // --rate: as on every command, checked against a file's own t
    cfg.read.rate_hz = ro.rate_hz;
    cfg.read.rate_for_untimed_only = false;
  }
  if (!f.column_names.empty()) cfg.read.column_names = f.column_names;
  cfg.read.time_scale = ro.time_scale;
  cfg.read.time_unit_given = ro.time_unit_given;
  cfg.read.warn = ro.warn;
}

std::string sibling(const std::string& path, const std::string& suffix) {
  std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

// The training log is removed again when the command fails or is interrupted: a log beside no
// model would pass for the record of one.
class LogOnSuccess {
 public:
  explicit LogOnSuccess(std::string path) : path_(std::move(path)), slot_(register_temp_file(path_)) {}
  ~LogOnSuccess() {
    if (!kept_) std::remove(path_.c_str());
    unregister_temp_file(slot_);
  }
  void keep() { kept_ = true; }

 private:
  std::string path_;
  int slot_;
  bool kept_ = false;
};

void run_train(const TrainArgs& a) {
  train::TrainConfig cfg = train::read_train_config(a.config);
  apply_input_flags(a.in, cfg);
  // Whether -o and the blob beside it can be written is found out now, not after the training:
  // their temporaries are opened here and renamed into place at the end.
  AtomicFile model_file(a.output);
  const std::string blob_path = sibling(a.output, ".bin");
  AtomicFile blob_file(blob_path);
  const std::string log_path = !a.log.empty()     ? a.log
                               : !cfg.log.empty() ? train::resolve_path(cfg, cfg.log)
                                                  : sibling(a.output, ".train.csv");
  train::EpochCsvLog log(log_path, cfg.outputs);
  LogOnSuccess log_guard(log_path);
  train::TrainHooks hooks;
  hooks.on_epoch = [&](const train::EpochLog& e) { log.on_epoch(e); };
  std::optional<train::ProgressBar> bar;
  const bool tty = ::isatty(::fileno(stdout)) != 0;
  if (tty && !a.quiet) {
    bar.emplace(stdout, cfg.max_epochs);
    hooks.on_batch = [&](const train::BatchProgress& p) { bar->on_batch(p); };
  }
  const train::TrainResult r = train::train_from_config(cfg, hooks);
  if (bar) bar->finish();
  log.close();
  const nlohmann::json j = train::to_model_json(r, cfg);
  model_file.write(j.dump(2) + "\n");
  std::string why, blob_note;
  const bool fits = train::fits_runtime(r, cfg, &why);
  std::vector<std::uint8_t> blob;
  if (fits) blob = encode_blob(*std::make_unique<Model>(train::to_model(r, cfg)));
  model_file.commit();
  log_guard.keep();
  if (fits) {
    blob_file.write(blob.data(), blob.size());
    blob_file.commit();
    blob_note = " + " + blob_path;
  } else {
    std::fprintf(stderr, "imucal train: warning: no blob written (%s)\n", why.c_str());
  }
  if (!a.quiet) {
    const train::EpochLog& b =
        r.best_epoch > 0 ? r.history[static_cast<std::size_t>(r.best_epoch - 1)] : r.history.front();
    const std::string best = r.best_epoch > 0 ? "best epoch " + std::to_string(r.best_epoch)
                                              : "kept the initial weights (no epoch improved validation)";
    const std::string test =
        std::isfinite(r.test_rmse) ? ", test rmse " + train::log_number(r.test_rmse) : "";
    std::printf("imucal train: %zu epochs (%s), %s: train rmse %.4g, validation rmse %s%s -> %s%s, log %s\n",
                r.history.size(), r.stop_reason.c_str(), best.c_str(), b.train_rmse,
                std::isfinite(b.validation_rmse) ? train::log_number(b.validation_rmse).c_str() : "-",
                test.c_str(), a.output.c_str(), blob_note.c_str(), log_path.c_str());
  }
}

}  // namespace

void register_train(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* cmd = app.add_subcommand(
      "train",
      "Train a neural-network correction (dense / LSTM layers; Adam with BPTT or Levenberg-Marquardt;\n"
      "rate or strapdown angle target; residual over the classical Eq. 2.14 or replace) from a config\n"
      "(docs/training.md). Writes MODEL.json and, within the runtime's capacity, MODEL.bin.\n"
      "The recordings (data.train) are read by the one reader: data.format and the unit keys of the\n"
      "config, overridden by --format, --gyro-units, ... (--acc/--gyro: one imutk recording instead\n"
      "of data.train). They need the truth columns the target names.");
  cmd->add_option("--config", args->config, "training config JSON")->required();
  cmd->add_option("-o,--output", args->output, "model JSON to write")->required();
  cmd->add_option("--log", args->log, "CSV training log (default: training.log, else MODEL.train.csv)");
  add_input_flags(cmd, args->in,
                  "sample rate of recordings without t, Hz (t = counter / rate or row / rate;\n"
                  "overrides data.rate_hz)");
  cmd->add_flag("-q,--quiet", args->quiet, "no progress bar or summary line");
  cmd->callback([args] { run_train(*args); });
}

}  // namespace imucal::host
