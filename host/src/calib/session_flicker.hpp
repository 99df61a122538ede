// The flicker (bias instability) in the multi-position gyro bias prior, over the session.
// The fit takes b_g constant over the session and b_g follows the initial rest's mean gbar_0
// (multi_position_gyro.hpp), then applies it to the motions that follow, so its 1-sigma is that of
// gbar_0 about the mean bias over the rest of the session:
//   var(gbar_0 - bbar_after) = var / n_0 + c F_s,
//   F_s = (k(R, R) - 2 k(R, A) + k(A, A)) / (2 ln 2),  R = [t_0, t_1] the rest, A = [t_1, t_end]
// under flicker's generalised covariance -h ln|t - s| (flicker_kernel.hpp, h = c / (2 ln 2); k the
// window kernel; the difference of two window means, exact for 1/f). A 30 s rest before 195 s of
// poses and turns gives F_s = 2.45 (the rest's own block excess, what the prior had before, is
// F = 1: the wander slower than a quarter of the rest was missing); R and A of equal length give 2.
// c, the flicker's Allan level, from the rest cut into 4, 8 and 16 blocks, every adjacent pair
//   E[(m_j - m_l)^2] = w_j + w_l + c F_jl,   w = d^2 / n (d^2 the one-sample Allan variance, the
//   white level; F_jl = 2 for two adjacent equal blocks, the Allan variance's definition)
// by weighted least squares, var((m_j - m_l)^2) = 2 (w_j + w_l + c F_jl)^2, a few fixed-point
// steps from the 4-block estimate (block_excess.hpp), clipped at 0. The poses are not used: a
// hand-held pose's wander (imu_tk's Xsens recording: c 20-500x the rest's) and the Earth's rate
// would pass for flicker. A short rest leaves c few degrees of freedom (~4.5 at 30 s on the simulated
// mpu6050: a heavy tail of small sigmas; multi_position.hpp, kMinRestForBiasSigmaS). That tail is
// paid for in the prior: var(c) from the model (the pieces' covariances at the estimate: nested
// blocks and shared block means correlate them) gives E[sigma^2 / sigma_hat^2] ~ 1 + F_s^2 var(c) /
// sigma^4 (second order in c's error; for c's error alone the Student-t's nu / (nu - 2) to that
// order, nu = 2 c^2 / var(c) c's degrees of freedom: c_dof), so the prior's variance is
//   sigma_0^2 = W + c F_s + F_s^2 var(c) / (W + (c + sigma_c) F_s),   W = var / n_0,
// sigma^4 taken one sigma_c up: where c is not resolved (c ~ 0 beside sigma_c: imu_tk's Xsens x
// axis) the term stays below sigma_c F_s instead of growing as 1 / W. 60 seeds (bench/
// sigma_coverage --mp-only), within 1 / 2 sigma: mpu6050 class 58.3 / 87.2 -> 67.2 / 93.3, Xsens
// 65.0 / 91.1 -> 71.1 / 97.8 (docs/calibration.md).
// Units: the gyro column's, squared (c, the added variance); s for the times.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "calib/static_detector.hpp"
#include "io/recording.hpp"

namespace imucal::host::calib {

struct SessionFlicker {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();        // the flicker's Allan level per axis, (unit)^2
  Eigen::Vector3d c_sigma = Eigen::Vector3d::Zero();  // 1-sigma of c's estimate (model-based)
  Eigen::Vector3d c_dof = Eigen::Vector3d::Zero();    // its degrees of freedom, 2 c^2 / var(c)
  // Added to W = var / n_0 of the bias prior: c F_s + F_s^2 var(c) / (W + (c + sigma_c) F_s).
  Eigen::Vector3d prior = Eigen::Vector3d::Zero();
  double f_session = 0.0;       // F_s
  std::size_t differences = 0;  // block-mean differences c is pooled from
};

// poses.front() the initial rest (>= 40 samples, else all zero); poses.back() ends the session.
SessionFlicker session_flicker(const Recording& rec, const std::vector<StaticPose>& poses);

// F_s of a rest [t0, t1] before the rest of the session [t1, t_end] (s): 0 when t1 >= t_end.
double session_flicker_factor(double t0, double t1, double t_end);

}  // namespace imucal::host::calib
