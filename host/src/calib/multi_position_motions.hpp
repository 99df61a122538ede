// The motions of the multi-position calibration (multi_position.hpp): the raw gyro samples from
// the last sample of static pose p to the first of pose p+1, extended into either pose where the
// turn's slow start or end leaked into it (the static detector's threshold is a multiple of the
// noise, so the first and last few hundredths of a radian per second of a turn pass for rest):
// walking out of the pose's quiet middle half in windows of kLeakWindow samples, the first window
// whose gyro mean leaves the middle half's mean by more than kLeakSigmas x its standard error on
// any axis (sd / sqrt(kLeakWindow), sd the middle half's per-sample standard deviation) starts
// (ends) the motion; none: the pose's edge, as before. Never into the initial rest (its samples
// are the bias prior's). On the simulated MPU-6050 this took the direction residual's 1-sigma
// from ~8e-3 to ~5e-4 rad (docs/calibration.md), and what the gyro fit
// (multi_position_gyro.hpp) does with them. With w = C_g (y - b_g) (C_g row-major 3 x 3, b_g in
// the recording's units, w in rad/s), per sample step dt_k = t_k+1 - t_k (s, timestamps honoured):
//   rate (w_k + w_k+1) / 2,   q <- q (x) exp(w dt / 2)   (unit quaternion, from q = 1)
// (the step's quaternion from its series below 0.1 rad, step_quaternion; sincos above)
// gives R_p (body at p+1 to body at p); the residual is u_end - R_p^T u_start (dimensionless,
// "rad"), u the unit calibrated gravity direction of the pose (StaticPose::gravity_dir).
#pragma once

#include <ceres/rotation.h>

#include <Eigen/Core>
#include <vector>

#include "calib/static_detector.hpp"
#include "imucal/error_model.hpp"
#include "io/recording.hpp"

namespace imucal::host::calib {

struct Motion {
  std::vector<Eigen::Vector3d> y;     // raw gyro, samples a..b
  std::vector<double> dt;             // y.size() - 1 steps, s
  Eigen::Vector3d u_start, u_end;     // unit gravity at the poses before and after
  double t_start = 0.0, t_end = 0.0;  // s, the times of the first and the last sample
};

constexpr std::size_t kLeakWindow = 10;  // samples a window of the leak search
constexpr double kLeakSigmas = 4.0;      // a window's mean this many standard errors off: the turn

// One motion between each pair of consecutive poses (their gravity_dir set).
std::vector<Motion> motions_between_poses(const Recording& rec, const std::vector<StaticPose>& poses);

// dq = [cos(theta / 2), a sin(theta / 2) / theta], theta = |a| (rad): the rotation by the angle-axis
// a as a unit quaternion. Below theta = 0.1 rad (every step of a motion at 100 Hz under 10 rad/s)
// from the series in x = theta^2 / 4 (to x^5: truncation < 3e-20, no sqrt, sincos or division),
// else ceres::AngleAxisToQuaternion; T is double or a ceres::Jet.
template <typename T>
inline void step_quaternion(const T* a, T* dq) {
  const T t2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  if (t2 < T(1e-2)) {
    const T x = T(0.25) * t2;
    dq[0] = T(1.0) -
            x * T(1.0 / 2.0) *
                (T(1.0) - x * T(1.0 / 12.0) *
                              (T(1.0) - x * T(1.0 / 30.0) *
                                            (T(1.0) - x * T(1.0 / 56.0) * (T(1.0) - x * T(1.0 / 90.0)))));
    const T k =
        T(0.5) -
        x * T(0.5 / 6.0) *
            (T(1.0) -
             x * T(1.0 / 20.0) *
                 (T(1.0) - x * T(1.0 / 42.0) * (T(1.0) - x * T(1.0 / 72.0) * (T(1.0) - x * T(1.0 / 110.0)))));
    dq[1] = a[0] * k;
    dq[2] = a[1] * k;
    dq[3] = a[2] * k;
  } else {
    ceres::AngleAxisToQuaternion(a, dq);
  }
}

// q of one motion (the body at its end against its start, from q = 1), integrated from the gyro
// with C_g = c (row-major 9) and b_g = bias as above; T is double or a ceres::Jet.
template <typename T>
void integrate_motion(const Motion& m, const T* c, const T* bias, T* q) {
  q[0] = T(1);
  q[1] = T(0);
  q[2] = T(0);
  q[3] = T(0);
  T w_prev[3];
  {
    const T y0[3] = {T(m.y[0](0)), T(m.y[0](1)), T(m.y[0](2))};
    imucal::sensor_inverse(c, bias, y0, w_prev);
  }
  for (std::size_t k = 0; k + 1 < m.y.size(); ++k) {
    const T yk[3] = {T(m.y[k + 1](0)), T(m.y[k + 1](1)), T(m.y[k + 1](2))};
    T w[3];
    imucal::sensor_inverse(c, bias, yk, w);
    const T h = T(0.5 * m.dt[k]);
    const T aa[3] = {(w[0] + w_prev[0]) * h, (w[1] + w_prev[1]) * h, (w[2] + w_prev[2]) * h};
    T dq[4], qn[4];
    step_quaternion(aa, dq);
    ceres::QuaternionProduct(q, dq, qn);
    for (int i = 0; i < 4; ++i) q[i] = qn[i];
    for (int i = 0; i < 3; ++i) w_prev[i] = w[i];
  }
}

// r = u_end - R^T u_start for one motion, R integrated from the gyro with C_g = c (row-major 9)
// and b_g = bias; T is double or a ceres::Jet.
template <typename T>
void gravity_direction_residual(const Motion& m, const T* c, const T* bias, T* r) {
  T q[4];
  integrate_motion(m, c, bias, q);
  const T qc[4] = {q[0], -q[1], -q[2], -q[3]};
  const T us[3] = {T(m.u_start(0)), T(m.u_start(1)), T(m.u_start(2))};
  T pred[3];
  ceres::QuaternionRotatePoint(qc, us, pred);
  for (int i = 0; i < 3; ++i) r[i] = T(m.u_end(i)) - pred[i];
}

// |r|^2 of one motion at C_g = c (row-major), b_g = b: (r0^2 + r1^2) + r2^2.
double motion_residual_sq(const Motion& m, const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>& c,
                          const Eigen::Vector3d& b);

// sum over the motions of |r|^2 at C_g = c, b_g = b (motion_residual_sq added in motion order).
double motion_cost(const std::vector<Motion>& motions, const Eigen::Matrix3d& c, const Eigen::Vector3d& b);

// How far the unit turned about each calibrated axis: sum over the motions of
// |sum_k C_g (y_k - b_g) dt_k| per axis, rad.
Eigen::Vector3d turned_about_axes(const std::vector<Motion>& motions, const Eigen::Matrix3d& c,
                                  const Eigen::Vector3d& b);

}  // namespace imucal::host::calib
