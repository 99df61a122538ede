// The bias's rate random walk across a recording, in the pose means (issue #12: what a 120 s hold
// cannot show). The bias of axis i at time t of recording f is b_i + K_i W_f(t), W_f a unit Wiener
// process started at 0 at the recording's first sample (every recording starts at the same bias:
// back to back, or a repeatable turn-on bias; the recordings' walks independent). The mean of a
// window [a, b] then carries K m_W, and two windows [a, b], [c, d] of one recording (t from its
// start) have
//   k = cov(m_W[a,b], m_W[c,d]) = ( (m_1 + m_2) / 2 - (G(b - c) + G(a - d) - G(b - d) - G(a - c)) / (2 T_1
//   T_2) ) m = window midpoint, T = length, G(x) = |x|^3 / 6        (E[min(t, t')] averaged, exact)
// (same window: a + T / 3; disjoint, [a, b] first: (a + b) / 2), s. A pose (segments j, sample weights
// w_j = n_j / sum n) and a pose q: G_pq = sum_j sum_l w_j w_l k(j, l) (same recording only), so the
// covariance of the pose means is K_i^2 G (units^2). K is not measurable within short holds
// (K^2 T / 3 at T = 30 s is ~1 % of a flicker floor): it comes from a long static run
// (`imucal allan`, its K term) through CalibrateOptions; 0 = not modelled (the default).
// Units: K in rad/s/sqrt(s) (gyro) or m/s^2/sqrt(s) (accel), G in s.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "calib/observations.hpp"
#include "calib/segments.hpp"

namespace imucal::host::calib {

// k of two windows [a, b], [c, d] (s from the recording's start, a <= b, c <= d).
double walk_window_cov(double a, double b, double c, double d);

// G (P x P, s) over the poses (their segments: same label), t0[f] = the first sample time of
// recording f.
Eigen::MatrixXd pose_walk_kernel(const std::vector<Pose>& poses, const std::vector<Segment>& segs,
                                 const std::vector<double>& t0);

// Sets every pose's index, walk_kernel (its row of G) and gyro_walk2 / accel_walk2 (K^2 per axis);
// nothing when both K are zero (the poses then carry no walk: bit-identical sigmas).
void add_random_walk(std::vector<Pose>& poses, const std::vector<Segment>& segs,
                     const std::vector<double>& t0, const Eigen::Vector3d& gyro_k,
                     const Eigen::Vector3d& accel_k);

// G between two poses (0 when no walk was added), s.
double walk_cov(const Pose& p, const Pose& q);

}  // namespace imucal::host::calib
