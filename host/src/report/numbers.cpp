// Report numbers and units: see numbers.hpp.
#include "report/numbers.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "io/units.hpp"

namespace imucal::host::report {

std::string num(double v, int significant) {
  if (!std::isfinite(v)) return "n/a";
  char b[40];
  if (v == 0.0) v = 0.0;  // no "-0"
  const double a = std::abs(v);
  if (a < 1e15 && v == std::floor(v) && (a >= 1.0 || v == 0.0))
    std::snprintf(b, sizeof b, "%.0f", v);  // counts, epochs: every digit
  else if (a >= 1e3 && a < 1e9)
    std::snprintf(b, sizeof b, "%.1f", v);  // 10009.9 ppm, not 1.001e+04
  else
    std::snprintf(b, sizeof b, "%.*g", significant, v);
  return b;
}

double number_or_nan(const nlohmann::json& v) {
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

std::string num(const nlohmann::json& v, int significant) { return num(number_or_nan(v), significant); }

std::string with_unit(double v, const std::string& unit, int significant) {
  const std::string n = num(v, significant);
  return n == "n/a" || unit.empty() ? n : n + " " + unit;
}

Customary customary_of(const std::string& u) {
  if (u == "rad/s") return {kDegPerHourPerRadPerS, "deg/h"};
  if (u == "deg/s") return {3600.0, "deg/h"};
  if (u == "m/s2" || u == "m/s^2") return {kUgPerMPerS2, "ug"};
  if (u == "g") return {1e6, "ug"};
  if (u == "rad") return {180.0 / M_PI, "deg"};
  return {1.0, u};
}

const nlohmann::json& at(const nlohmann::json& j, const std::string& key) {
  static const nlohmann::json null;
  if (!j.is_object()) return null;
  const auto it = j.find(key);
  return it == j.end() ? null : *it;
}

}  // namespace imucal::host::report
