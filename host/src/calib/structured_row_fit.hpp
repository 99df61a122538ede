// One output row of the structured classical model, shared by the temperature fit
// (temperature_fit.hpp) and the fit on holds (hold_fit.hpp). Per sensor and output axis i:
//   y_i = b_i + beta_i(u) + (s_i + q_i s_i^2) / (1 + kappa_i(u)),   s_i = M_i . x + G_i . f
//   beta_i = sum_{n=1..N} beta_in u^n,  kappa_i = sum_{n=1..N} kappa_in u^n,  u = (T - T_ref) / h
// x the true input (rad/s or m/s^2), f the true specific force (m/s^2; G only on gyro rows), y the
// measured mean of one window, T its mean temperature (deg C), h a scale so that |u| <= 1. Units:
// the recording's; q per sensor unit, G rad/s per m/s^2. common/include/imucal/temperature.hpp is
// the runtime's inverse of the same model.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/calibration.hpp"

namespace imucal::host::calib {

struct RowObs {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();  // the window's true input
  Eigen::Vector3d f = Eigen::Vector3d::Zero();  // the window's true specific force (gyro rows' G), m/s^2
  double y = 0.0;                               // the window's measured mean
  double u = 0.0;                               // dT / h
  double w = 0.0;                               // weight: samples
  double temp_c = 0.0;                          // the window's mean temperature
};

// Which parameters a row fits: b, m (3), beta (N), kappa (N), [q], [g (3)] in this order.
struct RowLayout {
  int N = 1;  // polynomial degree in u, 0..3
  bool quadratic = false, g_sens = false;
  int iq() const { return 4 + 2 * N; }
  int ig() const { return iq() + (quadratic ? 1 : 0); }
  int size() const { return ig() + (g_sens ? 3 : 0); }
  // the first Gauss-Newton step solves the part of the model linear in its parameters (kappa = q = 0)
  bool linear(int c) const { return c < 4 + N || (g_sens && c >= ig()); }
};

struct RowFit {
  double b = 0.0;
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  std::vector<double> beta, kappa;              // in u: coefficient of u^n
  double q = 0.0;                               // quadratic scale, 1 per sensor unit (0 unless fitted)
  Eigen::Vector3d g = Eigen::Vector3d::Zero();  // the gyro row of G, rad/s per m/s^2 (0 unless fitted)
  // 1-sigma of g from the windows' scatter: s^2 (J^T W J)^-1 at the solution, s^2 = sum w r^2 / (K - P)
  // (K windows, P parameters; the windows taken as independent, so optimistic when the bias drifts)
  Eigen::Vector3d g_sigma = Eigen::Vector3d::Zero();
  double rms = 0.0;  // sample-weighted window residual RMS
  // variance inflation factors (1 / (1 - R^2) of each column on the others) of kappa_n and q: above
  // kMaxInflation the term is not separable from the others on these windows
  std::vector<double> inflation_kappa;
  double inflation_q = 0.0;
};

inline constexpr double kMaxInflation = 1e3;

// The model at o for the parameters of f.
double row_model(const RowObs& o, const RowFit& f);

// Gauss-Newton on sum w (y - model)^2 from the linear solution. Returns false when the columns are
// rank-deficient (a parameter the windows do not observe).
bool fit_row(const std::vector<RowObs>& obs, const RowLayout& layout, RowFit& fit);

// G is observable on a gyro row when its windows' specific forces span all three directions: the
// smallest eigenvalue of their weighted scatter above (g / 4)^2 (six-position poses: g^2 / 3).
bool g_observable(const std::vector<RowObs>& obs);

// The number of distinct levels of x_i among the windows (levels closer than 5 % of the largest
// |x_i| count once): q_i needs three (e.g. -K, 0, +K).
int distinct_levels(const std::vector<RowObs>& obs, int i);

// Writes row i of a fit into cal: b_i and M_i of the gyro (gyro) or accel, G_i when g_fitted, the
// polynomial coefficients per degC^n (the fit's are per u^n, u = dT / h) and q_i.
void store_row(const RowFit& f, bool gyro, int i, double h, bool g_fitted, Calibration& cal);

}  // namespace imucal::host::calib
