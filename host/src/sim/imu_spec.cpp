#include "sim/imu_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "io/errors.hpp"
#include "io/json_read.hpp"
#include "io/recording.hpp"
#include "io/units.hpp"
#include "model/earth.hpp"

namespace imucal::host::sim {
namespace {

using nlohmann::json;

constexpr double kDegPerH = kDegToRad / 3600.0;      // deg/h -> rad/s
constexpr double kDegPerSqrtH = kDegToRad / 60.0;    // deg/sqrt(h) -> rad/s/sqrt(Hz)
constexpr double kMicroG = 1e-6 * kStandardGravity;  // ug -> m/s^2
constexpr double kPpm = 1e-6;
constexpr double kMrad = 1e-3;

// SI value back in file units, rounded to 12 significant digits (hides conversion rounding).
double in_units(double si, double scale) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", si / scale);
  return std::strtod(buf, nullptr);
}

json vec_json(const Eigen::Vector3d& v, double scale) {
  return json::array({in_units(v(0), scale), in_units(v(1), scale), in_units(v(2), scale)});
}
json mat_json(const Eigen::Matrix3d& m, double scale) {
  json rows = json::array();
  for (int r = 0; r < 3; ++r)
    rows.push_back(
        json::array({in_units(m(r, 0), scale), in_units(m(r, 1), scale), in_units(m(r, 2), scale)}));
  return rows;
}

// Unit scales of one sensor's keys (value in file * scale = SI).
struct SensorUnits {
  const char* bias_key;
  double bias;
  const char* white_key;
  double white;
  const char* bi_key;
  double bi;
  const char* rrw_key;
  const char* range_key;
  double range;
  const char* quadratic_key;
  double quadratic;
  const char* bias_tempco_key;
  double bias_tempco;
  const char* resolution_key;
  double resolution;
};
// Quadratic scale: gyro error 1e-6 k w^2 (w in rad/s) -> k2 = 1e-6 k; accel error in ug
// k (f / g0)^2 -> k2 = k 1e-6 g0 / g0^2 = 1e-6 k / g0 per m/s^2.
const SensorUnits kGyroUnits{"bias_deg_per_h",
                             kDegPerH,
                             "arw_deg_per_sqrt_h",
                             kDegPerSqrtH,
                             "bias_instability_deg_per_h",
                             kDegPerH,
                             "rrw_rad_per_s2_per_sqrt_hz",
                             "range_deg_per_s",
                             kDegToRad,
                             "scale_quadratic_ppm_per_rad_s",
                             kPpm,
                             "bias_tempco_deg_per_h_per_c",
                             kDegPerH,
                             "resolution_deg_per_s",
                             kDegToRad};
const SensorUnits kAccelUnits{"bias_ug",
                              kMicroG,
                              "vrw_ug_per_sqrt_hz",
                              kMicroG,
                              "bias_instability_ug",
                              kMicroG,
                              "rrw_m_per_s3_per_sqrt_hz",
                              "range_m_per_s2",
                              1.0,
                              "scale_quadratic_ug_per_g2",
                              kPpm / kStandardGravity,
                              "bias_tempco_ug_per_c",
                              kMicroG,
                              "resolution_ug",
                              kMicroG};

void read_sensor(const json& j, const std::string& name, const SensorUnits& u, SensorSpec& s,
                 Eigen::Matrix3d* g_sens, const JsonReader& rd) {
  rd.object(j, name);
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const std::string key = name + "." + k;
    const json& v = it.value();
    if (k == u.bias_key) {
      s.bias = rd.vec3(v, key) * u.bias;
    } else if (k == "scale_factor_ppm") {
      s.scale_factor = rd.vec3(v, key) * kPpm;
    } else if (k == "misalignment_mrad") {
      s.misalignment = rd.mat3(v, key) * kMrad;
      for (int i = 0; i < 3; ++i) {
        if (s.misalignment(i, i) != 0.0)
          rd.fail(key, "diagonal entries must be 0 (scale errors go in scale_factor_ppm)");
      }
    } else if (k == u.white_key) {
      s.white_density = rd.non_negative(v, key) * u.white;
    } else if (k == u.bi_key) {
      s.bias_instability = rd.non_negative(v, key) * u.bi;
    } else if (k == "bi_tau_min_s") {
      s.flicker.tau_min_s = rd.positive(v, key);
    } else if (k == "bi_tau_max_s") {
      s.flicker.tau_max_s = rd.positive(v, key);
    } else if (k == "bi_poles_per_decade") {
      s.flicker.poles_per_decade = rd.positive(v, key);
      if (s.flicker.poles_per_decade > 10) rd.fail(key, "must be <= 10");
    } else if (k == u.rrw_key) {
      s.rate_random_walk = rd.non_negative(v, key);
    } else if (k == u.range_key) {
      s.range = rd.non_negative(v, key) * u.range;
    } else if (k == "adc_bits") {
      if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 32) {
        rd.fail(key, "must be an integer from 0 (no quantisation) to 32");
      }
      s.adc_bits = static_cast<int>(v.get<long long>());
    } else if (k == u.resolution_key) {
      s.resolution = rd.non_negative(v, key) * u.resolution;
    } else if (k == u.quadratic_key) {
      s.scale_quadratic = rd.vec3(v, key) * u.quadratic;
    } else if (k == u.bias_tempco_key) {
      s.bias_tempco = rd.vec3(v, key) * u.bias_tempco;
    } else if (k == "scale_tempco_ppm_per_c") {
      s.scale_tempco = rd.vec3(v, key) * kPpm;
    } else if (g_sens != nullptr && k == "g_sensitivity_deg_per_h_per_g") {
      *g_sens = rd.mat3(v, key) * (kDegPerH / kStandardGravity);
    } else {
      rd.fail(key, "unknown key (see docs/imu-spec.md)");
    }
  }
  if (s.flicker.tau_max_s < s.flicker.tau_min_s) rd.fail(name + ".bi_tau_max_s", "must be >= bi_tau_min_s");
  if (s.adc_bits > 0 && s.range <= 0)
    rd.fail(name + ".adc_bits", std::string("needs ") + u.range_key + " > 0");
}

