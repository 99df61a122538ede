// Multi-position calibration without external equipment (Tedaldi, Pretto, Menegatti, ICRA 2014;
// the imu_tk method), fitted with Ceres (Levenberg-Marquardt; the accel by autodiff through
// imucal::sensor_inverse of common/include/imucal/error_model.hpp, the gyro with its Jacobian
// written out: multi_position_direction_jacobian.hpp).
//   accel  f = C_a (y - b_a), C_a upper triangular (= imu_tk's T K: the gauge that fixes the
//          frame: body z along the accel z axis, y in the accel y-z plane). Over the static poses
//          (static_detector.hpp) minimise sum_p (g - |C_a (ybar_p - b_a)|)^2, 9 parameters, m/s^2.
//   gyro   w = C_g (y - b_g), C_g full (9), in the accel frame above. Between consecutive poses
//          p, p+1, integrate w over the motion (timestamps honoured: per sample step dt_k = t_k+1 -
//          t_k, rate (w_k + w_k+1)/2, q <- q (x) exp(w dt / 2)) to the rotation R_p (body at p+1 to
//          body at p) and minimise sum_p |u_p+1 - R_p^T u_p|^2, u = unit calibrated gravity of the
//          pose; plus a prior (b_g - gbar_0) / sigma_0 from the initial static period (its mean
//          and standard error), so b_g is fitted and bounded.
//   output measured = M true + b with M = C^-1 (error_model.hpp), in the recording's units
//          (counts: b in counts, M in counts per m/s^2 / per rad/s). Per-parameter 1-sigma from
//          ceres::Covariance: accel scaled by the residual variance SSR / (P - 9), b_a's variance
//          plus the initial period's correlated excess (block_excess.hpp: a slow offset common to
//          all poses leaves no residual); gyro with every residual standardised (two passes,
//          multi_position_gyro.hpp); propagated to M. What they do not cover: docs/calibration.md.
// The threshold multiplier k of the static detector is searched over `multipliers`: among the
// k whose poses number >= min_poses and whose gravity geometry has condition < condition_limit,
// the one with the smallest dof-corrected accel residual sqrt(SSR / (P - 9)) wins. When none
// qualifies, the best-conditioned k below condition_refuse is used with a warning in the quality
// notes naming the orientations to add; when none is below it (or too few poses), the error says
// which orientations to add ("add a pose with -Y up") instead of returning NaN.
// Parts: multi_position_threshold (the search), multi_position_accel, multi_position_motions (the
// integration between poses), multi_position_gyro (its start: multi_position_gyro_start),
// multi_position_quality (the CAL.json report).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "calib/linear_fit.hpp"
#include "calib/session_flicker.hpp"
#include "calib/static_detector.hpp"
#include "io/recording.hpp"
#include "model/calibration.hpp"
#include "model/earth.hpp"

namespace imucal::host::calib {

struct MultiPositionOptions {
  StaticDetectOptions detect;
  double gravity = kStandardGravity;  // m/s^2
  std::vector<double> multipliers = {1.5, 2, 3, 4, 5, 6, 7, 8, 9, 10, 12, 15, 20, 25, 30, 40, 50};
  std::size_t min_poses = 10;
  double condition_limit = 200.0;  // well conditioned below this (pose geometry, static_detector.hpp)
  double condition_refuse = 1e4;   // above this the fit is refused; between the two it runs with a warning
};

struct ThresholdTrial {
  double multiplier = 0, threshold = 0;
  std::size_t poses = 0;
  double condition = 0, residual_rms = 0, residual_dof_rms = 0;  // m/s^2
  bool usable = false;
};

struct MultiPositionResult {
  Calibration calibration;        // M, b, units, quality (filled)
  std::vector<StaticPose> poses;  // gravity_dir set (unit, calibrated frame)
  std::vector<ThresholdTrial> search;
  double multiplier = 0.0, threshold = 0.0;
  SensorEstimate accel, gyro;       // M, b and 1-sigma
  double accel_residual_rms = 0.0;  // m/s^2, over the poses
  double gyro_residual_rms = 0.0;   // rad (unit-vector difference), over the motions
  // C_g's covariance with the residuals' correlations (multi_position_gyro.hpp) and its w
  bool gyro_correlated_residuals = false;
  double gyro_white_share = 1.0;
  double geometry_condition = 0.0;
  Eigen::Vector3d accel_common_excess = Eigen::Vector3d::Zero();  // (m/s^2)^2, added to b_a's variance
  SessionFlicker gyro_flicker;  // the gyro's flicker over the session (its bias prior, session_flicker.hpp)
  std::string warning;          // ill-conditioned geometry: the orientations to add (empty: none)
  // The initial rest shorter than kMinRestForBiasSigmaS: what the gyro bias 1-sigma then misses
  // and what to record (empty: not shorter). See kMinRestForBiasSigmaS.
  std::string rest_warning;
  // Fewer than kMinGyroResidualDof degrees of freedom (2 motions - 12) in the gyro fit's
  // direction residual: what the gyro 1-sigmas then rest on and what to record (empty: enough).
  std::string dof_warning;
};

// The gyro fit's 12 parameters (C_g, b_g) against two direction components per motion: with fewer
// than this many residual degrees of freedom (fewer than 11 motions, 12 poses) the residual's
// split into white and correlated noise (white_share) and so the gyro 1-sigmas rest on a handful
// of numbers: on the real cuyo MPU-6050 session (9 motions, 6 degrees of freedom) they moved 0.6x-2.7x
// between the plain and the correlated covariance. MultiPositionResult::dof_warning (console and
// CAL.json notes).
inline constexpr int kMinGyroResidualDof = 10;

// The initial rest (s) below which the gyro bias 1-sigma rests on few degrees of freedom. b_g is
// set by the prior from the initial static period (multi_position_gyro.hpp), sigma_0^2 = W + c F_s
// + F_s^2 var(c) / (W + (c + sigma_c) F_s) (session_flicker.hpp): F_s carries the flicker over the
// session, c, the flicker's Allan level, comes from the rest's own blocks, ~4.5 degrees of freedom
// at 30 s on the simulated mpu6050 class (~9 at 120 s), and the last term pays for c's scatter. Measured with
// the full noise model (bench/sigma_coverage, 60 seeds, n = 180, mpu6050 class), within 1 / 2
// sigma: 67.2 % / 93.3 % at a 30 s rest (58.3 / 87.2 without the last term), 77.8 / 100 at 120 s
// (the simulator's flicker stops at 100 s, where the 1/f kernel of F_s goes on: 62.8 / 90.0 with
// --flicker-tau-max 1000). A rest shorter than this gets MultiPositionResult::rest_warning (console
// and CAL.json notes).
inline constexpr double kMinRestForBiasSigmaS = 100.0;

// Throws InputError naming the file (missing init static, too few or ill-placed poses with the
// orientations to add, no rotation about an axis).
MultiPositionResult calibrate_multi_position(const Recording& rec, const MultiPositionOptions& opt);

}  // namespace imucal::host::calib
