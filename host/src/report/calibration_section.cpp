// The calibration section (CAL.json, interfaces.md 3): the fitted parameters with their 1-sigma
// (customary units: bias deg/h and ug, scale factor error M_ii - 1 in ppm, non-orthogonality M_ij
// in mrad, g-sensitivity in deg/h per g), the residual of every pose (pose mean minus the fitted
// model per axis, and the gravity magnitude |f| - g of static poses, written by calibrate into
// quality.poses), and the pose geometry: which poses / directions were observed and which not.
#include <cmath>

#include "io/units.hpp"
#include "report/numbers.hpp"
#include "report/sections.hpp"

namespace imucal::host::report {
namespace {

using nlohmann::json;

double el(const json& v, std::size_t i) { return v.is_array() && i < v.size() ? number_or_nan(v[i]) : NAN; }
double el(const json& m, std::size_t i, std::size_t k) {
  return m.is_array() && i < m.size() ? el(m[i], k) : NAN;
}

const char* const kAxis[3] = {"x", "y", "z"};

// Rows of the parameter table of one sensor.
void sensor_rows(const json& sensor, const json& quality, bool gyro, std::vector<std::vector<Cell>>& rows) {
  if (!sensor.is_object()) return;
  const std::string units =
      at(sensor, "units").is_string() ? at(sensor, "units").get<std::string>() : (gyro ? "rad/s" : "m/s2");
  const Customary c = customary_of(units);
  const bool si = units != "counts";
  const json& sigma = at(at(quality, gyro ? "gyro" : "accel"), "sigma");
  const std::string name = gyro ? "gyro" : "accel";
  const std::string raw_unit = gyro ? "counts per rad/s" : "counts per m/s^2";  // M of a raw-count fit
  for (std::size_t i = 0; i < 3; ++i) {
    rows.push_back({text_cell(name + " bias " + kAxis[i]),
                    number_cell(num(c.factor * el(at(sensor, "bias"), i))),
                    number_cell(num(c.factor * el(at(sigma, "bias"), i))), text_cell(c.unit)});
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const double m = el(at(sensor, "matrix"), i, i);
    rows.push_back({text_cell(name + (si ? " scale factor error " : " scale ") + kAxis[i]),
                    number_cell(num(si ? 1e6 * (m - 1.0) : m)),
                    number_cell(num((si ? 1e6 : 1.0) * el(at(sigma, "matrix"), i, i))),
                    text_cell(si ? "ppm" : raw_unit)});
  }
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      if (i == k) continue;
      rows.push_back({text_cell(name + " non-orthogonality N_" + kAxis[i] + kAxis[k]),
                      number_cell(num((si ? 1e3 : 1.0) * el(at(sensor, "matrix"), i, k))),
                      number_cell(num((si ? 1e3 : 1.0) * el(at(sigma, "matrix"), i, k))),
                      text_cell(si ? "mrad" : raw_unit)});
    }
  }
  const json& g = at(sensor, "g_sensitivity");
  if (gyro && g.is_array()) {
    const json& gs = at(at(quality, "gyro"), "g_sensitivity_sigma");
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t k = 0; k < 3; ++k) {
        rows.push_back({text_cell(std::string("gyro g-sensitivity G_") + kAxis[i] + kAxis[k]),
                        number_cell(num(c.factor * 9.80665 * el(g, i, k))),
                        number_cell(num(c.factor * 9.80665 * el(gs, i, k))), text_cell(c.unit + " per g")});
      }
    }
  }
}

std::string sensor_units(const json& cal, const char* sensor, const char* fallback) {
  const json& u = at(at(cal, sensor), "units");
  return u.is_string() ? u.get<std::string>() : fallback;
}

