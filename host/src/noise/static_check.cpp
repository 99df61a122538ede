// Static-input check of `imucal allan`; see static_check.hpp.
#include "noise/static_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/recording.hpp"
#include "noise/noise_units.hpp"

namespace imucal::host::noise {
namespace {

std::vector<double> window_means(const std::vector<double>& v, std::size_t w) {
  std::vector<double> out;
  for (std::size_t i = 0; i + w <= v.size(); i += w) {
    long double s = 0;
    for (std::size_t k = i; k < i + w; ++k) s += v[k];
    out.push_back(static_cast<double>(s / static_cast<long double>(w)));
  }
  return out;
}

std::string g3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

std::string g6(double v) {  // a time for the console: 6 digits, not the round-trip 17
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Largest |x - median(x)| and its window index.
std::pair<double, std::size_t> max_excursion(const std::vector<double>& x) {
  const double med = median(x);
  std::pair<double, std::size_t> worst{0.0, 0};
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::fabs(x[i] - med) > worst.first) worst = {std::fabs(x[i] - med), i};
  return worst;
}

}  // namespace

StaticCheck check_static(const std::vector<std::pair<std::string, std::vector<double>>>& axes, double tau0,
                         const std::map<std::string, std::size_t>& labels) {
  StaticCheck c;
  if (!labels.empty()) {
    c.checked.emplace_back("label");
    std::string list;
    bool rotation = false;
    for (const auto& [name, count] : labels) {
      rotation = rotation || name.rfind("rot_", 0) == 0;
      list += (list.empty() ? "" : ", ") + (name.empty() ? std::string("(empty)") : name) + " " +
              std::to_string(count);
    }
    if (labels.size() > 1 || rotation) {
      c.moving = true;
      c.findings.push_back("label column: " + std::to_string(labels.size()) + " distinct labels (" + list +
                           ")" + (rotation ? ", rotations among them" : ""));
    }
  }
  const auto w = static_cast<std::size_t>(std::max(1.0, std::round(1.0 / tau0)));
  const double window_s = static_cast<double>(w) * tau0;
  std::vector<double> accel_means[3];
  bool checked_gyro = false, checked_accel = false;
  for (const auto& [name, v] : axes) {
    const SensorKind k = kind_of_axis(name);
    if (k == SensorKind::generic || v.size() < 4 * w) continue;
    std::vector<double> means = window_means(v, w);
    const auto [dev, at] = max_excursion(means);
    const bool gyro = k == SensorKind::gyro;
    (gyro ? checked_gyro : checked_accel) = true;
    const double limit = gyro ? kGyroMotionRadS : kAccelMotionMS2;
    if (dev > limit) {
      c.moving = true;
      c.findings.push_back(name + ": the " + g6(window_s) +
                           " s mean at t = " + g6(static_cast<double>(at) * window_s) + " s is " +
                           (gyro ? g3(dev * 180.0 / 3.14159265358979323846) + " deg/s" : g3(dev) + " m/s^2") +
                           " from the record's median (at rest it stays within " +
                           (gyro ? std::string("2 deg/s") : std::string("0.3 m/s^2")) + ")");
    }
    if (!gyro) accel_means[name[1] - 'x'] = std::move(means);
  }
  if (!accel_means[0].empty() && !accel_means[1].empty() && !accel_means[2].empty()) {
    std::vector<double> mag(accel_means[0].size());
    for (std::size_t i = 0; i < mag.size(); ++i)
      mag[i] = std::hypot(accel_means[0][i], accel_means[1][i], accel_means[2][i]);
    const auto [dev, at] = max_excursion(mag);
    if (dev > kAccelMotionMS2) {
      c.moving = true;
      c.findings.push_back("accel magnitude: the " + g6(window_s) +
                           " s mean at t = " + g6(static_cast<double>(at) * window_s) + " s is " + g3(dev) +
                           " m/s^2 from the record's median (at rest it stays within 0.3 m/s^2)");
    }
  }
  if (checked_gyro) c.checked.emplace_back("gyro");
  if (checked_accel) c.checked.emplace_back("accel");
  return c;
}

}  // namespace imucal::host::noise
