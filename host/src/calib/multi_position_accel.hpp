// The accel half of the multi-position calibration (multi_position.hpp; Tedaldi 2014, imu_tk):
//   f = C_a (y - b_a), C_a upper triangular [c00 c01 c02; 0 c11 c12; 0 0 c22] (the gauge that fixes
//   the frame: body z along the accel z axis, y in the accel y-z plane), 9 parameters. Over the
//   static poses minimise sum_p (g - |C_a (ybar_p - b_a)|)^2, residuals in m/s^2, g in m/s^2,
//   y and b_a in the recording's units (m/s2 or counts).
// Start: the axis-aligned ellipsoid through the pose means (linear least squares). Final fit:
// 1-sigma from ceres::Covariance scaled by the residual variance SSR / (P - 9), propagated to
// M_a = C_a^-1 (inverse_sigma.hpp).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "calib/linear_fit.hpp"
#include "calib/static_detector.hpp"

namespace imucal::host::calib {

// C_a's 6 upper-triangular entries [c00 c01 c02 c11 c12 c22] and b_a: the Ceres parameter blocks.
struct AccelFit {
  double upper[6];
  double bias[3];
  double ssr = 0.0;  // sum of squared residuals, (m/s^2)^2
  bool converged = false;
  Eigen::Matrix3d c() const {
    Eigen::Matrix3d m;
    m << upper[0], upper[1], upper[2], 0, upper[3], upper[4], 0, 0, upper[5];
    return m;
  }
  Eigen::Vector3d b() const { return {bias[0], bias[1], bias[2]}; }
};

// The ellipsoid start; false when the pose means do not determine one (fit left unchanged).
bool ellipsoid_start(const std::vector<StaticPose>& poses, double g, AccelFit& fit);
// Ellipsoid start + Levenberg-Marquardt; false with fewer than 9 poses or no usable solution.
bool fit_accel(const std::vector<StaticPose>& poses, double g, AccelFit& fit);
// Unit calibrated gravity direction C_a (ybar_p - b_a) / |...| of every pose.
std::vector<Eigen::Vector3d> gravity_dirs(const std::vector<StaticPose>& poses, const AccelFit& fit);

struct AccelResult {
  SensorEstimate estimate;            // M_a = C_a^-1, b_a and their 1-sigma
  AccelFit fit;                       // the converged fit itself (C_a, b_a)
  double residual_rms = 0.0;          // sqrt(SSR / P), m/s^2
  std::size_t iterations = 0;         // Levenberg-Marquardt iterations of the final fit
  std::vector<Eigen::Vector3d> dirs;  // gravity_dirs of the poses at the final fit
};

// The final fit from `start` (the threshold search's fit at the chosen multiplier), with 1-sigma.
AccelResult fit_accel_with_sigma(const std::vector<StaticPose>& poses, double g, const AccelFit& start);

}  // namespace imucal::host::calib