// The twelve poses of the classical methods and what is lost without each.
struct PoseKind {
  const char* label;
  const char* missing;
};
const PoseKind kPoses[12] = {
    {"x_up", "accel x bias / scale from one side only (+x against gravity not observed)"},
    {"x_down", "accel x bias / scale from one side only (-x against gravity not observed)"},
    {"y_up", "accel y bias / scale from one side only (+y against gravity not observed)"},
    {"y_down", "accel y bias / scale from one side only (-y against gravity not observed)"},
    {"z_up", "accel z bias / scale from one side only (+z against gravity not observed)"},
    {"z_down", "accel z bias / scale from one side only (-z against gravity not observed)"},
    {"rot_x_ccw", "no positive rate about x: gyro x scale from one direction only"},
    {"rot_x_cw", "no negative rate about x: gyro x scale from one direction only"},
    {"rot_y_ccw", "no positive rate about y: gyro y scale from one direction only"},
    {"rot_y_cw", "no negative rate about y: gyro y scale from one direction only"},
    {"rot_z_ccw", "no positive rate about z: gyro z scale from one direction only"},
    {"rot_z_cw", "no negative rate about z: gyro z scale from one direction only"},
};

void classical_poses(ReportContext& c, const JsonInput& in, const json& poses, const Customary& gc,
                     const Customary& ac) {
  // Residuals per pose.
  Figure fig;
  fig.columns = 2;
  fig.panel_width = 620;
  fig.panel_height = 420;
  Panel accel, gyro;
  accel.title = "accel: pose mean - fitted model";
  accel.x_label = "pose";
  accel.y_label = "residual [" + ac.unit + "]";
  gyro.title = "gyro: pose mean - fitted model";
  gyro.x_label = "pose";
  gyro.y_label = "residual [" + gc.unit + "]";
  Curve a[3], g[3], grav;
  for (int i = 0; i < 3; ++i) {
    a[i].title = std::string("accel ") + kAxis[i];
    g[i].title = std::string("gyro ") + kAxis[i];
    a[i].style = g[i].style = Curve::Style::kPoints;
  }
  grav.title = "gravity magnitude |f| - g (static poses)";
  grav.style = Curve::Style::kPoints;
  grav.colour = "#000000";
  bool any = false;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const json& p = poses[k];
    accel.x_categories.push_back(at(p, "label").is_string() ? at(p, "label").get<std::string>() : "?");
    const double x = static_cast<double>(k);
    for (int i = 0; i < 3; ++i) {
      a[i].x.push_back(x + 0.12 * (i - 1));
      a[i].y.push_back(ac.factor * el(at(p, "accel_residual"), static_cast<std::size_t>(i)));
      g[i].x.push_back(x + 0.12 * (i - 1));
      g[i].y.push_back(gc.factor * el(at(p, "gyro_residual"), static_cast<std::size_t>(i)));
    }
    grav.x.push_back(x);
    grav.y.push_back(kUgPerMPerS2 * number_or_nan(at(p, "gravity_residual_m_s2")));  // m/s^2 -> ug
    any = any || at(p, "accel_residual").is_array();
  }
  gyro.x_categories = accel.x_categories;
  for (int i = 0; i < 3; ++i) {
    accel.curves.push_back(a[i]);
    gyro.curves.push_back(g[i]);
  }
  if (ac.unit == "ug") accel.curves.push_back(grav);  // the same unit as the panel
  accel.lines.push_back({0.0, "", "#888888"});
  gyro.lines.push_back({0.0, "", "#888888"});
  fig.panels = {accel, gyro};
  if (any) {
    c.figure(
        fig, "cal-residuals", "calibration residual per pose of " + in.rel,
        "Residual of every pose: the pose's mean minus the fitted model M x + b, per axis (accel in " +
            ac.unit + ", gyro in " + gc.unit +
            "), and for static poses the gravity magnitude |M_a^-1 (mean - b_a)| - g. The gyro of a static "
            "pose constrains only its vertical axis (the other two are not used, not drawn). Source: " +
            in.rel + " quality.poses.");
  } else {
    c.html.paragraph("No per-pose residuals in " + in.rel +
                         " (written by calibrate from this version on): recalibrate to see them.",
                     "warn");
  }
  // The geometry: the twelve poses, observed or not.
  std::vector<std::vector<Cell>> rows;
  std::vector<std::string> missing;
  for (const PoseKind& k : kPoses) {
    const json* found = nullptr;
    for (const json& p : poses)
      if (at(p, "label") == k.label) found = &p;
    rows.push_back(
        {text_cell(k.label), text_cell(std::string(k.label).rfind("rot_", 0) == 0 ? "rotation" : "static"),
         text_cell(found ? "yes" : "NOT OBSERVED"), number_cell(found ? num(at(*found, "segments")) : "-"),
         number_cell(found ? num(at(*found, "samples")) : "-")});
    if (!found) missing.push_back(std::string(k.label) + ": " + k.missing);
  }
  c.html.table({"pose", "kind", "observed", "segments [count]", "samples [count]"}, rows,
               "Pose geometry: the six static orientations (each axis up and down) and six rotations (each "
               "axis both ways) the classical methods use");
  if (missing.empty()) {
    c.html.paragraph("Every one of the twelve poses was observed.");
  } else {
    c.html.paragraph("Missing from the pose geometry:", "warn");
    c.html.list(missing);
  }
}

