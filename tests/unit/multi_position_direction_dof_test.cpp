// The direction residual r = u_end - R^T u_start of one multi-position motion
// (calib/multi_position_motions.hpp) under white gyro noise has two degrees of freedom, not three:
// both vectors are unit, so r lies in the tangent plane (the radial part is second order) and
//   E|r|^2 = 2 sigma_theta^2,  sigma_theta^2 = sd^2 dt^2 (n - 1.5)   (trapezoid over n samples),
// so the per-component variance the gyro fit divides by is SSR / (2 N - 12) for N motions and 12
// parameters (calib/multi_position_gyro.hpp); SSR / (3 N - 9), as before, made every gyro sigma
// 1.30x too small at N = 30. Here a 90 deg turn about x in 1 s at 200 Hz, gravity along z at the
// start, 3000 noisy repetitions at the true calibration: E|r|^2 / sigma_theta^2 within 1.9..2.1
// (its Monte Carlo 1-sigma ~2.6 %; isotropic 3 components would give 3).
#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <random>

#include "calib/multi_position_motions.hpp"

using namespace imucal::host;

TEST_CASE("multi-position direction residual has two degrees of freedom per motion",
          "[sigma][coverage][multi_position]") {
  // 1 s turn of 90 deg about x at 200 Hz, gravity along z at the start; per-sample gyro noise sd.
  const std::size_t n = 201;
  const double dt = 0.005, sd = 0.05;
  calib::Motion m;
  m.y.assign(n, Eigen::Vector3d(1.5707963267948966, 0.0, 0.0));
  m.dt.assign(n - 1, dt);
  m.u_start = Eigen::Vector3d(0.0, 0.0, 1.0);
  m.u_end = Eigen::Vector3d::Zero();
  const double c[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, b[3] = {0, 0, 0};
  double r[3];
  calib::gravity_direction_residual(m, c, b, r);
  const Eigen::Vector3d u_end(-r[0], -r[1], -r[2]);  // R^T u_start, noise-free
  // Trapezoid: the angle error per axis has variance sd^2 dt^2 (n - 2 + 2 / 4).
  const double var_theta = sd * sd * dt * dt * (double(n) - 1.5);
  std::mt19937_64 gen(12);
  std::normal_distribution<double> normal(0.0, sd);
  const calib::Motion clean = m;
  double sum_r2 = 0.0, sum_radial2 = 0.0;
  const int trials = 3000;
  for (int t = 0; t < trials; ++t) {
    m = clean;
    m.u_end = u_end;
    for (auto& y : m.y)
      for (int i = 0; i < 3; ++i) y(i) += normal(gen);
    calib::gravity_direction_residual(m, c, b, r);
    const Eigen::Vector3d rv(r[0], r[1], r[2]);
    sum_r2 += rv.squaredNorm();
    sum_radial2 += rv.dot(u_end) * rv.dot(u_end);
  }
  const double per_motion = sum_r2 / trials / var_theta;
  INFO("E|r|^2 / sigma_theta^2 = " << per_motion << " (2 tangent components; 3 would be isotropic)");
  // REQUIRE, not CHECK: glog (through ceres/rotation.h) redefines CHECK as its own abort macro.
  REQUIRE(per_motion > 1.9);
  REQUIRE(per_motion < 2.1);
  REQUIRE(sum_radial2 < 1e-3 * sum_r2);
}
