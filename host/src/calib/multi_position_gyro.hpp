// The gyro half of the multi-position calibration (multi_position.hpp; Tedaldi 2014, imu_tk):
//   w = C_g (y - b_g), C_g full (9 parameters), in the accel frame (the poses' gravity_dir).
//   minimise sum_p |u_p+1 - R_p^T u_p|^2 over the motions (multi_position_motions.hpp)
//            + |(b_g - gbar_0) / sigma_0|^2,
// the prior from the initial static pose: gbar_0 its gyro mean, sigma_0 = sqrt(var / n + c F_s + the
// term for c's own scatter) its standard error about the mean bias over the rest of the session (c the
// flicker's Allan level, F_s the flicker kernel's factor of the rest against the rest of the session:
// session_flicker.hpp; at least 1e-9
// (|gbar_0| + 1e-6)), so b_g is fitted and bounded. Start: C_g = s D, D = diag of signs, s = 10^e for e in
// -9..3 step 0.05, the pair with the least motion_cost. Two passes: the first (unit weights) gives the
// direction residual's variance s^2 = SSR / (2 N - 12) (2 dof per motion: the difference of two unit vectors
// lies in the tangent plane; 12 parameters), the second divides each direction residual by s; then every
// residual is in units of its own 1-sigma and ceres::Covariance is the 1-sigma as is (scaling the whole
// covariance by s^2 instead, as before, shrank the prior's part: a bias sigma ~100x too small),
// plus a slow bias offset common to all motions (flicker over the session, variance c = the
// flicker's Allan level, invisible in the direction residuals' scatter and moving b_g like a
// shift of every motion's rates): cov += K diag(c) K^T, K = H^-1 J_m^T J_m,b (the fit's response
// to that shift; H = J^T J of the standardised residuals, J_m the motions' rows, J_m,b their b_g
// columns); propagated to M_g = C_g^-1 (inverse_sigma.hpp). C_g's own covariance, where the
// motions carry their directions' sensitivities (multi_position_direction_noise.hpp), is instead
// the sandwich H^-1 (w J_m^T J_m + J_0^T J_0 + J_m^T S J_m) H^-1 (J_0 the prior's rows): S the
// standardised residuals' covariance from the accel noise in the directions (consecutive motions
// share a pose, all share the accel fit) and from the flicker's bias offset of each motion
// against the initial rest (flicker_offsets.hpp; its common part is the offset above), w the
// residual variance they leave to independent noise (1 - tr((I - P) S) / (2 N - 12), P the hat
// matrix of J_m). H^-1 alone took all of s^2 as independent per motion: on the simulated
// MPU-6050 its misalignment 1-sigma was ~1.25x too small once the motions no longer missed the
// turns' leaked ends (docs/calibration.md). b_g's 1-sigma is unchanged. Units: b_g the recording's
// gyro units, C_g rad/s per unit, residuals dimensionless ("rad").
// The start-value scan itself: multi_position_gyro_start.hpp (exact, best-first); the direction
// residual's Jacobian: multi_position_direction_jacobian.hpp (written out, one pass per motion).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "calib/linear_fit.hpp"
#include "calib/multi_position_motions.hpp"
#include "calib/static_detector.hpp"

namespace imucal::host::calib {

struct GyroBiasPrior {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();         // gbar_0
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero();        // sigma_0 (white + correlated excess)
  Eigen::Vector3d sigma_white = Eigen::Vector3d::Zero();  // sqrt(var / n), white noise only
};

struct GyroResult {
  SensorEstimate estimate;     // M_g = C_g^-1, b_g and their 1-sigma
  double residual_rms = 0.0;   // sqrt(motion_cost / 3 N), rad
  std::size_t motions = 0;     // N
  std::size_t iterations = 0;  // Levenberg-Marquardt iterations
  GyroBiasPrior prior;
  double direction_sigma = 0.0;  // s, the 1-sigma of one direction residual component (pass 1)
  Eigen::Vector3d turned = Eigen::Vector3d::Zero();  // turned_about_axes at the fit, rad
  std::string turn_advice;                           // the axes turned too little about (empty: none)
  bool common_offset_added = false;   // the sigmas include the session's common slow offset (see above)
  bool correlated_residuals = false;  // C_g's covariance is the sandwich with the residuals' correlations
  double white_share = 1.0;           // w of that sandwich: the residuals' variance left independent
};

// Throws InputError naming `source` when the gyro is not observable (fewer than 4 motions, no
// covariance, a non-finite M), with the axes to turn about.
// prior_excess: the initial pose mean's variance beyond white noise about the mean bias over the
// rest of the session (session_flicker.hpp: c F_s), per axis; common_excess: the variance c of the slow
// offset common to every motion (the flicker's Allan level), per axis.
// direction_sensitivity: D_p of every pose (multi_position_direction_noise.hpp; motion p runs
// from pose p to p + 1); empty: C_g's covariance is H^-1 plus the common offset.
GyroResult fit_gyro(const std::string& source, const StaticPose& initial, const std::vector<Motion>& motions,
                    const Eigen::Vector3d& prior_excess = Eigen::Vector3d::Zero(),
                    const Eigen::Vector3d& common_excess = Eigen::Vector3d::Zero(),
                    const std::vector<Eigen::MatrixXd>& direction_sensitivity = {});

}  // namespace imucal::host::calib
