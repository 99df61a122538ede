// Noise of a pose mean beyond white noise (flicker / bias instability, rate random walk, a
// sensor's internal filtering): the white-noise variance of a mean of n samples, s^2 / n, covers
// only uncorrelated samples. From every static segment of the recordings (the sensor sees a
// constant input there), per sensor axis, with the segment cut into 4 equal blocks of b samples
// (block means m_1..m_4):
//   Allan variance at tau = b:   A = sum_i (m_i+1 - m_i)^2 / (2 * 3)
//   its white part:              w = d^2 / b,  d^2 = sum_k (x_k+1 - x_k)^2 / (2 (n - 1))
//                                (the Allan variance at one sample: the white level, free of
//                                flicker and drift)
//   excess                       c = max(0, mean over segments of (A - w))
// For white noise c -> 0; for flicker (a flat Allan floor) the variance of a mean of T seconds is
// about the floor at any tau in its flat region (the simulator's band-limited flicker: 0.48 B^2 at
// T = 120 s against a floor of 0.44 B^2), so c is added to every pose mean's variance as is. A
// pose pooled from several segments (far apart in time, their excesses independent) gets
//   c_pose = c sum_j n_j^2 / (sum_j n_j)^2.
// c's 1-sigma (sigma_c, for lsq with the flicker band's end, linear_fit.hpp): the standard error of
// the mean over the k segments, sqrt(sum_s (e_s - ebar)^2 / (k (k - 1))), e_s a segment's excess
// (0 for k < 2).
// Where the mean comes out <= 0 (the flicker not resolved from the white noise: on the Xsens
// preset's gyro sigma_c is as large as c from six segments) c is taken at its 1-sigma upper bound,
// c = sigma_c (at_bound), as a term of imucal allan within 1 sigma of 0 is (noise/term_sigma.hpp):
// with c = 0 those axes' sigmas were white noise alone and their six-position / rate-test rows
// covered the simulated errors within 1 sigma on 36-67 % (64-91 % within 2); at the bound 45-77 %
// (86-100 %), lsq's bias rows there wide (85-88 %) (session 18, bench/sigma_coverage 60 --rig-only
// --by-flag). sigma_c = 0 (fewer than two segments, or a noise-free recording) leaves c = 0.
// Units: (rad/s)^2 for the gyro, (m/s^2)^2 for the accel (or counts^2).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "calib/block_excess.hpp"
#include "calib/observations.hpp"
#include "calib/segments.hpp"
#include "io/recording.hpp"

namespace imucal::host::calib {

struct CorrelatedNoise {
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();         // c per axis, (rad/s)^2
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();        // (m/s^2)^2
  Eigen::Vector3d gyro_sigma = Eigen::Vector3d::Zero();   // sigma_c per axis, (rad/s)^2
  Eigen::Vector3d accel_sigma = Eigen::Vector3d::Zero();  // (m/s^2)^2
  std::array<bool, 3> gyro_at_bound{}, accel_at_bound{};  // c <= 0 measured: c = sigma_c taken
  std::size_t segments = 0;                               // static segments it was estimated from
  double block_s = 0.0;                                   // mean block length tau, s
};

// Segments of fewer than 40 samples are skipped; none left: all zero.
CorrelatedNoise correlated_noise(const std::vector<Recording>& recs, const std::vector<Segment>& segs);

// c_pose of every pose (its segments: same label), into Pose::gyro_excess / accel_excess.
void add_correlated_noise(std::vector<Pose>& poses, const std::vector<Segment>& segs,
                          const CorrelatedNoise& c);

}  // namespace imucal::host::calib
