// Unit conversion of the five noise terms; see noise_units.hpp.
#include "noise/noise_units.hpp"

#include <cmath>

#include "io/channels.hpp"
#include "io/units.hpp"

namespace imucal::host::noise {
namespace {

nlohmann::ordered_json term(double value, const char* unit, double discrete, const char* discrete_unit) {
  return {{"value", value}, {"unit", unit}, {"discrete", discrete}, {"discrete_unit", discrete_unit}};
}

void customary(nlohmann::ordered_json& t, double value, const char* unit) {
  t["customary"] = value;
  t["customary_unit"] = unit;
}

}  // namespace

SensorKind kind_of_axis(const std::string& a) {
  if (is_one_of(a, kGyroColumns)) return SensorKind::gyro;
  if (is_one_of(a, kAccelColumns)) return SensorKind::accel;
  return SensorKind::generic;
}

nlohmann::ordered_json noise_json(const NoiseTerms& t, SensorKind kind, double f) {
  const double q_step = std::sqrt(12.0) * t.quantization * f;
  const double n_d = t.white * std::sqrt(f);
  const double k_d = t.random_walk / std::sqrt(f);
  const double r_d = t.ramp / f;
  nlohmann::ordered_json j;
  if (kind == SensorKind::gyro) {
    j["quantization"] = term(t.quantization, "rad", q_step, "rad/s");
    customary(j["quantization"], t.quantization * kRadToDeg, "deg");
    j["white"] = term(t.white, "rad/s/sqrt(Hz)", n_d, "rad/s");
    customary(j["white"], t.white * kRadToDeg * 60.0, "deg/sqrt(h)");
    j["bias_instability"] = term(t.bias_instability, "rad/s", t.bias_instability, "rad/s");
    customary(j["bias_instability"], t.bias_instability * kRadToDeg * 3600.0, "deg/h");
    j["random_walk"] = term(t.random_walk, "rad/s^2/sqrt(Hz)", k_d, "rad/s");
    customary(j["random_walk"], t.random_walk * kRadToDeg * 3600.0 * 60.0, "deg/h/sqrt(h)");
    j["ramp"] = term(t.ramp, "rad/s^2", r_d, "rad/s");
    customary(j["ramp"], t.ramp * kRadToDeg * 3600.0 * 3600.0, "deg/h^2");
  } else if (kind == SensorKind::accel) {
    j["quantization"] = term(t.quantization, "m/s", q_step, "m/s^2");
    customary(j["quantization"], t.quantization * 1e3, "mm/s");
    j["white"] = term(t.white, "m/s^2/sqrt(Hz)", n_d, "m/s^2");
    customary(j["white"], t.white / kStandardGravity * 1e6, "ug/sqrt(Hz)");
    j["white"]["velocity_random_walk"] = t.white * 60.0;
    j["white"]["velocity_random_walk_unit"] = "m/s/sqrt(h)";
    j["bias_instability"] = term(t.bias_instability, "m/s^2", t.bias_instability, "m/s^2");
    customary(j["bias_instability"], t.bias_instability / kStandardGravity * 1e6, "ug");
    j["random_walk"] = term(t.random_walk, "m/s^3/sqrt(Hz)", k_d, "m/s^2");
    customary(j["random_walk"], t.random_walk / kStandardGravity * 1e6, "ug/sqrt(s)");
    j["ramp"] = term(t.ramp, "m/s^3", r_d, "m/s^2");
    customary(j["ramp"], t.ramp / kStandardGravity * 1e6, "ug/s");
  } else {
    j["quantization"] = term(t.quantization, "u*s", q_step, "u");
    j["white"] = term(t.white, "u/sqrt(Hz)", n_d, "u");
    j["bias_instability"] = term(t.bias_instability, "u", t.bias_instability, "u");
    j["random_walk"] = term(t.random_walk, "u/s/sqrt(Hz)", k_d, "u");
    j["ramp"] = term(t.ramp, "u/s", r_d, "u");
  }
  j["bias_instability"]["allan_floor"] = std::sqrt(2.0 * std::log(2.0) / kPi) * t.bias_instability;
  j["bias_instability"]["note"] =
      "B of IEEE Std 952: the Allan deviation floor is sqrt(2 ln2/pi) B = 0.664 B";
  return j;
}

TermUnits term_units(NoiseTerm term, SensorKind kind) {
  const auto i = static_cast<int>(term);
  static const TermUnits gyro[5] = {{"rad", kRadToDeg, "deg"},
                                    {"rad/s/sqrt(Hz)", kRadToDeg * 60.0, "deg/sqrt(h)"},
                                    {"rad/s", kRadToDeg * 3600.0, "deg/h"},
                                    {"rad/s^2/sqrt(Hz)", kRadToDeg * 3600.0 * 60.0, "deg/h/sqrt(h)"},
                                    {"rad/s^2", kRadToDeg * 3600.0 * 3600.0, "deg/h^2"}};
  static const TermUnits accel[5] = {{"m/s", 1e3, "mm/s"},
                                     {"m/s^2/sqrt(Hz)", 1e6 / kStandardGravity, "ug/sqrt(Hz)"},
                                     {"m/s^2", 1e6 / kStandardGravity, "ug"},
                                     {"m/s^3/sqrt(Hz)", 1e6 / kStandardGravity, "ug/sqrt(s)"},
                                     {"m/s^3", 1e6 / kStandardGravity, "ug/s"}};
  static const TermUnits generic[5] = {{"u*s", 1.0, "u*s"},
                                       {"u/sqrt(Hz)", 1.0, "u/sqrt(Hz)"},
                                       {"u", 1.0, "u"},
                                       {"u/s/sqrt(Hz)", 1.0, "u/s/sqrt(Hz)"},
                                       {"u/s", 1.0, "u/s"}};
  return kind == SensorKind::gyro ? gyro[i] : kind == SensorKind::accel ? accel[i] : generic[i];
}

}  // namespace imucal::host::noise
