#include "train/trainer.hpp"

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "calib/truth_calibration.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"
#include "train/early_stopping.hpp"
#include "train/epoch_optimiser.hpp"
#include "train/initial_weights.hpp"
#include "train/objective.hpp"

namespace imucal::host::train {

namespace {

// training "calibration": "none", "fit" (against the truth columns) or a CAL.json path.
Calibration training_calibration(const TrainConfig& cfg, const std::vector<Recording>& recs) {
  if (cfg.calibration == "none") return Calibration{};
  if (cfg.calibration == "fit") return calib::fit_truth_calibration(recs, cfg.source);
  return read_calibration(resolve_path(cfg, cfg.calibration));
}

// The sensor id (the first recording's metadata, else the calibration's) and the sample rate
// (training.rate_hz, else the first recording's metadata; else see train_network), also recorded
// in the calibration.
void identify_sensor(const TrainConfig& cfg, const std::vector<Recording>& recs, TrainResult& r) {
  const auto& meta = recs.front().metadata;
  if (meta.count("sensor_id"))
    r.sensor_id = meta.at("sensor_id");
  else
    r.sensor_id = r.calibration.sensor_id;
  if (cfg.rate_hz > 0)
    r.rate_hz = cfg.rate_hz;
  else if (meta.count("rate_hz"))
    r.rate_hz = std::stod(meta.at("rate_hz"));
  r.calibration.sensor_id = r.sensor_id;
  r.calibration.rate_hz = r.rate_hz;
}

}  // namespace

TrainResult train_network(const TrainConfig& cfg, const std::vector<Recording>& recs,
                          const TrainHooks& hooks) {
  if (recs.empty()) throw InputError(cfg.source + ": 'data.train' names no recordings");
  TrainResult r;
  r.calibration = training_calibration(cfg, recs);
  identify_sensor(cfg, recs, r);
  r.net = initial_network(cfg);
  TrainingObjective objective(cfg, recs, r.calibration, r.net);
  if (r.rate_hz <= 0) {  // from the first recording's time steps
    const Eigen::VectorXd& dt = objective.series().front().dt;
    if (dt.size() > 1) r.rate_hz = (dt.size() - 1) / dt.tail(dt.size() - 1).sum();
  }
  r.train_samples = objective.samples(Part::kTrain);
  r.validation_samples = objective.samples(Part::kValidation);
  r.test_samples = objective.samples(Part::kTest);
  if (!cfg.init_from.empty()) load_init_from(cfg, r.net, objective.normalisation());

  EarlyStopping stopping(objective.has(Part::kValidation), cfg.validation_patience,
                         objective.evaluate(r.net, Part::kValidation).first, r.net.params);
  const auto optimiser = make_epoch_optimiser(cfg, r.net.n_params());
  r.stop_reason = "max_epochs";
  for (int epoch = 1; epoch <= cfg.max_epochs; ++epoch) {
    EpochLog log = optimiser->run_epoch(epoch, r.net, objective, hooks.on_batch);
    std::tie(log.validation_loss, log.validation_rmse) = objective.evaluate(r.net, Part::kValidation);
    r.history.push_back(log);
    if (hooks.on_epoch) hooks.on_epoch(log);
    if (!std::isfinite(log.train_loss)) {
      throw InputError(cfg.source + ": the training loss became non-finite at epoch " +
                       std::to_string(epoch));
    }
    if (stopping.stop_after(log, r.net.params)) {
      r.stop_reason = "validation_patience";
      break;
    }
    if (!optimiser->stop_reason().empty()) {
      r.stop_reason = optimiser->stop_reason();
      break;
    }
  }
  r.net.params = stopping.best_weights();
  r.best_epoch = stopping.best_epoch();
  r.norm = objective.normalisation();
  std::tie(r.test_loss, r.test_rmse) = objective.evaluate(r.net, Part::kTest);
  return r;
}

TrainResult train_from_config(const TrainConfig& cfg, const TrainHooks& hooks) {
  std::vector<Recording> recs;
  CsvReadOptions csv;
  csv.allow_non_finite = true;  // NaN truth = masked rows (`imucal truth`), skipped by the dataset
  for (const auto& f : cfg.train_files) {
    recs.push_back(read_csv(resolve_path(cfg, f), csv));
    for (const char* c : kSampleColumns) {  // only the truth may be masked
      if (!recs.back().has(c)) continue;
      const std::vector<double>& x = recs.back().col(c);
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i]))
          throw InputError(where(recs.back().source, recs.back().line_of(i)) + "column '" + c +
                           "': value is not finite (only truth columns may be NaN)");
      }
    }
  }
  return train_network(cfg, recs, hooks);
}

}  // namespace imucal::host::train
