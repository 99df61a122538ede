// Static-pose detection for multi-position calibration (Tedaldi et al. 2014, imu_tk), without
// imu_tk's failure modes.
//   sliding variance  v_k = |(var_x, var_y, var_z)| of the accel over a centred window of W s
//   noise level       s0 = |var| of the accel over the initial static period [t_0, t_0 + T_init]
//                     (at least (1e-6 |mean accel|)^2, so noise-free data still segment)
//                     The period must be static: a whole window inside it with v_k above
//                     kInitMotionFactor x the period's median (at least (LSB / 2)^2 per axis) is refused,
//                     naming where the motion starts and an --init-static that ends before it.
//   static            v_k <= k s0 (threshold multiplier k); a pose is a run of static samples
//                     lasting >= min_pose_s; the initial static period is the first pose.
// The multiplier k is not fixed: multi_position.hpp searches it, keeping the accel fit well
// conditioned (pose_geometry_condition below) and choosing the smallest dof-corrected residual.
// Observability of the accel fit (9 parameters: upper-triangular T K and b) depends only on the
// unit gravity directions u of the poses: the Jacobian of g - |C (y - b)| at the solution has
// rows g [-u_i u_j (i <= j), u_x, u_y, u_z]. Its condition number (columns unscaled, all
// dimensionless) is the geometry's; a missing orientation is the cardinal pose (+-X/Y/Z up) whose
// addition lowers it most. Units: t in s, accel in the recording's units (m/s2 or counts).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "io/recording.hpp"

namespace imucal::host::calib {

inline constexpr double kInitMotionFactor = 10.0;  // a window in the initial period above this x its median

struct StaticPose {
  std::size_t begin = 0, end = 0;                        // rows [begin, end)
  double t_start = 0.0, t_end = 0.0;                     // s
  Eigen::Vector3d accel_mean = Eigen::Vector3d::Zero();  // recording units
  Eigen::Vector3d accel_var = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_var = Eigen::Vector3d::Zero();
  Eigen::Vector3d gravity_dir = Eigen::Vector3d::Zero();  // unit, in the calibrated frame once known
  std::size_t samples() const { return end - begin; }
};

struct StaticDetectOptions {
  double init_static_s = 0.0;  // T_init, s (required, > 0)
  double window_s = 1.0;       // W
  double min_pose_s = 1.0;     // shortest pose kept
};

struct StaticNoise {
  std::size_t init_end = 0;         // rows of the initial static period [0, init_end)
  std::size_t window = 0;           // samples of W (odd)
  double init_variance_norm = 0.0;  // s0, (recording units)^2
  std::vector<double> moving;       // v_k per row
};

// s0 and the sliding variance; InputError naming the file when T_init or W is unusable.
StaticNoise static_noise(const Recording& rec, const StaticDetectOptions& opt);
// Poses at the multiplier k (means and variances filled, gravity_dir = normalised raw mean - ...
// left zero: the caller sets it with the calibrated accel).
std::vector<StaticPose> detect_static_poses(const Recording& rec, const StaticNoise& noise, double k,
                                            const StaticDetectOptions& opt);

// Condition number of the accel geometry for unit directions u (infinite when < 9 poses or rank
// deficient), and greedy suggestions ("+X up", "-Y up") that bring it below `limit`.
double pose_geometry_condition(const std::vector<Eigen::Vector3d>& dirs);
std::vector<std::string> suggest_orientations(std::vector<Eigen::Vector3d> dirs, double limit,
                                              int max_suggestions = 3);
// "add a pose with -Y up; add a pose with +X up" (empty when none).
std::string orientation_advice(const std::vector<std::string>& suggestions);

}  // namespace imucal::host::calib
