// The calibration JSON's "temperature" object <-> TemperatureTerms (temperature_json.hpp).
#include "model/temperature_json.hpp"

#include <vector>

#include "io/json_read.hpp"

namespace imucal::host {
namespace {

using nlohmann::json;
using Coefs = double[3][kMaxTempDegree];

json rows_json(const Coefs& c, std::uint32_t degree) {
  json rows = json::array();
  for (int i = 0; i < 3; ++i) {
    json row = json::array();
    for (std::uint32_t n = 0; n < degree; ++n) row.push_back(c[i][n]);
    rows.push_back(row);
  }
  return rows;
}

void read_rows(const json& j, const JsonReader& r, const std::string& key, std::uint32_t degree, Coefs& out) {
  const std::vector<double> v = r.number_rows(j, key, 3, degree);
  for (int i = 0; i < 3; ++i) {
    for (std::uint32_t n = 0; n < degree; ++n) out[i][n] = v[static_cast<std::size_t>(i) * degree + n];
  }
}

}  // namespace

json temperature_to_json(const TemperatureTerms<double>& t) {
  if (t.degree == 0) return json();
  json j;
  j["degree"] = t.degree;
  j["reference_c"] = t.t_ref;
  j["min_c"] = t.t_min;
  j["max_c"] = t.t_max;
  j["gyro"] = {{"bias_per_c_n", rows_json(t.gyro_bias, t.degree)},
               {"scale_correction_per_c_n", rows_json(t.gyro_scale, t.degree)}};
  j["accel"] = {{"bias_per_c_n", rows_json(t.accel_bias, t.degree)},
                {"scale_correction_per_c_n", rows_json(t.accel_scale, t.degree)}};
  const bool any_q = t.gyro_quad[0] != 0 || t.gyro_quad[1] != 0 || t.gyro_quad[2] != 0 ||
                     t.accel_quad[0] != 0 || t.accel_quad[1] != 0 || t.accel_quad[2] != 0;
  if (any_q) {
    j["gyro"]["scale_quadratic_per_unit"] = {t.gyro_quad[0], t.gyro_quad[1], t.gyro_quad[2]};
    j["accel"]["scale_quadratic_per_unit"] = {t.accel_quad[0], t.accel_quad[1], t.accel_quad[2]};
  }
  j["model"] =
      "true = M^-1 ((measured - b - beta(dT)) .* (1 + kappa(dT)) - G f), dT = clamp(T, min_c, max_c) - "
      "reference_c (deg C); beta_i = sum_n bias_per_c_n[i][n-1] dT^n (sensor units), kappa_i = sum_n "
      "scale_correction_per_c_n[i][n-1] dT^n (dimensionless); with scale_quadratic_per_unit q: the "
      "bracket before - G f is u, the inverse of d = u + q u^2 (d the bracket without q, per axis)";
  return j;
}

TemperatureTerms<double> temperature_from_json(const json& j, const std::string& source) {
  const JsonReader r(source);
  r.known_keys(j, "temperature", {"degree", "reference_c", "min_c", "max_c", "gyro", "accel", "model"});
  TemperatureTerms<double> t;
  for (const char* k : {"degree", "reference_c", "min_c", "max_c", "gyro", "accel"}) {
    if (!j.contains(k)) r.fail(std::string("temperature.") + k, "is missing");
  }
  t.degree = static_cast<std::uint32_t>(r.integer_in(j["degree"], "temperature.degree", 1, kMaxTempDegree));
  t.t_ref = r.number_in(j["reference_c"], "temperature.reference_c", -100.0, 200.0);
  t.t_min = r.number_in(j["min_c"], "temperature.min_c", -100.0, 200.0);
  t.t_max = r.number_in(j["max_c"], "temperature.max_c", -100.0, 200.0);
  if (!(t.t_min < t.t_max)) r.fail("temperature.min_c", "must be below temperature.max_c");
  struct Part {
    const char* name;
    Coefs* bias;
    Coefs* scale;
  };
  for (const Part& p :
       {Part{"gyro", &t.gyro_bias, &t.gyro_scale}, Part{"accel", &t.accel_bias, &t.accel_scale}}) {
    const std::string key = std::string("temperature.") + p.name;
    r.known_keys(j[p.name], key, {"bias_per_c_n", "scale_correction_per_c_n", "scale_quadratic_per_unit"});
    for (const char* k : {"bias_per_c_n", "scale_correction_per_c_n"}) {
      if (!j[p.name].contains(k)) r.fail(key + "." + k, "is missing (3 rows of degree numbers)");
    }
    read_rows(j[p.name]["bias_per_c_n"], r, key + ".bias_per_c_n", t.degree, *p.bias);
    read_rows(j[p.name]["scale_correction_per_c_n"], r, key + ".scale_correction_per_c_n", t.degree,
              *p.scale);
    if (j[p.name].contains("scale_quadratic_per_unit")) {  // optional: files before it have none
      double* q = std::string(p.name) == "gyro" ? t.gyro_quad : t.accel_quad;
      const std::vector<double> v =
          r.numbers(j[p.name]["scale_quadratic_per_unit"], key + ".scale_quadratic_per_unit", 3);
      for (int i = 0; i < 3; ++i) q[i] = v[static_cast<std::size_t>(i)];
    }
  }
  return t;
}

}  // namespace imucal::host
