// The optional "temperature" object of a calibration / model JSON (docs/interfaces.md): the
// temperature terms of common/include/imucal/temperature.hpp,
//   correction  x = M^-1 ((y - b - beta(dT)) .* (1 + kappa(dT)) - G f),
//   dT = clamp(T, min_c, max_c) - reference_c,  beta_i = sum_n bias[i][n-1] dT^n,
//   kappa_i = sum_n scale_correction[i][n-1] dT^n,
// as
//   "temperature": {"degree": N, "reference_c": ..., "min_c": ..., "max_c": ...,
//                   "gyro":  {"bias_per_c_n": [[x: c1..cN], [y], [z]], "scale_correction_per_c_n": ...},
//                   "accel": {...}, "model": "<the equation, informational>"}
// bias_per_c_n[i][n-1] in the sensor's units per degC^n, scale_correction_per_c_n in 1 per degC^n.
// A file without the key has no temperature terms (degree 0), as every file before them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "imucal/temperature.hpp"

namespace imucal::host {

// Nothing (null) for degree 0.
nlohmann::json temperature_to_json(const TemperatureTerms<double>& t);
// Throws InputError "SOURCE: 'temperature.KEY' ..." on a bad degree, range, row length or value.
TemperatureTerms<double> temperature_from_json(const nlohmann::json& j, const std::string& source);

}  // namespace imucal::host