json sensor_json(const SensorSpec& s, const SensorUnits& u) {
  json j;
  j[u.bias_key] = vec_json(s.bias, u.bias);
  j["scale_factor_ppm"] = vec_json(s.scale_factor, kPpm);
  j["misalignment_mrad"] = mat_json(s.misalignment, kMrad);
  j[u.white_key] = in_units(s.white_density, u.white);
  j[u.bi_key] = in_units(s.bias_instability, u.bi);
  j["bi_tau_min_s"] = s.flicker.tau_min_s;
  j["bi_tau_max_s"] = s.flicker.tau_max_s;
  j["bi_poles_per_decade"] = s.flicker.poles_per_decade;
  j[u.rrw_key] = s.rate_random_walk;
  j[u.range_key] = in_units(s.range, u.range);
  j["adc_bits"] = s.adc_bits;
  j[u.quadratic_key] = vec_json(s.scale_quadratic, u.quadratic);
  j[u.bias_tempco_key] = vec_json(s.bias_tempco, u.bias_tempco);
  j["scale_tempco_ppm_per_c"] = vec_json(s.scale_tempco, kPpm);
  if (s.resolution > 0.0) j[u.resolution_key] = in_units(s.resolution, u.resolution);  // only when set
  return j;
}

// A temperature in deg C: finite and within what a MEMS part survives.
double celsius(const json& v, const std::string& key, const JsonReader& rd) {
  const double c = rd.finite(v, key);
  if (c < -100.0 || c > 200.0) rd.fail(key, "must be within [-100, 200] deg C");
  return c;
}

