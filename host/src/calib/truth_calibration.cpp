// The "fit" calibration of `imucal train`: see truth_calibration.hpp.
#include "calib/truth_calibration.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "io/channels.hpp"
#include "io/errors.hpp"

namespace imucal::host::calib {

using Eigen::Index;
using Eigen::MatrixXd;

Calibration fit_truth_calibration(const std::vector<Recording>& recs, const std::string& source) {
  const std::vector<std::string> need = sensor_and_truth_columns();
  Index n = 0;
  for (const auto& r : recs) {
    for (const auto& c : need) {
      if (!r.has(c))
        throw InputError(source + ": 'calibration': \"fit\" needs column '" + c + "' in " + r.source);
    }
  }
  // Rows with a non-finite value (NaN truth: the masked rows of `imucal truth`) are left out.
  auto usable = [&](const Recording& r, std::size_t i) {
    for (const auto& c : need) {
      if (!std::isfinite(r.col(c)[i])) return false;
    }
    return true;
  };
  for (const auto& r : recs) {
    for (std::size_t i = 0; i < r.rows(); ++i) n += usable(r, i) ? 1 : 0;
  }
  if (n < 8)
    throw InputError(source + ": 'calibration': \"fit\" needs rows with finite gyro, accel and truth values");
  MatrixXd Ag(n, 7), Aa(n, 4), Yg(n, 3), Ya(n, 3);
  Index k = 0;
  for (const auto& r : recs) {
    for (std::size_t i = 0; i < r.rows(); ++i) {
      if (!usable(r, i)) continue;
      for (int a = 0; a < 3; ++a) {
        Ag(k, a) = r.col(need[6 + a])[i];
        Ag(k, 3 + a) = r.col(need[9 + a])[i];
        Aa(k, a) = r.col(need[9 + a])[i];
        Yg(k, a) = r.col(need[a])[i];
        Ya(k, a) = r.col(need[3 + a])[i];
      }
      Ag(k, 6) = 1.0;
      Aa(k, 3) = 1.0;
      ++k;
    }
  }
  // Regularised towards M = I, b = 0, G = 0: an axis the recordings do not excite (e.g. x and y
  // in a z-up step-rates run) keeps its prior instead of making the fit singular:
  //   (A^T A + lambda I) X = A^T Y + lambda X0,   lambda = 1e-6 max diag(A^T A).
  // G is fitted only when the true specific force varies on every axis (std > 0.05 m/s^2 along the
  // weakest direction); with a fixed attitude it is indistinguishable from the bias.
  const MatrixXd fa = Ag.middleCols(3, 3).rowwise() - Ag.middleCols(3, 3).colwise().mean();
  const double weakest =
      Eigen::JacobiSVD<MatrixXd>(fa / std::sqrt(static_cast<double>(n))).singularValues().minCoeff();
  const bool with_g = weakest > 0.05;
  auto solve = [](const MatrixXd& A, const MatrixXd& Y, const MatrixXd& X0) {
    MatrixXd N = A.transpose() * A;
    const double lambda = 1e-6 * N.diagonal().maxCoeff();
    N.diagonal().array() += lambda;
    return MatrixXd(N.ldlt().solve(A.transpose() * Y + lambda * X0));
  };
  MatrixXd Ag4(n, 4);
  Ag4 << Ag.leftCols(3), Ag.col(6);
  MatrixXd X0g = MatrixXd::Zero(with_g ? 7 : 4, 3), X0a = MatrixXd::Zero(4, 3);
  X0g.topRows(3).setIdentity();
  X0a.topRows(3).setIdentity();
  const MatrixXd xg = solve(with_g ? Ag : Ag4, Yg, X0g), xa = solve(Aa, Ya, X0a);  // coefficients x 3
  Calibration cal;
  cal.gyro.matrix = xg.topRows(3).transpose();
  if (with_g) {
    cal.g_sensitivity = xg.middleRows(3, 3).transpose();
    cal.has_g_sensitivity = true;
  }
  cal.gyro.bias = xg.bottomRows(1).transpose();
  cal.accel.matrix = xa.topRows(3).transpose();
  cal.accel.bias = xa.row(3).transpose();
  cal.quality = {{"method", "lsq against truth columns (imucal train)"}, {"samples", n}};
  return cal;
}

}  // namespace imucal::host::calib
