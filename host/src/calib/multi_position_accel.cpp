#include "calib/multi_position_accel.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <utility>

#include "calib/inverse_sigma.hpp"
#include "calib/multi_position_solver.hpp"
#include "imucal/error_model.hpp"

namespace imucal::host::calib {
namespace {

// Upper-triangular C from 6 parameters [c00 c01 c02 c11 c12 c22].
template <typename T>
void upper_from(const T* p, T c[9]) {
  c[0] = p[0];
  c[1] = p[1];
  c[2] = p[2];
  c[3] = T(0);
  c[4] = p[3];
  c[5] = p[4];
  c[6] = T(0);
  c[7] = T(0);
  c[8] = p[5];
}

// g - |C_a (ybar - b_a)| for one static pose, m/s^2.
struct GravityMagnitudeResidual {
  Eigen::Vector3d y;
  double g;
  template <typename T>
  bool operator()(const T* upper, const T* bias, T* r) const {
    T c[9], yt[3] = {T(y(0)), T(y(1)), T(y(2))}, f[3];
    upper_from(upper, c);
    imucal::sensor_inverse(c, bias, yt, f);
    r[0] = T(g) - ceres::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    return true;
  }
  static ceres::CostFunction* Create(const Eigen::Vector3d& y, double g) {
    return new ceres::AutoDiffCostFunction<GravityMagnitudeResidual, 1, 6, 3>(
        new GravityMagnitudeResidual{y, g});
  }
};

void add_accel_blocks(ceres::Problem& pb, const std::vector<StaticPose>& poses, double g, AccelFit& fit) {
  for (const auto& p : poses) {
    pb.AddResidualBlock(GravityMagnitudeResidual::Create(p.accel_mean, g), nullptr, fit.upper, fit.bias);
  }
}

}  // namespace

// Axis-aligned ellipsoid through the pose means (linear least squares): the starting point.
bool ellipsoid_start(const std::vector<StaticPose>& poses, double g, AccelFit& fit) {
  Eigen::MatrixXd a(poses.size(), 6);
  Eigen::VectorXd one = Eigen::VectorXd::Ones(Eigen::Index(poses.size()));
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto& y = poses[i].accel_mean;
    a.row(Eigen::Index(i)) << y(0) * y(0), y(1) * y(1), y(2) * y(2), y(0), y(1), y(2);
  }
  // Column scaling keeps counts (1e4..1e9) and SI data equally well conditioned.
  Eigen::VectorXd s = a.colwise().norm().transpose();
  for (int j = 0; j < 6; ++j)
    if (s(j) == 0) s(j) = 1;
  const Eigen::VectorXd x =
      (a * s.cwiseInverse().asDiagonal()).colPivHouseholderQr().solve(one).cwiseQuotient(s);
  // A' y^2 + B' y = 1 is A (y - b)^2 = g^2 divided by D = g^2 - sum A b^2 (negative when the bias is far
  // outside the range, as with raw counts): b = -B' / 2A', c = 1 + sum A' b^2 = g^2 / D, A = A' g^2 / c.
  double c = 1.0;
  Eigen::Vector3d b;
  for (int i = 0; i < 3; ++i) {
    if (x(i) == 0.0) return false;
    b(i) = -x(3 + i) / (2 * x(i));
    c += x(i) * b(i) * b(i);
  }
  for (int i = 0; i < 3; ++i)
    if (!(x(i) / c > 0)) return false;
  for (int i = 0; i < 6; ++i) fit.upper[i] = 0;
  fit.upper[0] = std::sqrt(x(0) * g * g / c);
  fit.upper[3] = std::sqrt(x(1) * g * g / c);
  fit.upper[5] = std::sqrt(x(2) * g * g / c);
  for (int i = 0; i < 3; ++i) fit.bias[i] = b(i);
  return true;
}

bool fit_accel(const std::vector<StaticPose>& poses, double g, AccelFit& fit) {
  if (poses.size() < 9 || !ellipsoid_start(poses, g, fit)) return false;
  ceres::Problem pb;
  add_accel_blocks(pb, poses, g, fit);
  ceres::Solver::Summary sum;
  ceres::Solve(multi_position_solver_options(), &pb, &sum);
  fit.ssr = 2.0 * sum.final_cost;
  fit.converged = sum.IsSolutionUsable();
  return fit.converged && std::isfinite(fit.ssr);
}

std::vector<Eigen::Vector3d> gravity_dirs(const std::vector<StaticPose>& poses, const AccelFit& fit) {
  std::vector<Eigen::Vector3d> d;
  for (const auto& p : poses) d.push_back((fit.c() * (p.accel_mean - fit.b())).normalized());
  return d;
}

AccelResult fit_accel_with_sigma(const std::vector<StaticPose>& poses, double g, const AccelFit& start) {
  AccelResult res;
  AccelFit af = start;
  ceres::Problem apb;
  add_accel_blocks(apb, poses, g, af);
  ceres::Solver::Summary asum;
  ceres::Solve(multi_position_solver_options(), &apb, &asum);
  res.iterations = asum.iterations.size();
  const std::size_t np = poses.size();
  const double accel_ssr = 2.0 * asum.final_cost;
  res.residual_rms = std::sqrt(accel_ssr / double(np));
  const double accel_s2 = np > 9 ? accel_ssr / double(np - 9) : 0.0;
  res.dirs = gravity_dirs(poses, af);
  res.fit = af;
  const Eigen::Matrix3d ca = af.c();
  res.estimate.matrix = ca.inverse();
  res.estimate.bias = af.b();
  ceres::Covariance::Options co;
  ceres::Covariance cov(co);
  std::vector<std::pair<const double*, const double*>> blocks = {{af.upper, af.upper}, {af.bias, af.bias}};
  if (cov.Compute(blocks, &apb)) {
    double cu[36], cb[9];
    cov.GetCovarianceBlock(af.upper, af.upper, cu);
    cov.GetCovarianceBlock(af.bias, af.bias, cb);
    Eigen::Matrix<double, 9, 9> full = Eigen::Matrix<double, 9, 9>::Zero();
    const int idx[6] = {0, 1, 2, 4, 5, 8};
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) full(idx[i], idx[j]) = cu[6 * i + j] * accel_s2;
    res.estimate.matrix_sigma = inverse_sigma(ca, full);
    for (int i = 0; i < 3; ++i) res.estimate.bias_sigma(i) = std::sqrt(std::max(0.0, cb[4 * i] * accel_s2));
  }
  return res;
}

}  // namespace imucal::host::calib
