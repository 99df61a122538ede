// Unit-tagged noise terms for the report. `value` is SI continuous; `discrete` is the same term
// at the sample rate f = 1/tau0 (the Kalibr / discrete-time convention):
//   quantization Q [rad | m/s]            discrete: the output's rate step sqrt(12) Q f [rad/s | m/s^2]
//                                         (Q = step / sqrt(12) for a uniform quantiser, IEEE 952)
//   white N [rad/s/sqrt(Hz) | m/s^2/sqrt(Hz)]  discrete: per-sample std N sqrt(f) [rad/s | m/s^2]
//   bias_instability B [rad/s | m/s^2]    discrete: B (rate independent); Allan floor = 0.664 B
//   random_walk K [rad/s^2/sqrt(Hz) | m/s^3/sqrt(Hz)]  discrete: per-sample bias step K / sqrt(f)
//   ramp R [rad/s^2 | m/s^3]              discrete: per-sample rate change R / f
// Customary units beside: gyro deg, deg/sqrt(h), deg/h, deg/h/sqrt(h), deg/h^2; accel mm/s,
// ug/sqrt(Hz) (and m/s/sqrt(h)), ug, ug/sqrt(s), ug/s. A `generic` axis (e.g. fractional
// frequency) keeps the data's unit "u".
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "noise/noise_fit.hpp"

namespace imucal::host::noise {

enum class SensorKind { gyro, accel, generic };

// gx gy gz -> gyro, ax ay az -> accel, anything else -> generic.
SensorKind kind_of_axis(const std::string& axis);

nlohmann::ordered_json noise_json(const NoiseTerms& t, SensorKind kind, double rate_hz);

enum class NoiseTerm { quantization, white, bias_instability, random_walk, ramp };

// A term's SI unit, and the factor and unit of its customary form above (generic: 1 and the SI
// unit "u..."), for the slope readings and the console.
struct TermUnits {
  const char* si;
  double customary_factor;
  const char* customary;
};
TermUnits term_units(NoiseTerm term, SensorKind kind);

}  // namespace imucal::host::noise