void multi_position_poses(ReportContext& c, const JsonInput& in, const json& q) {
  const json& poses = at(q, "poses");
  Figure fig;
  fig.columns = 2;
  fig.panel_width = 620;
  fig.panel_height = 420;
  Panel res;
  res.title = "gravity magnitude residual per static pose";
  res.x_label = "pose [index, in time order]";
  res.y_label = "|f| - g [ug]";
  Curve r;
  r.title = "|M_a^-1 (mean - b_a)| - g";
  r.style = Curve::Style::kLinesPoints;
  Panel geo;
  geo.title = "pose geometry: gravity direction in the sensor frame";
  geo.x_label = "azimuth atan2(y, x) [deg]";
  geo.y_label = "elevation asin(z) [deg]";
  Curve d;
  d.title = "static pose";
  d.style = Curve::Style::kPoints;
  int covered[6] = {};
  for (std::size_t k = 0; k < poses.size(); ++k) {
    r.x.push_back(static_cast<double>(k + 1));
    r.y.push_back(kUgPerMPerS2 * number_or_nan(at(poses[k], "gravity_residual_m_s2")));  // m/s^2 -> ug
    const json& u = at(poses[k], "gravity_dir");
    const double x = el(u, 0), y = el(u, 1), z = el(u, 2);
    d.x.push_back(std::atan2(y, x) * 180.0 / M_PI);
    d.y.push_back(std::asin(std::max(-1.0, std::min(1.0, z))) * 180.0 / M_PI);
    const double v[3] = {x, y, z};
    for (int a = 0; a < 3; ++a) {
      if (v[a] > std::cos(30.0 * M_PI / 180.0)) covered[2 * a] += 1;
      if (v[a] < -std::cos(30.0 * M_PI / 180.0)) covered[2 * a + 1] += 1;
    }
  }
  res.curves.push_back(r);
  res.lines.push_back({0.0, "", "#888888"});
  geo.curves.push_back(d);
  fig.panels = {res, geo};
  c.figure(fig, "cal-poses", "multi-position residual and pose geometry of " + in.rel,
           "Left: each static pose's gravity magnitude residual in ug (absent in files written before this "
           "version). Right: the direction of gravity in the "
           "sensor frame at each pose (the fit's calibrated frame): a well-spread set covers the sphere. "
           "Source: " +
               in.rel + " quality.poses.");
  std::vector<std::string> missing;
  const char* dir[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  for (int a = 0; a < 6; ++a)
    if (covered[a] == 0)
      missing.push_back(std::string("no pose with ") + dir[a] + " within 30 deg of gravity");
  std::vector<std::pair<std::string, std::string>> facts = {
      {"static poses", num(at(q, "poses").size())},
      {"pose geometry condition", num(at(q, "pose_geometry_condition")) +
                                      " (1 = ideal spread; large = directions "
                                      "missing)"}};
  c.html.facts(facts);
  if (missing.empty())
    c.html.paragraph("Each of the six axis directions (+-x, +-y, +-z) has a pose within 30 deg of gravity.");
  else {
    c.html.paragraph("Directions not observed (each of +-x, +-y, +-z should point near gravity once):",
                     "warn");
    c.html.list(missing);
  }
}

}  // namespace