void read_temperature(const json& j, TemperatureProfile& t, const JsonReader& rd) {
  rd.object(j, "temperature");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const std::string key = "temperature." + k;
    const json& v = it.value();
    if (k == "start_c") {
      t.start_c = celsius(v, key, rd);
    } else if (k == "warmup_delta_c") {
      t.warmup_delta_c = rd.finite(v, key);
      if (std::abs(t.warmup_delta_c) > 100.0) rd.fail(key, "must be within [-100, 100] deg C");
    } else if (k == "warmup_tau_s") {
      t.warmup_tau_s = rd.positive(v, key);
    } else if (k == "swing_c") {
      t.swing_c = rd.non_negative(v, key);
      if (t.swing_c > 100.0) rd.fail(key, "must be <= 100 deg C");
    } else if (k == "swing_period_s") {
      t.swing_period_s = rd.positive(v, key);
    } else if (k == "swing_phase_deg") {
      t.swing_phase_deg = rd.finite(v, key);
    } else if (k == "ramp_delta_c") {
      t.ramp_delta_c = rd.finite(v, key);
      if (std::abs(t.ramp_delta_c) > 100.0) rd.fail(key, "must be within [-100, 100] deg C");
    } else if (k == "ramp_duration_s") {
      t.ramp_duration_s = rd.positive(v, key);
    } else if (k == "reference_c") {
      t.reference_c = celsius(v, key, rd);
    } else {
      rd.fail(key, "unknown key (see docs/imu-spec.md)");
    }
  }
}

struct Preset {
  const char* name;
  ImuSpec (*make)();
};
const Preset kPresets[] = {{"xsens-mti-g-710", xsens_mti_g710},
                           {"xsens-mti-g-710-nonlinear", xsens_mti_g710_nonlinear},
                           {"mpu6050-class", mpu6050_class}};

}  // namespace

Eigen::Matrix3d SensorSpec::matrix() const {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity() + misalignment;
  for (int i = 0; i < 3; ++i) m(i, i) = 1.0 + scale_factor(i);
  return m;
}

double SensorSpec::lsb() const {
  if (resolution > 0.0) return resolution;
  if (adc_bits <= 0 || range <= 0) return 0.0;
  return 2.0 * range / std::ldexp(1.0, adc_bits);
}

AxisNoiseParams SensorSpec::noise() const {
  AxisNoiseParams p;
  p.white_density = white_density;
  p.bias_instability = bias_instability;
  p.band = flicker;
  p.rate_random_walk = rate_random_walk;
  return p;
}

double TemperatureProfile::at(double t_s) const {
  double c = start_c;
  if (warmup_delta_c != 0.0) c += warmup_delta_c * (1.0 - std::exp(-t_s / warmup_tau_s));
  if (swing_c != 0.0) c += swing_c * std::sin(2.0 * kPi * t_s / swing_period_s + swing_phase_deg * kDegToRad);
  if (ramp_delta_c != 0.0) c += ramp_delta_c * std::min(t_s / ramp_duration_s, 1.0);
  return c;
}

std::string TemperatureProfile::describe() const {
  std::string s = constant() ? "constant " + format_number(start_c) + " degC"
                             : "T(t) = " + format_number(start_c) + " + " + format_number(warmup_delta_c) +
                                   " (1 - exp(-t / " + format_number(warmup_tau_s) + " s)) + " +
                                   format_number(swing_c) + " sin(2 pi t / " + format_number(swing_period_s) +
                                   " s + " + format_number(swing_phase_deg) + " deg)" +
                                   (ramp_delta_c == 0.0 ? std::string()
                                                        : " + " + format_number(ramp_delta_c) + " min(t / " +
                                                              format_number(ramp_duration_s) + " s, 1)") +
                                   " degC";
  return s + ", reference " + format_number(reference_c) + " degC";
}

bool ImuSpec::has_nonlinear_terms() const {
  for (const SensorSpec* s : {&gyro, &accel}) {
    if (!s->scale_quadratic.isZero(0.0) || !s->bias_tempco.isZero(0.0) || !s->scale_tempco.isZero(0.0))
      return true;
  }
  return false;
}

double ImuSpec::gravity() const {
  return site.gravity_m_s2 > 0 ? site.gravity_m_s2 : normal_gravity(site.latitude_deg);
}

