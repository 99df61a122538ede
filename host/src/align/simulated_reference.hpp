// A reference on its own clock made from a recording's truth columns, for the tests and the bench
// (docs/align.md "Simulated check"). The reference clock runs t_ref = (1 + skew) t_imu + offset; it
// samples at its own rate with sampling-instant jitter, and stamps each sample exactly on its clock:
//   tau_k = tau_start + k / rate_hz + jitter N(0, jitter_s^2)   (s, reference clock)
//   t_k   = (tau_k - offset) / (1 + skew)                       (s, IMU clock)
//   gx..gz = R_ref (true_g(t_k)) + N(0, noise^2)   (rad/s; R_ref: the reference's frame from the IMU's)
//   ax..az = R_ref (true_a(t_k)) + N(0, accel_noise^2)   (m/s^2, when with_accel)
// true_*(t_k) is the natural cubic spline of the recording's truth columns (cubic_spline.hpp: at a
// 200 Hz IMU rate and motion below 3 Hz its error is below 1e-6 rad/s). The reference starts
// `start_trim` s after the IMU's first sample and ends `end_trim` s before its last.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "io/recording.hpp"

namespace imucal::host::align {

struct SimulatedClock {
  double offset_s = 0.0, skew = 0.0;  // s, dimensionless
  double rate_hz = 100.0, jitter_s = 0.0;
  double noise = 0.0, accel_noise = 0.0;    // rad/s, m/s^2 (white, per sample)
  double start_trim = 0.0, end_trim = 0.0;  // s
  bool with_accel = false;
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  // R_ref: IMU frame -> reference frame
  std::uint64_t seed = 1;
};

// imu: t and true_gx..true_gz (and true_ax..true_az with with_accel). The result has t, gx..gz
// (and ax..az): a `--reference` csv once written.
Recording simulated_reference(const Recording& imu, const SimulatedClock& clock);

}  // namespace imucal::host::align