void calibration_section(ReportContext& c, const JsonInput& in) {
  const json& cal = in.doc;
  const json& q = at(cal, "quality");
  const std::string method = at(q, "method").is_string() ? at(q, "method").get<std::string>() : "unknown";
  c.html.heading(2, "Calibration: " + in.rel, anchor("cal", in.rel));
  const Customary gc = customary_of(sensor_units(cal, "gyro", "rad/s"));
  const Customary ac = customary_of(sensor_units(cal, "accel", "m/s2"));
  std::vector<std::pair<std::string, std::string>> facts = {
      {"file", in.rel},
      {"method", method},
      {"sensor", at(cal, "sensor_id").is_string() ? at(cal, "sensor_id").get<std::string>() : "unknown"},
      {"sample rate", with_unit(number_or_nan(at(cal, "rate_hz")), "Hz")},
      {"units",
       "gyro " + sensor_units(cal, "gyro", "rad/s") + ", accel " + sensor_units(cal, "accel", "m/s2")}};
  if (at(q, "gravity_m_s2").is_number())
    facts.push_back({"gravity", with_unit(at(q, "gravity_m_s2"), "m/s^2", 7)});
  if (at(q, "latitude_deg").is_number())
    facts.push_back({"latitude", with_unit(at(q, "latitude_deg"), "deg")});
  for (const char* s : {"gyro", "accel"}) {
    const json& sq = at(q, s);
    const json& rr = at(sq, "residual_rms");
    const Customary& cu = std::string(s) == "gyro" ? gc : ac;
    if (rr.is_array())
      facts.push_back({std::string(s) + " residual RMS (x, y, z)",
                       with_unit(cu.factor * el(rr, 0), "") + ", " + num(cu.factor * el(rr, 1)) + ", " +
                           with_unit(cu.factor * el(rr, 2), cu.unit)});
    else if (rr.is_number())
      facts.push_back({std::string(s) + " residual RMS", at(sq, "residual_rms_units").is_string()
                                                             ? with_unit(rr, at(sq, "residual_rms_units"))
                                                             : num(rr)});
    if (at(sq, "birge_ratio").is_array())
      facts.push_back({std::string(s) + " Birge ratio (x, y, z)",
                       num(el(at(sq, "birge_ratio"), 0)) + ", " + num(el(at(sq, "birge_ratio"), 1)) + ", " +
                           num(el(at(sq, "birge_ratio"), 2)) + " (dimensionless; ~1 = white noise)"});
    if (at(sq, "misfit_ratio").is_array())
      facts.push_back({std::string(s) + " pose misfit (x, y, z)",
                       num(el(at(sq, "misfit_ratio"), 0)) + ", " + num(el(at(sq, "misfit_ratio"), 1)) + ", " +
                           num(el(at(sq, "misfit_ratio"), 2)) +
                           " (dimensionless; the poses' least squares fit against their full noise: ~1 fits, "
                           "> 4 warns: an error no 1-sigma covers; n/a: not tested)"});
  }
  c.html.facts(facts);
  std::vector<std::vector<Cell>> rows;
  sensor_rows(at(cal, "gyro"), q, true, rows);
  sensor_rows(at(cal, "accel"), q, false, rows);
  c.html.table(
      {"parameter", "estimate", "1-sigma", "unit"}, rows,
      "Parameters (Eq. 2.11/2.12: y = M x + b, M = I + S + N) with their 1-sigma (quality.*.sigma: white "
      "+ correlated noise; n/a where the method gives none)");
  const json& poses = at(q, "poses");
  if (poses.is_array() && !poses.empty() && at(poses[0], "label").is_string()) {
    classical_poses(c, in, poses, gc, ac);
  } else if (poses.is_array() && !poses.empty() && at(poses[0], "gravity_dir").is_array()) {
    multi_position_poses(c, in, q);
  } else {
    c.html.paragraph("This file's quality (method " + method +
                         ") lists no poses: no residual per pose and no pose geometry to show.",
                     "note");
  }
  std::vector<std::string> notes;
  if (at(q, "notes").is_array())
    for (const json& n : at(q, "notes"))
      if (n.is_string()) notes.push_back(n);
  if (at(q, "warning").is_string()) notes.push_back("warning: " + at(q, "warning").get<std::string>());
  if (!notes.empty()) {
    c.html.paragraph("Notes written by calibrate (quality.notes):");
    c.html.list(notes);
  }
}

}  // namespace imucal::host::report