Eigen::Vector3d ImuSpec::earth_rate_enu() const {
  const double lat = site.latitude_deg * kDegToRad;
  return kEarthRateRadPerS * Eigen::Vector3d(0.0, std::cos(lat), std::sin(lat));
}

Calibration ImuSpec::truth() const {
  Calibration cal;
  cal.gyro.matrix = gyro.matrix();
  cal.gyro.bias = gyro.bias;
  cal.gyro.units = unit_name(GyroUnit::kRadPerS);
  cal.gyro.range = gyro.range;
  cal.accel.matrix = accel.matrix();
  cal.accel.bias = accel.bias;
  cal.accel.units = unit_name(AccelUnit::kMPerS2);
  cal.accel.range = accel.range;
  cal.g_sensitivity = g_sensitivity;
  cal.has_g_sensitivity = !g_sensitivity.isZero(0.0);
  cal.sensor_id = sensor_id;
  cal.rate_hz = rate_hz;
  cal.quality = {{"method", "simulator truth"}};
  return cal;
}

ImuSpec xsens_mti_g710() {
  ImuSpec s;
  SensorSpec& g = s.gyro;
  g.bias = Eigen::Vector3d(700, -700, 700) * kDegPerH;
  g.scale_factor = Eigen::Vector3d(1500, -1500, 1500) * kPpm;
  g.misalignment << 0.0, 0.87, -0.70,  //
      0.52, 0.0, -0.95,                //
      0.61, -0.78, 0.0;
  g.misalignment *= kMrad;
  g.white_density = 1.0 * kDegPerSqrtH;
  g.bias_instability = 10.0 * kDegPerH;
  g.rate_random_walk = 2e-7;
  g.range = 450.0 * kDegToRad;
  g.adc_bits = 16;

  SensorSpec& a = s.accel;
  a.bias = Eigen::Vector3d(5000, -5000, 5000) * kMicroG;
  a.scale_factor = Eigen::Vector3d(10000, -10000, 10000) * kPpm;
  a.misalignment << 0.0, -0.66, 0.91,  //
      -0.83, 0.0, 0.57,                //
      -0.74, 0.48, 0.0;
  a.misalignment *= kMrad;
  a.white_density = 60.0 * kMicroG;
  a.bias_instability = 15.0 * kMicroG;
  a.rate_random_walk = 3e-6;
  a.range = 50.0;
  a.adc_bits = 16;
  return s;
}

ImuSpec xsens_mti_g710_nonlinear() {
  ImuSpec s = xsens_mti_g710();
  s.preset = "xsens-mti-g-710-nonlinear";
  s.sensor_id = "xsens-mti-g-710-nonlinear";
  SensorSpec& g = s.gyro;
  g.scale_quadratic = Eigen::Vector3d(1000, -800, 1200) * kPpm;  // per rad/s
  g.bias_tempco = Eigen::Vector3d(15, -10, 12) * kDegPerH;       // per K
  g.scale_tempco = Eigen::Vector3d(60, -40, 50) * kPpm;          // per K
  s.g_sensitivity << 40, 10, -15,                                //
      -12, 35, 8,                                                //
      9, -11, 45;
  s.g_sensitivity *= kDegPerH / kStandardGravity;
  SensorSpec& a = s.accel;
  a.scale_quadratic = Eigen::Vector3d(300, -200, 250) * (kPpm / kStandardGravity);
  a.bias_tempco = Eigen::Vector3d(200, -150, 100) * kMicroG;
  a.scale_tempco = Eigen::Vector3d(80, -60, 70) * kPpm;
  TemperatureProfile& t = s.temperature;
  t.start_c = 22.0;
  t.warmup_delta_c = 12.0;
  t.warmup_tau_s = 900.0;
  t.swing_c = 2.0;
  t.swing_period_s = 1200.0;
  t.swing_phase_deg = 0.0;
  t.reference_c = 22.0;
  return s;
}

