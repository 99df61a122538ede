#include "calib/multi_position.hpp"

#include <utility>

#include "calib/multi_position_accel.hpp"
#include "calib/multi_position_gyro.hpp"
#include "calib/multi_position_motions.hpp"
#include "calib/multi_position_quality.hpp"
#include "calib/multi_position_threshold.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"

namespace imucal::host::calib {

MultiPositionResult calibrate_multi_position(const Recording& rec, const MultiPositionOptions& opt) {
  rec.require(time_and_sensor_columns());
  if (!(opt.gravity > 0)) throw InputError(rec.source + ": gravity must be positive");
  const StaticNoise noise = static_noise(rec, opt.detect);
  MultiPositionResult res;

  ThresholdChoice choice = choose_threshold(rec, noise, opt);
  res.search = std::move(choice.search);
  res.poses = std::move(choice.poses);
  res.multiplier = choice.multiplier;
  res.threshold = choice.threshold;
  res.warning = std::move(choice.warning);

  const AccelResult accel = fit_accel_with_sigma(res.poses, opt.gravity, choice.fit);
  for (std::size_t i = 0; i < res.poses.size(); ++i) res.poses[i].gravity_dir = accel.dirs[i];
  res.geometry_condition = pose_geometry_condition(accel.dirs);
  res.accel = accel.estimate;
  res.accel_residual_rms = accel.residual_rms;

  const GyroResult gyro = fit_gyro(rec.source, res.poses.front(), motions_between_poses(rec, res.poses));
  res.gyro = gyro.estimate;
  res.gyro_residual_rms = gyro.residual_rms;

  Calibration& cal = res.calibration;
  cal.accel.matrix = res.accel.matrix;
  cal.accel.bias = res.accel.bias;
  cal.gyro.matrix = res.gyro.matrix;
  cal.gyro.bias = res.gyro.bias;
  cal.accel.units = rec.metadata_or("accel_units", "m/s2");
  cal.gyro.units = rec.metadata_or("gyro_units", "rad/s");
  cal.sensor_id = rec.metadata_or("sensor_id", "unknown");
  const auto& t = rec.col("t");
  if (t.size() > 1) cal.rate_hz = double(t.size() - 1) / (t.back() - t.front());
  cal.quality = multi_position_quality(opt, noise, res, accel, gyro);
  return res;
}

}  // namespace imucal::host::calib
