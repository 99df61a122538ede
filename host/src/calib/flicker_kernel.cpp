#include "calib/flicker_kernel.hpp"

#include <cmath>
#include <limits>

namespace imucal::host::calib {
namespace {

double p2(double x) { return x == 0.0 ? 0.0 : x * x * std::log(std::abs(x)) / 2.0 - 0.75 * x * x; }

}  // namespace

double flicker_window_kernel(double a, double b, double c, double d) {
  const double t1 = b - a, t2 = d - c;
  if (!(t1 > 0.0) || !(t2 > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return -(p2(b - c) - p2(a - c) - p2(b - d) + p2(a - d)) / (t1 * t2);
}

double flicker_difference_factor(const Pose& p1, const Pose& p2) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (p1.windows.empty() || p2.windows.empty()) return nan;
  const std::size_t file = p1.windows.front().file;
  double n1 = 0.0, n2 = 0.0;
  for (const auto& w : p1.windows) {
    if (w.file != file) return nan;
    n1 += w.samples;
  }
  for (const auto& w : p2.windows) {
    if (w.file != file) return nan;
    n2 += w.samples;
  }
  if (!(n1 > 0.0) || !(n2 > 0.0)) return nan;
  // The windows of both poses with their signed weights.
  std::vector<PoseWindow> all;
  std::vector<double> weight;
  for (const auto& w : p1.windows) {
    all.push_back(w);
    weight.push_back(w.samples / n1);
  }
  for (const auto& w : p2.windows) {
    all.push_back(w);
    weight.push_back(-w.samples / n2);
  }
  double sum = 0.0;
  for (std::size_t j = 0; j < all.size(); ++j) {
    for (std::size_t l = 0; l < all.size(); ++l) {
      sum += weight[j] * weight[l] *
             flicker_window_kernel(all[j].t_start, all[j].t_end, all[l].t_start, all[l].t_end);
    }
  }
  return sum / (2.0 * std::log(2.0));
}

double flicker_excess_with_level_error(double w, double c, double c_sigma, double f) {
  const double s2 = w + (c + c_sigma) * f;
  return c * f + (s2 > 0.0 ? f * f * c_sigma * c_sigma / s2 : 0.0);
}

}  // namespace imucal::host::calib