ImuSpec mpu6050_class() {
  ImuSpec s;
  s.preset = "mpu6050-class";
  s.sensor_id = "mpu6050-class";
  s.rate_hz = 200.0;
  SensorSpec& g = s.gyro;
  // Datasheet (InvenSense PS-MPU-6000A rev 3.4): zero-rate output +-20 deg/s, sensitivity
  // tolerance +-3 %, cross-axis +-2 %, rate noise 0.005 deg/s/sqrt(Hz), 131 LSB/(deg/s) at +-250.
  g.bias = Eigen::Vector3d(20.0, -14.0, 9.0) * 3600.0 * kDegPerH;  // deg/s
  g.scale_factor = Eigen::Vector3d(30000, -20000, 25000) * kPpm;
  g.misalignment << 0.0, 12.0, -8.0,  //
      9.0, 0.0, -15.0,                //
      11.0, -7.0, 0.0;
  g.misalignment *= kMrad;
  g.white_density = 0.005 * kDegToRad;  // 0.005 deg/s/sqrt(Hz) = 0.3 deg/sqrt(h)
  g.bias_instability = 20.0 * kDegPerH;
  g.rate_random_walk = 0.0;
  g.range = 250.0 * kDegToRad;
  g.adc_bits = 16;
  g.resolution = kDegToRad / 131.0;
  SensorSpec& a = s.accel;
  // Zero-g output +-50 mg (x, y), +-80 mg (z); sensitivity +-3 %; cross-axis +-2 %; noise
  // 400 ug/sqrt(Hz); 16384 LSB/g at +-2 g.
  a.bias = Eigen::Vector3d(40000, -50000, 70000) * kMicroG;
  a.scale_factor = Eigen::Vector3d(20000, -30000, 15000) * kPpm;
  a.misalignment << 0.0, -10.0, 14.0,  //
      -12.0, 0.0, 9.0,                 //
      8.0, -13.0, 0.0;
  a.misalignment *= kMrad;
  a.white_density = 400.0 * kMicroG;
  a.bias_instability = 60.0 * kMicroG;
  a.rate_random_walk = 0.0;
  a.range = 2.0 * kStandardGravity;
  a.adc_bits = 16;
  a.resolution = kStandardGravity / 16384.0;
  return s;
}

std::vector<std::string> imu_preset_names() {
  std::vector<std::string> names;
  for (const Preset& p : kPresets) names.emplace_back(p.name);
  return names;
}

ImuSpec imu_preset(const std::string& name) {
  std::string known;
  for (const Preset& p : kPresets) {
    if (name == p.name) return p.make();
    known += (known.empty() ? "" : ", ") + std::string(p.name);
  }
  throw InputError("unknown IMU preset '" + name + "' (expected one of: " + known + ")");
}

