// The gyro half of the multi-position calibration (multi_position.hpp; Tedaldi 2014, imu_tk):
//   w = C_g (y - b_g), C_g full (9 parameters), in the accel frame (the poses' gravity_dir).
//   minimise sum_p |u_p+1 - R_p^T u_p|^2 over the motions (multi_position_motions.hpp)
//            + |(b_g - gbar_0) / sigma_0|^2,
// the prior from the initial static pose: gbar_0 its gyro mean, sigma_0 = sqrt(var / n) its
// standard error (at least 1e-9 (|gbar_0| + 1e-6)), so b_g is fitted and bounded.
// Start: C_g = s D, D = diag of signs, s = 10^e for e in -9..3 step 0.05, the pair with the least
// motion_cost. 1-sigma from ceres::Covariance scaled by the residual variance 2 cost / (3 N + 3 - 12)
// (1 when 3 N <= 12), propagated to M_g = C_g^-1 (inverse_sigma.hpp). Units: b_g the recording's
// gyro units, C_g rad/s per unit, residuals dimensionless ("rad").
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
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();   // gbar_0
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero();  // sigma_0
};

struct GyroResult {
  SensorEstimate estimate;     // M_g = C_g^-1, b_g and their 1-sigma
  double residual_rms = 0.0;   // sqrt(motion_cost / 3 N), rad
  std::size_t motions = 0;     // N
  std::size_t iterations = 0;  // Levenberg-Marquardt iterations
  GyroBiasPrior prior;
  Eigen::Vector3d turned = Eigen::Vector3d::Zero();  // turned_about_axes at the fit, rad
  std::string turn_advice;                           // the axes turned too little about (empty: none)
};

// Throws InputError naming `source` when the gyro is not observable (fewer than 4 motions, no
// covariance, a non-finite M), with the axes to turn about.
GyroResult fit_gyro(const std::string& source, const StaticPose& initial, const std::vector<Motion>& motions);

}  // namespace imucal::host::calib
