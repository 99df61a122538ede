// The unit tables of units.hpp: names <-> codes, and the factors to SI.
#include "io/units.hpp"

#include <cstdint>

namespace imucal::host {
namespace {

template <typename Unit>
std::string name_of(const std::array<const char*, 3>& names, Unit u) {
  const auto i = static_cast<std::uint32_t>(u);
  return i < names.size() ? names[i] : "?";
}

template <typename Unit>
std::optional<Unit> unit_of(const std::array<const char*, 3>& names, const std::string& name) {
  for (std::uint32_t i = 0; i < names.size(); ++i) {
    if (name == names[i]) return static_cast<Unit>(i);
  }
  return std::nullopt;
}

// "a, b or c"
std::string names_text(const std::array<const char*, 3>& names) {
  return std::string(names[0]) + ", " + names[1] + " or " + names[2];
}

}  // namespace

std::string unit_name(GyroUnit u) { return name_of(kGyroUnitNames, u); }
std::string unit_name(AccelUnit u) { return name_of(kAccelUnitNames, u); }

std::optional<GyroUnit> gyro_unit_from_name(const std::string& name) {
  return unit_of<GyroUnit>(kGyroUnitNames, name);
}
std::optional<AccelUnit> accel_unit_from_name(const std::string& name) {
  return unit_of<AccelUnit>(kAccelUnitNames, name);
}

std::string gyro_unit_names_text() { return names_text(kGyroUnitNames); }
std::string accel_unit_names_text() { return names_text(kAccelUnitNames); }

double si_factor(GyroUnit u) { return u == GyroUnit::kDegPerS ? kDegToRad : 1.0; }
double si_factor(AccelUnit u) { return u == AccelUnit::kG ? kStandardGravity : 1.0; }

GyroUnit held_unit(GyroUnit u) { return u == GyroUnit::kCounts ? GyroUnit::kCounts : GyroUnit::kRadPerS; }
AccelUnit held_unit(AccelUnit u) { return u == AccelUnit::kCounts ? AccelUnit::kCounts : AccelUnit::kMPerS2; }

}  // namespace imucal::host
