// The least-squares calibration (thesis Eq. 3.6-3.10) checked with Ceres over the error model in
// its fitter form (imucal::sensor_forward_params of fitter_params.hpp, templated for ceres::Jet):
// (a) the autodiff Jacobian matches central finite differences, (b) a Levenberg-Marquardt solve of
// the weighted residuals sqrt(n_k) (M x_k + b - y_k) lands on the linear solution of calib::fit_rows.
#include <ceres/ceres.h>

#include <array>
#include <random>

#include "calib/calibrate.hpp"
#include "calib/linear_fit.hpp"
#include "calib_synth.hpp"
#include "draw_zyx.hpp"
#include "fitter_params.hpp"

// The calib headers bring Ceres and with it glog, whose CHECK (an abort, not a counted
// assertion) would replace Catch's.
#undef CHECK
#include <catch2/catch.hpp>

using namespace imucal::host;
using namespace imucal::host::calib;

namespace {

using imucal::testing::draw_zyx;  // draw_zyx.hpp: one draw a statement

// One pose: sqrt(n) * ((I + E) x + b - y), 3 residuals, p = [E(9), b(3)].
struct PoseResidual {
  Eigen::Vector3d x, y;
  double sqrt_n;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    const T xt[3] = {T(x(0)), T(x(1)), T(x(2))};
    T pred[3];
    imucal::sensor_forward_params(p, xt, pred);
    for (int i = 0; i < 3; ++i) r[i] = T(sqrt_n) * (pred[i] - T(y(i)));
    return true;
  }
};

using PoseCost = ceres::AutoDiffCostFunction<PoseResidual, 3, imucal::kSensorParams>;

}  // namespace

TEST_CASE("autodiff Jacobian of the error model matches central differences", "[calib][ceres]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    // One draw a statement (the order of a call's arguments is unspecified): z, y, x of each
    // vector, the order gcc gave the former Vector3d(u(rng), u(rng), u(rng)), so every build
    // draws the same poses.
    const Eigen::Vector3d f = draw_zyx(u, rng) * 9.8;
    const Eigen::Vector3d w = draw_zyx(u, rng);
    PoseResidual pr{f, w, 1.0 + 10.0 * (u(rng) + 1.0)};
    PoseCost cost(new PoseResidual(pr));
    std::array<double, imucal::kSensorParams> p;
    for (auto& v : p) v = 0.01 * u(rng);
    const double* params[1] = {p.data()};
    double r[3], jac[3 * imucal::kSensorParams];
    double* jacs[1] = {jac};
    REQUIRE(cost.Evaluate(params, r, jacs));
    for (std::size_t k = 0; k < imucal::kSensorParams; ++k) {
      const double h = 1e-6;
      auto pp = p, pm = p;
      pp[k] += h;
      pm[k] -= h;
      double rp[3], rm[3];
      pr(pp.data(), rp);
      pr(pm.data(), rm);
      for (int i = 0; i < 3; ++i) {
        const double fd = (rp[i] - rm[i]) / (2 * h);
        CHECK(jac[i * imucal::kSensorParams + k] == Approx(fd).epsilon(1e-7).margin(1e-7));
      }
    }
  }
}

TEST_CASE("Ceres LM gives the linear least-squares parameters", "[calib][ceres]") {
  const auto truth = calib_synth::default_truth();
  calib_synth::Options so;
  so.gyro_noise = 2.9e-3;
  so.accel_noise = 5.9e-3;
  so.seed = 21;
  CalibrateOptions o;
  o.latitude_deg = 90.0;
  const auto res = calibrate_detailed({calib_synth::make_recording(truth, so)}, o);
  // The accel: every pose constrains all three rows, so one residual block per pose.
  ceres::Problem problem;
  std::array<double, imucal::kSensorParams> p{};
  for (const auto& pose : res.poses) {
    problem.AddResidualBlock(
        new PoseCost(new PoseResidual{pose.accel_truth, pose.accel_mean, std::sqrt(double(pose.samples))}),
        nullptr, p.data());
  }
  ceres::Solver::Options opts;
  opts.linear_solver_type = ceres::DENSE_QR;
  opts.function_tolerance = 1e-16;
  opts.gradient_tolerance = 1e-16;
  opts.parameter_tolerance = 1e-16;
  opts.max_num_iterations = 50;
  ceres::Solver::Summary summary;
  ceres::Solve(opts, &problem, &summary);
  REQUIRE(summary.IsSolutionUsable());
  double m[9];
  imucal::params_to_matrix(p.data(), m);
  for (int i = 0; i < 3; ++i) {
    CHECK(p[9 + i] == Approx(res.accel.bias(i)).margin(1e-10));
    for (int j = 0; j < 3; ++j) CHECK(m[3 * i + j] == Approx(res.accel.matrix(i, j)).margin(1e-10));
  }
  // And the linear solution is within its 3 sigma of the truth.
  CHECK(((res.accel.bias - truth.accel_b).array().abs() < 3 * res.accel.bias_sigma.array()).all());
}
