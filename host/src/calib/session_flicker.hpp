// The flicker (bias instability) in the multi-position gyro bias prior, over the session.
// The fit takes b_g constant over the session and b_g follows the initial rest's mean gbar_0
// (multi_position_gyro.hpp), so its 1-sigma is that of gbar_0 about the session's mean bias:
//   var(gbar_0 - bbar_session) = var / n_0 + c F_s,
//   F_s = (k(R, R) - 2 k(R, S) + k(S, S)) / (2 ln 2),  R = [t_0, t_1] the rest, S = [t_0, t_end]
// under flicker's generalised covariance -h ln|t - s| (flicker_kernel.hpp, h = c / (2 ln 2); k the
// window kernel). A 30 s rest in a 225 s session gives F_s = 1.84 (the rest's own block excess,
// what the prior had before, is F = 1: the wander slower than a quarter of the rest was missing).
// c, the flicker's Allan level, is pooled from every difference of static window means the
// session holds: the rest's 4 blocks (3 adjacent pairs) and each pair of consecutive poses, each
//   E[(m_j - m_l)^2] = w_j + w_l + c F_jl,   w = d^2 / n (d^2 the one-sample Allan variance, the
//   white level; F_jl = 2 for two adjacent equal blocks, the Allan variance's definition)
//   c = max(0, sum_jl ((m_j - m_l)^2 - w_j - w_l) / sum_jl F_jl)
// ~ 3 + P - 2 differences (P poses with the rest), not the rest's 3 alone (c on 3 differences is a
// chi-squared of 3 dof: a heavy tail of small sigmas). Motion leaking into a pose's ends, a hand's
// wander or the Earth's rate (not modelled) only raise c: the sigma errs wide there.
// Units: the gyro column's, squared (c, the added variance); s for the times.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "calib/static_detector.hpp"
#include "io/recording.hpp"

namespace imucal::host::calib {

struct SessionFlicker {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();       // the flicker's Allan level per axis, (unit)^2
  Eigen::Vector3d prior = Eigen::Vector3d::Zero();   // c F_s: added to var / n_0 of the bias prior
  double f_session = 0.0;                            // F_s
  std::size_t differences = 0;                       // window-mean differences c is pooled from
};

// poses.front() the initial rest (>= 40 samples, else all zero); the rest consecutive poses.
SessionFlicker session_flicker(const Recording& rec, const std::vector<StaticPose>& poses);

// F_s of a rest [t0, t1] in a session [t0, t_end] (s, t0 < t1 <= t_end): 0 when t1 >= t_end.
double session_flicker_factor(double t0, double t1, double t_end);

}  // namespace imucal::host::calib
