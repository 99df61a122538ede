#include "train/trainer.hpp"

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "calib/truth_calibration.hpp"
#include "io/channels.hpp"
#include "io/corrected_mark.hpp"
#include "io/errors.hpp"
#include "io/readers/read_recording.hpp"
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

// The calibration is in the units the recordings are held in: "none" and "fit" take them, a
// CAL.json in other units is refused (the network would correct the wrong numbers).
void match_recording_units(const TrainConfig& cfg, const Recording& rec, Calibration& cal) {
  const std::string g = rec.metadata_or("gyro_units", "rad/s"), a = rec.metadata_or("accel_units", "m/s2");
  if (cfg.calibration == "none" || cfg.calibration == "fit") {
    cal.gyro.units = g;
    cal.accel.units = a;
    return;
  }
  if (cal.gyro.units != g || cal.accel.units != a) {
    throw InputError(cfg.source + ": calibration " + cfg.calibration + " is in " + cal.gyro.units + ", " +
                     cal.accel.units + " but " + rec.source + " is held in " + g + ", " + a +
                     ": read the data in the calibration's units (data.gyro_units, data.accel_units, "
                     "data.*_counts_per_*) or calibrate in the data's");
  }
}

}  // namespace

TrainResult train_network(const TrainConfig& cfg, const std::vector<Recording>& recs,
                          const TrainHooks& hooks) {
  if (recs.empty()) throw InputError(cfg.source + ": 'data.train' names no recordings");
  TrainResult r;
  r.calibration = training_calibration(cfg, recs);
  match_recording_units(cfg, recs.front(), r.calibration);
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
    std::tie(log.validation_loss, log.validation_rmse) =
        objective.evaluate(r.net, Part::kValidation, &log.validation_rmse_outputs);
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

std::vector<Recording> read_training_recordings(const TrainConfig& cfg) {
  readers::ReadOptions ro = cfg.read;
  if (!ro.rate_hz && cfg.rate_hz > 0) {  // training.rate_hz: for recordings without t
    ro.rate_hz = cfg.rate_hz;
    ro.rate_for_untimed_only = true;
  }
  ro.allow_non_finite = true;  // NaN truth = masked rows (`imucal truth`), skipped by the dataset
  std::vector<Recording> recs;
  if (cfg.format == "imutk") {
    for (const auto& [acc, gyro] : cfg.imutk_files) {
      ro.acc_path = resolve_path(cfg, acc);
      ro.gyro_path = resolve_path(cfg, gyro);
      recs.push_back(readers::read_recording("imutk", "", ro));
    }
  } else {
    for (const auto& f : cfg.train_files)
      recs.push_back(readers::read_recording(cfg.format, resolve_path(cfg, f), ro));
  }
  for (const Recording& rec : recs) {
    refuse_corrected_input(rec, "train");
    for (const char* c : kSampleColumns) {  // only the truth may be masked
      if (!rec.has(c)) continue;
      const std::vector<double>& x = rec.col(c);
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i]))
          throw InputError(where(rec.source, rec.line_of(i)) + "column '" + c +
                           "': value is not finite (only truth columns may be NaN)");
      }
    }
    for (const char* key : {"gyro_units", "accel_units"}) {
      if (rec.metadata_or(key, "") != recs.front().metadata_or(key, "")) {
        throw InputError(rec.source + ": " + key + " " + rec.metadata_or(key, "?") + ", but " +
                         recs.front().source + " is in " + recs.front().metadata_or(key, "?") +
                         ": train on recordings held in the same units (data.gyro_units, data.accel_units)");
      }
    }
  }
  return recs;
}

TrainResult train_from_config(const TrainConfig& cfg, const TrainHooks& hooks) {
  return train_network(cfg, read_training_recordings(cfg), hooks);
}

}  // namespace imucal::host::train
