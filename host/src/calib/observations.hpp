// Poses: the segments of one label pooled (sample-weighted mean, pooled within-segment variance),
// each with the true input the sensors saw (thesis Eq. 3.7, extended to rates and Earth rate):
//   static a_up / a_down (s = +1 / -1):  f = s g e_a              w = s Omega_v e_a (+ horizontal)
//   rot_a_ccw / rot_a_cw (r = +1 / -1):  f = u g e_a              w = (r K + u Omega_v) e_a
//   the same about a horizontal axis:    f unused (accel_usable)  w = r K e_a
// u = sign of the measured accel along the rotation axis (a vertical turntable axis). About a
// horizontal axis (segments.hpp, whole turns counted on gravity) gravity and the Earth rate normal
// to the axis average out; the Earth rate along it depends on the axis' unknown heading (at most
// Omega cos(lat), 10 deg/h at 48 deg) and is not modelled: (ccw - cw) / 2K (scale, misalignment)
// cancels it, an lsq gyro bias can take up part of it.
// Rate check: the segment's gyro mean along its axis minus the gyro bias of the nearest static
// segments before and after it in the same file (a cheap part's bias, 20 deg/s, is a third of
// 1 rad/s) must be within rate_tolerance of K, else an error naming the segment, the raw and the
// corrected rate and the flags to change (--rate-ref, and --rate-tolerance with a value that passes
// it where the scale error that needs is at most kPlausibleScaleError; beyond, no sensor's: the
// labels are wrong, and the message says so). Segments of one rotation label must turn at one rate:
// their corrected rates may differ by at most kSameLabelRateSpread, else an error naming the
// slowest and the fastest (several rates under one label, which a --rate-tolerance near 1 let
// through before, pooled into one pose at the mean rate: gyro scale 40 % off with a small residual).
// Omega_v = Omega sin(lat) (site.hpp, 0 without a latitude). The horizontal Earth rate averages out
// over a rotation about the vertical; in a static pose it depends on the unknown heading, so when
// the Earth rate is modelled a static pose only constrains the gyro row of its vertical axis.
// Units: m/s^2 and rad/s.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "calib/segments.hpp"
#include "calib/site.hpp"

namespace imucal::host::calib {

inline constexpr double kPlausibleScaleError = 0.2;   // a gyro's scale error a --rate-tolerance may cover
inline constexpr double kSameLabelRateSpread = 0.02;  // segments of one label: largest / smallest rate - 1
// With temperature terms: a cheap gyro's scale tempco (800 ppm/K) over a 100 K chamber run is 8 %.
inline constexpr double kSameLabelRateSpreadTemperature = 0.1;

// One segment of a pose, where it lies in its recording (flicker_kernel.hpp).
struct PoseWindow {
  std::size_t file = 0;
  double t_start = 0.0, t_end = 0.0;  // s
  double samples = 0.0;
};

struct Pose {
  SegmentLabel label;
  std::size_t samples = 0;
  std::size_t segments = 0;
  Eigen::Vector3d gyro_mean = Eigen::Vector3d::Zero();   // rad/s
  Eigen::Vector3d gyro_var = Eigen::Vector3d::Zero();    // per-sample variance, (rad/s)^2
  Eigen::Vector3d accel_mean = Eigen::Vector3d::Zero();  // m/s^2
  Eigen::Vector3d accel_var = Eigen::Vector3d::Zero();   // (m/s^2)^2
  // Variance of the pose mean beyond white noise (correlated_noise.hpp; 0 until it is added):
  // var(mean) = var / samples + excess, (rad/s)^2 and (m/s^2)^2.
  Eigen::Vector3d gyro_excess = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_excess = Eigen::Vector3d::Zero();
  std::vector<std::pair<std::size_t, double>> file_share;  // (recording, fraction of the samples)
  // Its segments and the recordings' excess c (correlated_noise.hpp), for the flicker in a
  // difference of two pose means (flicker_kernel.hpp); empty / 0 until the excess is added.
  std::vector<PoseWindow> windows;
  Eigen::Vector3d gyro_flicker_c = Eigen::Vector3d::Zero();         // (rad/s)^2
  Eigen::Vector3d accel_flicker_c = Eigen::Vector3d::Zero();        // (m/s^2)^2
  Eigen::Vector3d gyro_flicker_c_sigma = Eigen::Vector3d::Zero();   // c's 1-sigma, (rad/s)^2
  Eigen::Vector3d accel_flicker_c_sigma = Eigen::Vector3d::Zero();  // (m/s^2)^2
  // The bias's rate random walk (random_walk_noise.hpp; empty / 0 unless CalibrateOptions gives K):
  // cov(mean_this, mean_q) = K^2 walk_kernel[q.index] per axis.
  std::size_t index = 0;                                  // position in the pose vector
  std::vector<double> walk_kernel;                        // G(this, q) over every pose q, s
  Eigen::Vector3d gyro_walk2 = Eigen::Vector3d::Zero();   // K^2, (rad/s)^2 / s
  Eigen::Vector3d accel_walk2 = Eigen::Vector3d::Zero();  // (m/s^2)^2 / s
  Eigen::Vector3d gyro_truth = Eigen::Vector3d::Zero();   // rad/s
  Eigen::Vector3d accel_truth = Eigen::Vector3d::Zero();  // m/s^2
  std::array<bool, 3> gyro_row_usable{{true, true, true}};
  bool accel_usable = true;  // false when a segment's axis is horizontal
};

// Pools by label (in the order x_up .. z_down, rot_x_ccw .. rot_z_cw). Throws InputError naming the
// file when a rotation is not about the vertical, its rate is not within rate_tolerance of K, or
// a static pose's |accel| is not within 10 % of g, or the segments of one rotation label differ in
// rate by more than rate_spread (kSameLabelRateSpread; calibrate widens it to
// kSameLabelRateSpreadTemperature with --temp-degree, whose recordings differ by the scale's tempco).
std::vector<Pose> make_poses(const std::vector<Segment>& segs, const Site& site, double rate_ref,
                             double rate_tolerance = 0.05, double rate_spread = kSameLabelRateSpread);

const Pose* find_pose(const std::vector<Pose>& poses, const SegmentLabel& label);

// "no y_down segment found: add a pose with -Y up" (one clause per missing label, "; " joined);
// empty when none is missing.
std::string missing_labels(const std::vector<Pose>& poses, const std::vector<SegmentLabel>& wanted);

}  // namespace imucal::host::calib
