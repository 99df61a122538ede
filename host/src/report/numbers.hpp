// Numbers as the report prints them, always beside a unit: whole numbers in full, 1000..1e9 with
// one decimal, else 4 significant digits (%.4g); "n/a" for a missing or non-finite value; and the conversions
// to the customary units of the tables and plots (io/units.hpp: 1 deg/h = pi / 648000 rad/s, 1 ug
// = 9.80665e-6 m/s^2).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace imucal::host::report {

std::string num(double v, int significant = 4);
std::string num(const nlohmann::json& v, int significant = 4);  // null / non-number: "n/a"
std::string with_unit(double v, const std::string& unit, int significant = 4);
double number_or_nan(const nlohmann::json& v);
// j[key] when j is an object holding key, else a null value (never throws).
const nlohmann::json& at(const nlohmann::json& j, const std::string& key);

// A value held in `units` (rad/s, deg/s, m/s2, m/s^2, g, counts, rad, deg) in the customary unit
// of its kind: rate -> deg/h, specific force -> ug, angle -> deg; counts stay counts.
struct Customary {
  double factor = 1.0;  // customary = factor * value
  std::string unit;
};
Customary customary_of(const std::string& units);

}  // namespace imucal::host::report
