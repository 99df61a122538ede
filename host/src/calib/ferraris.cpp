#include "calib/ferraris.hpp"

#include <Eigen/LU>
#include <cmath>
#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"

namespace imucal::host::calib {
namespace {

using nlohmann::json;

const char* kStatic[6] = {"x_p", "x_a", "y_p", "y_a", "z_p", "z_a"};
const char* kRot[3] = {"x_rot", "y_rot", "z_rot"};

std::string peer_name(const std::string& l) {
  static const std::map<std::string, std::string> ours = {
      {"x_up", "x_p"},        {"x_down", "x_a"},      {"y_up", "y_p"},       {"y_down", "y_a"},
      {"z_up", "z_p"},        {"z_down", "z_a"},      {"rot_x", "x_rot"},    {"rot_y", "y_rot"},
      {"rot_z", "z_rot"},     {"rot_x_cw", "x_rot"},  {"rot_y_cw", "y_rot"}, {"rot_z_cw", "z_rot"},
      {"rot_x_ccw", "x_rot"}, {"rot_y_ccw", "y_rot"}, {"rot_z_ccw", "z_rot"}};
  auto it = ours.find(l);
  return it == ours.end() ? l : it->second;
}

std::string advice(const std::string& name) {
  static const std::map<std::string, std::string> a = {
      {"x_p", "add a pose with +X up"},     {"x_a", "add a pose with -X up"},
      {"y_p", "add a pose with +Y up"},     {"y_a", "add a pose with -Y up"},
      {"z_p", "add a pose with +Z up"},     {"z_a", "add a pose with -Z up"},
      {"x_rot", "add a full turn about X"}, {"y_rot", "add a full turn about Y"},
      {"z_rot", "add a full turn about Z"}};
  return a.at(name);
}

struct Mean {
  Eigen::Vector3d accel = Eigen::Vector3d::Zero(), gyro = Eigen::Vector3d::Zero();
  std::size_t n = 0;
};

}  // namespace

Sections sections_from_labels(const Recording& rec) {
  auto it = rec.text.find("label");
  if (it == rec.text.end())
    throw InputError(rec.source + ": no section labels (a part/label column, or --sections FILE)");
  const auto& l = it->second;
  Sections s;
  std::size_t i = 0;
  while (i < l.size()) {
    std::size_t j = i;
    while (j < l.size() && l[j] == l[i]) ++j;
    const std::string name = peer_name(l[i]);
    if (!l[i].empty()) {
      if (s.count(name)) {
        throw InputError(where(rec.source, rec.line_of(i)) + "section '" + l[i] +
                         "' appears twice (rows must be contiguous)");
      }
      s[name] = {i, j};
    }
    i = j;
  }
  return s;
}

Sections read_section_list(const std::string& path) {
  json j;
  try {
    j = json::parse(read_file(path));
  } catch (const json::exception& e) {  // parse_error, and out_of_range (a number beyond a double)
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  if (!j.is_object())
    throw InputError(path + ": expected an object {\"x_p\": {\"start\": N, \"end\": N}, ...}");
  Sections s;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const auto& v = it.value();
    if (!v.is_object() || !v.contains("start") || !v.contains("end") || !v["start"].is_number_integer() ||
        !v["end"].is_number_integer()) {
      throw InputError(path + ": section '" + it.key() +
                       "': expected {\"start\": integer, \"end\": integer}");
    }
    const long long b = v["start"].get<long long>(), e = v["end"].get<long long>();
    if (b < 0 || e <= b) throw InputError(path + ": section '" + it.key() + "': need 0 <= start < end");
    s[peer_name(it.key())] = {std::size_t(b), std::size_t(e)};
  }
  return s;
}

Calibration calibrate_ferraris(const Recording& rec, const Sections& sec, const FerrarisOptions& opt) {
  rec.require(time_and_sensor_columns());
  const std::size_t n = rec.rows();
  std::string missing;
  for (const char* name : kStatic)
    if (!sec.count(name))
      missing += (missing.empty() ? "" : "; ") + std::string("no ") + name + " section: " + advice(name);
  for (const char* name : kRot)
    if (!sec.count(name))
      missing += (missing.empty() ? "" : "; ") + std::string("no ") + name + " section: " + advice(name);
  if (!missing.empty()) throw InputError(rec.source + ": ferraris: " + missing);
  for (const auto& [name, r] : sec) {
    if (r.second > n) {
      throw InputError(rec.source + ": section '" + name + "' ends at row " + std::to_string(r.second) +
                       " but the file has " + std::to_string(n) + " data rows");
    }
  }
  if (!(opt.gravity > 0)) throw InputError(rec.source + ": gravity must be positive");
  if (opt.rotation_rad == 0.0) throw InputError(rec.source + ": the rotation angle must not be zero");
  double rate = opt.rate_hz;
  if (!(rate > 0)) {
    auto it = rec.metadata.find("rate_hz");
    if (it != rec.metadata.end()) rate = std::stod(it->second);
    const auto& t = rec.col("t");
    if (!(rate > 0) && n > 1) rate = double(n - 1) / (t.back() - t.front());
  }
  if (!(rate > 0)) throw InputError(rec.source + ": ferraris needs the sample rate (--rate HZ)");

  const std::vector<double>* g[3] = {&rec.col("gx"), &rec.col("gy"), &rec.col("gz")};
  const std::vector<double>* a[3] = {&rec.col("ax"), &rec.col("ay"), &rec.col("az")};
  auto mean_of = [&](const std::string& name) {
    Mean m;
    const auto [b, e] = sec.at(name);
    for (std::size_t k = b; k < e; ++k)
      for (int i = 0; i < 3; ++i) {
        m.accel(i) += (*a[i])[k];
        m.gyro(i) += (*g[i])[k];
      }
    m.n = e - b;
    m.accel /= double(m.n);
    m.gyro /= double(m.n);
    return m;
  };
  Eigen::Matrix3d up, ua, vp, va;
  Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero();
  std::size_t static_n = 0;
  for (int ax = 0; ax < 3; ++ax) {
    const Mean p = mean_of(kStatic[2 * ax]), m = mean_of(kStatic[2 * ax + 1]);
    up.col(ax) = p.accel;
    ua.col(ax) = m.accel;
    vp.col(ax) = p.gyro;
    va.col(ax) = m.gyro;
    gyro_sum += p.gyro * double(p.n) + m.gyro * double(m.n);
    static_n += p.n + m.n;
  }
  const double g2 = 2.0 * opt.gravity;
  Calibration cal;
  cal.accel.matrix = (up - ua) / g2;
  for (int i = 0; i < 3; ++i) cal.accel.bias(i) = (up(i, i) + ua(i, i)) / 2.0;
  cal.gyro.bias = gyro_sum / double(static_n);
  cal.g_sensitivity = (vp - va) / g2;
  cal.has_g_sensitivity = true;
  if (std::abs(cal.accel.matrix.determinant()) == 0.0)
    throw InputError(rec.source + ": ferraris: accel matrix singular");
  const Eigen::Matrix3d ainv = cal.accel.matrix.inverse();
  Eigen::Matrix3d w;
  for (int ax = 0; ax < 3; ++ax) {
    const auto [b, e] = sec.at(kRot[ax]);
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    for (std::size_t k = b; k < e; ++k) {
      const Eigen::Vector3d u((*a[0])[k], (*a[1])[k], (*a[2])[k]);
      const Eigen::Vector3d y((*g[0])[k], (*g[1])[k], (*g[2])[k]);
      const Eigen::Vector3d f = ainv * (u - cal.accel.bias);
      s += y - cal.gyro.bias - cal.g_sensitivity * f;
    }
    w.col(ax) = s / rate;
  }
  cal.gyro.matrix = w / opt.rotation_rad;
  cal.accel.units = rec.metadata_or("accel_units", "m/s2");
  cal.gyro.units = rec.metadata_or("gyro_units", "rad/s");
  cal.sensor_id = rec.metadata_or("sensor_id", "unknown");
  cal.rate_hz = rate;

  // Quality: the closed form fits exactly, so report what it rests on and the static residuals.
  json q;
  q["method"] = "ferraris";
  q["reference"] = "Ferraris et al. 1995; formulas as mad-lab-fau/imucal FerrarisCalibration";
  q["gravity_m_s2"] = opt.gravity;
  q["rotation_deg"] = opt.rotation_rad * 180.0 / M_PI;
  q["rate_hz"] = rate;
  json secs = json::object();
  for (const auto& [name, r] : sec) secs[name] = {{"start", r.first}, {"end", r.second}};
  q["sections"] = secs;
  Eigen::Vector3d gres;
  for (int ax = 0; ax < 3; ++ax) {
    const double np = (ainv * (up.col(ax) - cal.accel.bias)).norm(),
                 na = (ainv * (ua.col(ax) - cal.accel.bias)).norm();
    gres(ax) =
        std::sqrt(0.5 * ((np - opt.gravity) * (np - opt.gravity) + (na - opt.gravity) * (na - opt.gravity)));
  }
  q["accel"] = {{"gravity_magnitude_residual_rms", {gres(0), gres(1), gres(2)}},
                {"residual_rms_units", "m/s2"},
                {"residual_over", "| |M^-1 (mean - b)| - g | of each axis's +-g pair"}};
  q["gyro"] = {{"g_sensitivity_units", cal.gyro.units + " per m/s2"},
               {"bias_from", std::to_string(static_n) + " static samples (Earth's rate ignored)"}};
  q["notes"] = json::array({"peer mapping: M_a = K_a R_a, M_g = K_g R_g (per rad/s), G = K_ga"});
  cal.quality = q;
  return cal;
}

}  // namespace imucal::host::calib
