#include "model/calibration.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

#include <Eigen/LU>

#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/json_read.hpp"
#include "io/units.hpp"
#include "model/temperature_json.hpp"

namespace imucal::host {
namespace {

using nlohmann::json;

SensorCal read_sensor(const json& j, const JsonReader& r, const std::string& name,
                      const std::string& default_units) {
  if (!j.is_object()) r.fail(name, "must be an object with bias and matrix");
  if (name == "gyro")
    r.known_keys(j, name, {"bias", "matrix", "units", "range", "g_sensitivity"});
  else
    r.known_keys(j, name, {"bias", "matrix", "units", "range"});
  if (!j.contains("bias") || !j.contains("matrix")) r.fail(name, "needs 'bias' and 'matrix'");
  SensorCal s;
  s.bias = r.vec3(j["bias"], name + ".bias");
  s.matrix = r.mat3(j["matrix"], name + ".matrix");
  s.units = j.contains("units") ? r.string(j["units"], name + ".units") : default_units;
  if (j.contains("range")) s.range = r.non_negative(j["range"], name + ".range");
  if (std::abs(s.matrix.determinant()) < 1e-9) r.fail(name + ".matrix", "is singular");
  return s;
}

std::uint32_t gyro_units_code(const std::string& u, const std::string& src) {
  if (const auto code = gyro_unit_from_name(u)) return static_cast<std::uint32_t>(*code);
  throw InputError(src + ": gyro units '" + u + "' (expected " + gyro_unit_names_text() + ")");
}
std::uint32_t accel_units_code(const std::string& u, const std::string& src) {
  if (const auto code = accel_unit_from_name(u)) return static_cast<std::uint32_t>(*code);
  throw InputError(src + ": accel units '" + u + "' (expected " + accel_unit_names_text() + ")");
}

}  // namespace

json vector3_json(const Eigen::Vector3d& v) { return json::array({v(0), v(1), v(2)}); }

json matrix3_json(const Eigen::Matrix3d& m) {
  json rows = json::array();
  for (int r = 0; r < 3; ++r) rows.push_back(json::array({m(r, 0), m(r, 1), m(r, 2)}));
  return rows;
}

json calibration_to_json(const Calibration& cal) {
  json j;
  j["format"] = "imucal.calibration";
  j["version"] = 1;
  j["sensor_id"] = cal.sensor_id;
  j["rate_hz"] = cal.rate_hz;
  j["gyro"] = {{"bias", vector3_json(cal.gyro.bias)},
               {"matrix", matrix3_json(cal.gyro.matrix)},
               {"units", cal.gyro.units}};
  if (cal.gyro.range > 0) j["gyro"]["range"] = cal.gyro.range;
  if (cal.has_g_sensitivity) j["gyro"]["g_sensitivity"] = matrix3_json(cal.g_sensitivity);
  j["accel"] = {{"bias", vector3_json(cal.accel.bias)},
                {"matrix", matrix3_json(cal.accel.matrix)},
                {"units", cal.accel.units}};
  if (cal.accel.range > 0) j["accel"]["range"] = cal.accel.range;
  if (cal.temperature.degree > 0) j["temperature"] = temperature_to_json(cal.temperature);
  j["quality"] = cal.quality;
  return j;
}

Calibration calibration_from_json(const json& j, const std::string& src) try {
  if (!j.is_object()) throw InputError(src + ": not a JSON object");
  const std::string format = j.value("format", "");
  if (format != "imucal.calibration" && format != "imucal.model") {
    throw InputError(src + ": 'format' must be \"imucal.calibration\" or \"imucal.model\", got \"" + format +
                     "\"");
  }
  if (!j.contains("version") || !j["version"].is_number_integer())
    throw InputError(src + ": 'version' must be an integer");
  const int version = j["version"].get<int>();
  if (version < 1) throw InputError(src + ": 'version' must be >= 1");
  if (version > 1)
    throw InputError(src + ": version " + std::to_string(version) + " is newer than this imucal (1)");
  Calibration cal;
  const JsonReader r(src);
  // Unknown keys are refused by name: a misspelt key would otherwise be dropped without a word
  // (`g_sensitivty`: no G; `unit`: a raw-count calibration labelled SI). An imucal.model also
  // holds the network, the trainer's summary and inspect's blob facts.
  if (format == "imucal.model")
    r.known_keys(j, "",
                 {"format", "version", "sensor_id", "rate_hz", "gyro", "accel", "temperature", "quality",
                  "nn", "training", "blob"});
  else if (j.contains("nn"))
    r.fail("nn", "is read only in an imucal.model document: set \"format\": \"imucal.model\"");
  else
    r.known_keys(j, "",
                 {"format", "version", "sensor_id", "rate_hz", "gyro", "accel", "temperature", "quality"});
  if (!j.contains("gyro") || !j.contains("accel")) throw InputError(src + ": needs 'gyro' and 'accel'");
  cal.gyro = read_sensor(j["gyro"], r, "gyro", unit_name(GyroUnit::kRadPerS));
  cal.accel = read_sensor(j["accel"], r, "accel", unit_name(AccelUnit::kMPerS2));
  if (j["gyro"].contains("g_sensitivity")) {
    cal.g_sensitivity = r.mat3(j["gyro"]["g_sensitivity"], "gyro.g_sensitivity");
    cal.has_g_sensitivity = true;
  }
  cal.sensor_id = j.contains("sensor_id") ? r.string(j["sensor_id"], "sensor_id") : std::string("unknown");
  if (j.contains("rate_hz")) cal.rate_hz = r.non_negative(j["rate_hz"], "rate_hz");
  if (j.contains("quality")) cal.quality = j["quality"];
  if (j.contains("temperature") && !j["temperature"].is_null()) {
    cal.temperature = temperature_from_json(j["temperature"], src);
  }
  gyro_units_code(cal.gyro.units, src);
  accel_units_code(cal.accel.units, src);
  return cal;
} catch (const json::exception& e) {  // a value of another type than the key takes (found by fuzz/)
  throw InputError(src + ": a key holds a value of the wrong type (" + e.what() +
                   "): see docs/interfaces.md for the types");
}

Calibration read_calibration(const std::string& path) {
  json j;
  try {
    j = json::parse(read_file(path));
  } catch (const json::exception& e) {  // parse_error, and out_of_range (a number beyond a double)
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  return calibration_from_json(j, path);
}

void write_calibration(const std::string& path, const Calibration& cal) {
  write_file_atomic(path, calibration_to_json(cal).dump(2) + "\n");
}

namespace {

// A finite double the blob's float cannot hold would become inf there (found by fuzz/): refused by key.
float to_float(double v, const std::string& key) {
  const auto f = static_cast<float>(v);
  if (std::isfinite(v) && !std::isfinite(f)) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    throw InputError("'" + key + "' holds " + text +
                     ", beyond the range of the blob's float (|v| <= 3.4e38): check the value");
  }
  return f;
}

// The same for the temperature terms (converted together by common/ convert_temperature_terms).
void require_float_terms(const TemperatureTerms<double>& in, const TemperatureTerms<float>& out) {
  auto lost = [](double d, float f) { return std::isfinite(d) && !std::isfinite(f); };
  bool bad = lost(in.t_ref, out.t_ref) || lost(in.t_min, out.t_min) || lost(in.t_max, out.t_max);
  for (int i = 0; i < 3; ++i) {
    bad = bad || lost(in.gyro_quad[i], out.gyro_quad[i]) || lost(in.accel_quad[i], out.accel_quad[i]);
    for (std::uint32_t n = 0; n < kMaxTempDegree; ++n)
      bad = bad || lost(in.gyro_bias[i][n], out.gyro_bias[i][n]) ||
            lost(in.gyro_scale[i][n], out.gyro_scale[i][n]) ||
            lost(in.accel_bias[i][n], out.accel_bias[i][n]) ||
            lost(in.accel_scale[i][n], out.accel_scale[i][n]);
  }
  if (bad)
    throw InputError(
        "'temperature' holds a value beyond the range of the blob's float (|v| <= 3.4e38): "
        "check its coefficients and temperatures");
}

}  // namespace

Model calibration_to_model(const Calibration& cal) {
  Model m;
  const std::string& id = cal.sensor_id;
  if (id.size() >= kSensorIdBytes)
    throw InputError("sensor_id '" + id + "' is longer than " + std::to_string(kSensorIdBytes - 1) +
                     " characters");
  for (char c : id) {
    if (c < 0x20 || c > 0x7e) throw InputError("sensor_id '" + id + "' must be printable ASCII");
  }
  std::memset(m.sensor_id, 0, sizeof m.sensor_id);
  std::memcpy(m.sensor_id, id.data(), id.size());
  m.sample_rate_hz = to_float(cal.rate_hz, "rate_hz");
  m.gyro.units = gyro_units_code(cal.gyro.units, "calibration");
  m.accel.units = accel_units_code(cal.accel.units, "calibration");
  for (int r = 0; r < 3; ++r) {
    m.gyro.bias[r] = to_float(cal.gyro.bias(r), "gyro.bias");
    m.accel.bias[r] = to_float(cal.accel.bias(r), "accel.bias");
    for (int c = 0; c < 3; ++c) {
      m.gyro.matrix[3 * r + c] = to_float(cal.gyro.matrix(r, c), "gyro.matrix");
      m.accel.matrix[3 * r + c] = to_float(cal.accel.matrix(r, c), "accel.matrix");
      m.gyro_g_sensitivity[3 * r + c] =
          cal.has_g_sensitivity ? to_float(cal.g_sensitivity(r, c), "gyro.g_sensitivity") : 0.0f;
    }
  }
  m.gyro.range = to_float(cal.gyro.range, "gyro.range");
  m.accel.range = to_float(cal.accel.range, "accel.range");
  convert_temperature_terms(cal.temperature, m.temperature);
  require_float_terms(cal.temperature, m.temperature);
  return m;
}

Calibration model_to_calibration(const Model& m) {
  Calibration cal;
  cal.sensor_id = std::string(m.sensor_id, strnlen(m.sensor_id, kSensorIdBytes));
  cal.rate_hz = static_cast<double>(m.sample_rate_hz);
  cal.gyro.units = unit_name(static_cast<GyroUnit>(m.gyro.units));
  cal.accel.units = unit_name(static_cast<AccelUnit>(m.accel.units));
  bool any_g = false;
  for (int r = 0; r < 3; ++r) {
    cal.gyro.bias(r) = static_cast<double>(m.gyro.bias[r]);
    cal.accel.bias(r) = static_cast<double>(m.accel.bias[r]);
    for (int c = 0; c < 3; ++c) {
      cal.gyro.matrix(r, c) = static_cast<double>(m.gyro.matrix[3 * r + c]);
      cal.accel.matrix(r, c) = static_cast<double>(m.accel.matrix[3 * r + c]);
      cal.g_sensitivity(r, c) = static_cast<double>(m.gyro_g_sensitivity[3 * r + c]);
      any_g = any_g || m.gyro_g_sensitivity[3 * r + c] != 0.0f;
    }
  }
  cal.has_g_sensitivity = any_g;
  cal.gyro.range = static_cast<double>(m.gyro.range);
  cal.accel.range = static_cast<double>(m.accel.range);
  convert_temperature_terms(m.temperature, cal.temperature);
  return cal;
}

}  // namespace imucal::host