ImuSpec imu_spec_from_json(const json& j, const std::string& source, ImuSpec s) {
  const JsonReader rd(source, JsonReader::KeyStyle::kLabelled);
  if (!j.is_object()) throw InputError(source + ": an IMU spec must be a JSON object");
  if (j.contains("preset")) {
    const std::string preset = rd.string(j.at("preset"), "preset");
    try {
      s = imu_preset(preset);
    } catch (const InputError& e) {
      rd.fail("preset", e.what());
    }
  }
  bool site_temperature = false, start_temperature = false;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const json& v = it.value();
    if (k == "preset") {
      // applied above, before the overrides
    } else if (k == "temperature") {
      read_temperature(v, s.temperature, rd);
      start_temperature = v.contains("start_c");
    } else if (k == "format") {
      if (v != "imucal.imu_spec") rd.fail(k, "must be \"imucal.imu_spec\"");
    } else if (k == "version") {
      if (!v.is_number_integer() || v.get<long long>() != 1) rd.fail(k, "must be 1");
    } else if (k == "sensor_id") {
      if (!v.is_string() || v.get<std::string>().empty()) rd.fail(k, "must be a non-empty string");
      s.sensor_id = v.get<std::string>();
    } else if (k == "rate_hz") {
      s.rate_hz = rd.positive(v, k);
      if (s.rate_hz > 100000) rd.fail(k, "must be <= 100000");
    } else if (k == "gyro") {
      read_sensor(v, k, kGyroUnits, s.gyro, &s.g_sensitivity, rd);
    } else if (k == "accel") {
      read_sensor(v, k, kAccelUnits, s.accel, nullptr, rd);
    } else if (k == "site") {
      rd.object(v, k);
      for (auto st = v.begin(); st != v.end(); ++st) {
        const std::string key = "site." + st.key();
        if (st.key() == "latitude_deg") {
          s.site.latitude_deg = rd.finite(st.value(), key);
          if (std::abs(s.site.latitude_deg) > 90) rd.fail(key, "must be within [-90, 90]");
        } else if (st.key() == "heading_deg") {
          s.site.heading_deg = rd.finite(st.value(), key);
        } else if (st.key() == "gravity_m_s2") {
          if (st.value().is_null()) {
            s.site.gravity_m_s2 = 0.0;
          } else {
            s.site.gravity_m_s2 = rd.positive(st.value(), key);
          }
        } else if (st.key() == "temperature_c") {  // alias of temperature.start_c (older files)
          site_temperature = true;
          s.temperature.start_c = celsius(st.value(), key, rd);
        } else {
          rd.fail(key, "unknown key (see docs/imu-spec.md)");
        }
      }
    } else {
      rd.fail(k, "unknown key (see docs/imu-spec.md)");
    }
  }
  if (site_temperature && start_temperature &&
      rd.finite(j["site"]["temperature_c"], "site.temperature_c") !=
          rd.finite(j["temperature"]["start_c"], "temperature.start_c")) {
    rd.fail("site.temperature_c",
            "is an alias of temperature.start_c and differs from it (give one of them)");
  }
  return s;
}

ImuSpec load_imu_spec(const std::string& path, const std::string& preset) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  json j;
  try {
    j = json::parse(ss.str());
  } catch (const json::exception& e) {  // parse_error, and out_of_range (a number beyond a double)
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  if (preset.empty()) return imu_spec_from_json(j, path);
  const ImuSpec base = imu_preset(preset);
  if (j.is_object() && j.contains("preset") && j["preset"] != preset) {
    throw InputError(path + ": key 'preset': " + j["preset"].dump() + " differs from --preset " + preset);
  }
  return imu_spec_from_json(j, path, base);
}

json imu_spec_to_json(const ImuSpec& s) {
  json j;
  j["format"] = "imucal.imu_spec";
  j["version"] = 1;
  j["preset"] = s.preset;
  j["sensor_id"] = s.sensor_id;
  j["rate_hz"] = s.rate_hz;
  j["gyro"] = sensor_json(s.gyro, kGyroUnits);
  j["gyro"]["g_sensitivity_deg_per_h_per_g"] = mat_json(s.g_sensitivity, kDegPerH / kStandardGravity);
  j["accel"] = sensor_json(s.accel, kAccelUnits);
  j["site"] = {{"latitude_deg", s.site.latitude_deg}, {"heading_deg", s.site.heading_deg}};
  const TemperatureProfile& t = s.temperature;
  j["temperature"] = {{"start_c", t.start_c},
                      {"warmup_delta_c", t.warmup_delta_c},
                      {"warmup_tau_s", t.warmup_tau_s},
                      {"swing_c", t.swing_c},
                      {"swing_period_s", t.swing_period_s},
                      {"swing_phase_deg", t.swing_phase_deg},
                      {"reference_c", t.reference_c}};
  if (t.ramp_delta_c != 0.0) {  // written only when set: older recordings' metadata stays as it was
    j["temperature"]["ramp_delta_c"] = t.ramp_delta_c;
    j["temperature"]["ramp_duration_s"] = t.ramp_duration_s;
  }
  if (s.site.gravity_m_s2 > 0) {
    j["site"]["gravity_m_s2"] = s.site.gravity_m_s2;
  } else {
    j["site"]["gravity_m_s2"] = nullptr;
  }
  return j;
}

}  // namespace imucal::host::sim
