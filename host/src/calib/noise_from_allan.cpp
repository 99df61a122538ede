// The classical sigmas' noise inputs from an `imucal allan` JSON; see noise_from_allan.hpp.
#include "calib/noise_from_allan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "noise/noise_fit.hpp"

namespace imucal::host::calib {
namespace {

using nlohmann::json;

constexpr double kBiasFactor = noise::kBiasInstabilityFactor;  // 2 ln2 / pi

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// The number at j[key], which must be one (finite, >= 0).
double number_at(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number())
    throw InputError(where + "." + key + ": expected a number");
  const double v = j[key].get<double>();
  if (!std::isfinite(v) || v < 0.0) throw InputError(where + "." + key + ": expected a finite number >= 0");
  return v;
}

AllanSensorNoise sensor(const json& j, const std::string& path, const char* axes[3], const char* unit,
                        const char* k_unit) {
  AllanSensorNoise s;
  std::string fitted, without_end;
  double end = 0.0;
  int floors = 0;
  for (int a = 0; a < 3; ++a) {
    const std::string axis = axes[a];
    if (!j.contains("noise") || !j["noise"].contains(axis)) continue;
    const std::string where = path + ": noise." + axis;
    const json& ax = j.contains("axes") ? j["axes"].value(axis, json()) : json();
    if (!ax.is_object() || ax.value("unit", "") != unit) {
      throw InputError(path + ": axes." + axis + ".unit is " +
                       (ax.is_object() && ax.contains("unit") ? ax["unit"].dump() : std::string("missing")) +
                       ", expected \"" + unit + "\" (--noise-from takes an allan run in SI)");
    }
    s.present = true;
    fitted += (fitted.empty() ? "" : " ") + axis;
    s.random_walk = std::max(s.random_walk, number_at(j["noise"][axis].value("random_walk", json()), "value",
                                                      where + ".random_walk"));
    const json bi = j["noise"][axis].value("bias_instability", json());
    const double b = number_at(bi, "value", where + ".bias_instability");
    if (b > 0.0 && bi.contains("sigma") && bi["sigma"].is_number()) {
      const double sb = number_at(bi, "sigma", where + ".bias_instability");
      s.floor[static_cast<std::size_t>(a)] = kBiasFactor * b * b;
      s.floor_sigma[static_cast<std::size_t>(a)] = 2.0 * kBiasFactor * b * sb;
      ++floors;
    }
    const json band = j.contains("noise_fit") && j["noise_fit"].contains(axis)
                          ? j["noise_fit"][axis].value("flicker_band", json())
                          : json();
    if (band.is_object() && band.contains("end_s") && band["end_s"].is_number()) {
      end = std::max(end, number_at(band, "end_s", path + ": noise_fit." + axis + ".flicker_band"));
    } else {
      without_end += (without_end.empty() ? "" : " ") + axis;
    }
  }
  if (!s.present) return s;
  s.band_end_s = without_end.empty() ? end : 0.0;
  s.fit_floor = s.floor;
  s.fit_floor_sigma = s.floor_sigma;
  if (!(s.band_end_s > 0.0)) s.floor = s.floor_sigma = {};
  s.note = fitted + ": K " +
           (s.random_walk > 0.0 ? num(s.random_walk) + " " + k_unit : "0 (pinned: not modelled)") +
           ", flicker band end " +
           (s.band_end_s > 0.0
                ? num(s.band_end_s) + " s (the largest)"
                : "none (" + without_end + (without_end.find(' ') == std::string::npos ? " shows" : " show") +
                      " none: the default rule)") +
           (s.band_end_s > 0.0 ? ", flicker floor from B on " + std::to_string(floors) + " of the axes (lsq)"
                               : "");
  return s;
}

}  // namespace

AllanNoise read_allan_noise(const std::string& path) {
  json j;
  try {
    j = json::parse(read_file(path));
  } catch (const json::exception& e) {
    throw InputError(path + ": not JSON (" + std::string(e.what()) + ")");
  }
  if (!j.is_object() || j.value("format", "") != "imucal.allan") {
    throw InputError(
        path + ": not an imucal allan result (format \"imucal.allan\"; write one with imucal allan -o)");
  }
  const char* gyro[3] = {"gx", "gy", "gz"};
  const char* accel[3] = {"ax", "ay", "az"};
  AllanNoise n;
  n.gyro = sensor(j, path, gyro, "rad/s", "rad/s/sqrt(s)");
  n.accel = sensor(j, path, accel, "m/s^2", "m/s^2/sqrt(s)");
  if (j.contains("sensor_id")) {
    if (!j["sensor_id"].is_string()) throw InputError(path + ": sensor_id: expected a string");
    n.sensor_id = j["sensor_id"].get<std::string>();
    if (n.sensor_id == "unknown") n.sensor_id.clear();
  }
  if (!n.gyro.present && !n.accel.present) {
    throw InputError(path +
                     ": no fitted gx gy gz ax ay az axis (was imucal allan run with --no-fit, or on "
                     "other columns?)");
  }
  return n;
}

}  // namespace imucal::host::calib
