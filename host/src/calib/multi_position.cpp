#include "calib/multi_position.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

#include "calib/block_excess.hpp"

#include "calib/multi_position_accel.hpp"
#include "calib/multi_position_direction_noise.hpp"
#include "calib/multi_position_gyro.hpp"
#include "calib/multi_position_motions.hpp"
#include "calib/multi_position_quality.hpp"
#include "calib/multi_position_threshold.hpp"
#include "calib/session_flicker.hpp"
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

  AccelResult accel = fit_accel_with_sigma(res.poses, opt.gravity, choice.fit);
  // A slow offset common to all poses (flicker, drift) leaves no residual but moves b_a one to one:
  // its variance, the initial period's correlated excess, is added to b_a's.
  const StaticPose& init = res.poses.front();
  for (int i = 0; i < 3; ++i) {
    res.accel_common_excess(i) =
        std::max(0.0, block_excess(rec.col(kAccelColumns[std::size_t(i)]), init.begin, init.end));
    const double s = accel.estimate.bias_sigma(i);
    accel.estimate.bias_sigma(i) = std::sqrt(s * s + res.accel_common_excess(i));
  }
  for (std::size_t i = 0; i < res.poses.size(); ++i) res.poses[i].gravity_dir = accel.dirs[i];
  res.geometry_condition = pose_geometry_condition(accel.dirs);
  res.accel = accel.estimate;
  res.accel_residual_rms = accel.residual_rms;

  res.gyro_flicker = session_flicker(rec, res.poses);
  const std::vector<Motion> motions = motions_between_poses(rec, res.poses);
  const GyroResult gyro = fit_gyro(rec.source, init, motions, res.gyro_flicker.prior, res.gyro_flicker.c,
                                   direction_sensitivity(res.poses, accel.fit));
  res.gyro = gyro.estimate;
  res.gyro_residual_rms = gyro.residual_rms;
  res.gyro_correlated_residuals = gyro.correlated_residuals;
  res.gyro_white_share = gyro.white_share;
  const double rest_s = init.t_end - init.t_start;
  if (rest_s < kMinRestForBiasSigmaS) {
    char buf[640];
    std::snprintf(
        buf, sizeof buf,
        "initial rest %.3g s is shorter than %.0f s: the flicker (bias instability) level in the "
        "gyro bias 1-sigma rests on %.2g degrees of freedom (the fewest of the axes, "
        "quality.gyro.bias_prior.flicker_c_dof; 0 where it is not resolved from the white noise; "
        "~9 at 120 s on a simulated MPU-6050), so the "
        "1-sigma is widened for that level's own scatter and the bias is less certain than a "
        "longer rest makes it; for the next session, hold the sensor still for >= %.0f s before the "
        "first turn (and give that as --init-static); a larger --init-static on this recording "
        "would run into its motion",
        rest_s, kMinRestForBiasSigmaS, res.gyro_flicker.c_dof.minCoeff(), kMinRestForBiasSigmaS);
    res.rest_warning = buf;
  }

  const int dof = 2 * static_cast<int>(motions.size()) - 12;
  if (dof < kMinGyroResidualDof) {
    char buf[480];
    std::snprintf(buf, sizeof buf,
                  "%zu motions leave %d degrees of freedom in the gyro fit's direction residual (12 "
                  "parameters, 2 per motion; %d or more wanted): the split of that residual into white "
                  "and correlated noise (white_share %.2f), and so the gyro 1-sigmas, rest on a handful "
                  "of numbers; record %d or more poses",
                  motions.size(), dof, kMinGyroResidualDof, res.gyro_white_share,
                  (kMinGyroResidualDof + 12) / 2 + 1);
    res.dof_warning = buf;
  }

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
