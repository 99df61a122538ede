// One output row of the structured classical model: see structured_row_fit.hpp.
#include "calib/structured_row_fit.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace imucal::host::calib {
namespace {

double upow(double u, int n) { return std::pow(u, n); }

double model_at(const RowObs& o, int N, double b, const Eigen::Vector3d& m, const double* beta,
                const double* kappa, double q, const Eigen::Vector3d& g) {
  double be = 0.0, ka = 0.0;
  for (int n = 1; n <= N; ++n) {
    be += beta[n - 1] * upow(o.u, n);
    ka += kappa[n - 1] * upow(o.u, n);
  }
  const double sx = m.dot(o.x) + g.dot(o.f);
  return b + be + (sx + q * sx * sx) / (1.0 + ka);
}

}  // namespace

double row_model(const RowObs& o, const RowFit& f) {
  return model_at(o, static_cast<int>(f.beta.size()), f.b, f.m, f.beta.data(), f.kappa.data(), f.q, f.g);
}

namespace {

// Residuals and Jacobian of the row at th (columns in RowLayout order), sqrt-weighted.
void residual_and_jacobian(const std::vector<RowObs>& obs, const RowLayout& L, const Eigen::VectorXd& th,
                           Eigen::VectorXd& r, Eigen::MatrixXd* J) {
  const int N = L.N;
  const Eigen::Index K = static_cast<Eigen::Index>(obs.size());
  r.resize(K);
  if (J) J->resize(K, L.size());
  const double q = L.quadratic ? th(L.iq()) : 0.0;
  const Eigen::Vector3d m = th.segment<3>(1);
  const Eigen::Vector3d g = L.g_sens ? Eigen::Vector3d(th.segment<3>(L.ig())) : Eigen::Vector3d::Zero();
  for (Eigen::Index k = 0; k < K; ++k) {
    const RowObs& o = obs[static_cast<std::size_t>(k)];
    const double sw = std::sqrt(o.w);
    r(k) = sw * (o.y - model_at(o, N, th(0), m, th.data() + 4, th.data() + 4 + N, q, g));
    if (!J) continue;
    double kappa = 0.0;
    for (int n = 1; n <= N; ++n) kappa += th(3 + N + n) * upow(o.u, n);
    const double D = 1.0 + kappa;
    const double sx = m.dot(o.x) + g.dot(o.f);
    const double ds = (1.0 + 2.0 * q * sx) / D;  // d model / d s
    (*J)(k, 0) = sw;
    for (int c = 0; c < 3; ++c) (*J)(k, 1 + c) = sw * o.x(c) * ds;
    for (int n = 1; n <= N; ++n) {
      (*J)(k, 3 + n) = sw * upow(o.u, n);
      (*J)(k, 3 + N + n) = -sw * (sx + q * sx * sx) * upow(o.u, n) / (D * D);
    }
    if (L.quadratic) (*J)(k, L.iq()) = sw * sx * sx / D;
    if (L.g_sens)
      for (int c = 0; c < 3; ++c) (*J)(k, L.ig() + c) = sw * o.f(c) * ds;
  }
}

}  // namespace

