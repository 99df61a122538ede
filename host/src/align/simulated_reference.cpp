#include "align/simulated_reference.hpp"

#include <cmath>
#include <random>

#include "align/cubic_spline.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"

namespace imucal::host::align {

Recording simulated_reference(const Recording& imu, const SimulatedClock& k) {
  const std::vector<double>& t = imu.col(kTimeColumn);
  std::vector<std::vector<double>> y;
  for (int c = 0; c < (k.with_accel ? 6 : 3); ++c) y.push_back(imu.col(kTruthColumns[c]));
  const CubicSpline truth(t, y);
  std::mt19937_64 gen(k.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double t_first = t.front() + k.start_trim, t_last = t.back() - k.end_trim;
  const double tau_start = (1.0 + k.skew) * t_first + k.offset_s;
  Recording r;
  r.source = "simulated reference";
  r.column_order = {"t", "gx", "gy", "gz"};
  if (k.with_accel) r.column_order.insert(r.column_order.end(), {"ax", "ay", "az"});
  std::vector<std::vector<double>> cols(r.column_order.size());
  std::size_t hint = 0;
  double prev = -1e300;
  for (long j = 0;; ++j) {
    double tau = tau_start + double(j) / k.rate_hz + k.jitter_s * unit(gen);
    if (tau <= prev) tau = prev + 1e-6 / k.rate_hz;  // stamps stay increasing under large jitter
    const double ti = (tau - k.offset_s) / (1.0 + k.skew);
    if (ti > t_last) break;
    if (ti < t.front()) continue;
    prev = tau;
    hint = truth.interval(ti, hint);
    Eigen::Vector3d g(truth.value(0, ti, hint), truth.value(1, ti, hint), truth.value(2, ti, hint));
    g = k.frame * g;
    cols[0].push_back(tau);
    for (int c = 0; c < 3; ++c) cols[1 + c].push_back(g(c) + k.noise * unit(gen));
    if (k.with_accel) {
      Eigen::Vector3d a(truth.value(3, ti, hint), truth.value(4, ti, hint), truth.value(5, ti, hint));
      a = k.frame * a;
      for (int c = 0; c < 3; ++c) cols[4 + c].push_back(a(c) + k.accel_noise * unit(gen));
    }
  }
  if (cols[0].size() < 10) throw InputError("simulated reference: fewer than 10 samples");
  for (std::size_t c = 0; c < cols.size(); ++c) r.numeric[r.column_order[c]] = std::move(cols[c]);
  for (std::size_t i = 0; i < r.numeric["t"].size(); ++i) r.line.push_back(i + 2);
  return r;
}

}  // namespace imucal::host::align