bool fit_row(const std::vector<RowObs>& obs, const RowLayout& L, RowFit& f) {
  const int N = L.N, P = L.size();
  const Eigen::Index K = static_cast<Eigen::Index>(obs.size());
  if (K < P) return false;
  Eigen::VectorXd th = Eigen::VectorXd::Zero(P), r;
  Eigen::MatrixXd J;
  for (int it = 0; it < 50; ++it) {
    residual_and_jacobian(obs, L, th, r, &J);
    const double cost = r.squaredNorm();
    std::vector<int> cols;
    for (int c = 0; c < P; ++c)
      if (it > 0 || L.linear(c)) cols.push_back(c);
    Eigen::MatrixXd Js(K, Eigen::Index(cols.size()));
    for (std::size_t c = 0; c < cols.size(); ++c) Js.col(Eigen::Index(c)) = J.col(cols[c]);
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Js);
    qr.setThreshold(1e-10);
    if (qr.rank() != Js.cols()) return false;
    const Eigen::VectorXd d = qr.solve(r);
    // Gauss-Newton step, halved until the cost does not grow (the first, linear step is exact)
    Eigen::VectorXd next = th;
    double step = 1.0;
    for (int h = 0; h < 30; ++h, step *= 0.5) {
      next = th;
      for (std::size_t c = 0; c < cols.size(); ++c) next(cols[c]) += step * d(Eigen::Index(c));
      Eigen::VectorXd rn;
      residual_and_jacobian(obs, L, next, rn, nullptr);
      if (it == 0 || rn.squaredNorm() <= cost) break;
    }
    const double moved = step * d.norm();
    th = next;
    if (it > 0 && moved <= 1e-13 * (1.0 + th.norm())) break;
  }
  f.b = th(0);
  f.m = th.segment<3>(1);
  f.beta.assign(th.data() + 4, th.data() + 4 + N);
  f.kappa.assign(th.data() + 4 + N, th.data() + 4 + 2 * N);
  f.q = L.quadratic ? th(L.iq()) : 0.0;
  f.g = L.g_sens ? Eigen::Vector3d(th.segment<3>(L.ig())) : Eigen::Vector3d::Zero();
  double ss = 0.0, sw = 0.0;
  for (const RowObs& o : obs) {
    const double e = o.y - row_model(o, f);
    ss += o.w * e * e;
    sw += o.w;
  }
  f.rms = std::sqrt(ss / sw);
  // Separability of the nonlinear terms at the solution: the variance inflation of each kappa_n and
  // q column (1 / (1 - R^2) of that column regressed on the others, from the normalised J^T J).
  residual_and_jacobian(obs, L, th, r, &J);
  Eigen::VectorXd norm = J.colwise().norm().transpose();
  for (Eigen::Index c = 0; c < norm.size(); ++c) norm(c) = norm(c) > 0.0 ? norm(c) : 1.0;
  const Eigen::MatrixXd Jn = J * norm.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd C = (Jn.transpose() * Jn).completeOrthogonalDecomposition().pseudoInverse();
  f.inflation_kappa.assign(std::size_t(N), 0.0);
  for (int n = 1; n <= N; ++n) f.inflation_kappa[std::size_t(n - 1)] = C(3 + N + n, 3 + N + n);
  f.inflation_q = L.quadratic ? C(L.iq(), L.iq()) : 0.0;
  // (J^T W J)^-1 = D^-1 C D^-1 (D the column norms); s^2 the variance per unit weight (per sample)
  if (L.g_sens && K > P) {
    const double s2 = ss / double(K - P);
    for (int c = 0; c < 3; ++c) {
      const Eigen::Index j = L.ig() + c;
      f.g_sigma(c) = std::sqrt(std::max(0.0, C(j, j)) * s2) / norm(j);
    }
  }
  return true;
}

bool g_observable(const std::vector<RowObs>& obs) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double sw = 0.0;
  for (const RowObs& o : obs) {
    mean += o.w * o.f;
    sw += o.w;
  }
  if (sw <= 0.0) return false;
  mean /= sw;
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (const RowObs& o : obs) S += o.w * (o.f - mean) * (o.f - mean).transpose();
  S /= sw;
  const double g = 9.80665;
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(S).eigenvalues()(0) > g * g / 16.0;
}

void store_row(const RowFit& f, bool gyro, int i, double h, bool g_fitted, Calibration& cal) {
  SensorCal& sc = gyro ? cal.gyro : cal.accel;
  sc.bias(i) = f.b;
  sc.matrix.row(i) = f.m.transpose();
  if (g_fitted) {
    cal.g_sensitivity.row(i) = f.g.transpose();
    cal.has_g_sensitivity = true;
  }
  TemperatureTerms<double>& tt = cal.temperature;
  double(&bias)[3][kMaxTempDegree] = gyro ? tt.gyro_bias : tt.accel_bias;
  double(&scale)[3][kMaxTempDegree] = gyro ? tt.gyro_scale : tt.accel_scale;
  for (std::size_t n = 1; n <= f.beta.size(); ++n) {
    bias[i][n - 1] = f.beta[n - 1] / std::pow(h, double(n));
    scale[i][n - 1] = f.kappa[n - 1] / std::pow(h, double(n));
  }
  (gyro ? tt.gyro_quad : tt.accel_quad)[i] = f.q;
}

int distinct_levels(const std::vector<RowObs>& obs, int i) {
  double xmax = 0.0;
  for (const RowObs& o : obs) xmax = std::max(xmax, std::abs(o.x(i)));
  if (!(xmax > 0.0)) return obs.empty() ? 0 : 1;
  std::vector<double> v;
  for (const RowObs& o : obs) v.push_back(o.x(i));
  std::sort(v.begin(), v.end());
  int levels = 1;
  double start = v.front();
  for (double x : v) {
    if (x - start > 0.05 * xmax) {
      ++levels;
      start = x;
    }
  }
  return levels;
}

}  // namespace imucal::host::calib
