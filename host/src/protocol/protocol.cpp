#include "protocol/protocol.hpp"

#include <cmath>
#include <cstdio>

#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/json_read.hpp"
#include "io/units.hpp"
#include "model/earth.hpp"

namespace imucal::host::protocol {

using nlohmann::json;

namespace {

std::string key_of(std::size_t i, const std::string& member) {
  return "segments[" + std::to_string(i) + "]" + (member.empty() ? "" : "." + member);
}

// "+x" / "x" / "-y" ... or [x, y, z] (normalised, must not be zero).
Eigen::Vector3d read_axis(const JsonReader& r, const json& j, const std::string& key, std::string& text) {
  if (j.is_string()) {
    text = j.get<std::string>();
    std::string s = text;
    double sign = 1.0;
    if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
      sign = s[0] == '-' ? -1.0 : 1.0;
      s = s.substr(1);
    }
    if (s == "x" || s == "y" || s == "z") return sign * Eigen::Vector3d::Unit(s[0] - 'x');
    r.fail(key, "= '" + text + "' is not a body axis (expected +x -x +y -y +z -z or [x, y, z])");
  }
  if (!j.is_array()) r.fail(key, "must be a body axis (\"+x\" .. \"-z\") or an array of 3 numbers [x, y, z]");
  const Eigen::Vector3d v = r.vec3(j, key);
  if (!(v.norm() > 1e-9)) r.fail(key, "is the zero vector (expected a direction)");
  char b[96];
  std::snprintf(b, sizeof b, "[%g, %g, %g]", v(0), v(1), v(2));
  text = b;
  return v.normalized();
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

ProtocolSegment read_segment(const JsonReader& r, const json& j, std::size_t i) {
  const std::string at = key_of(i, "");
  r.object(j, at);
  if (!j.contains("kind")) r.fail(key_of(i, "kind"), "is required (static, rate, rotation, heading_step)");
  const std::string kind = r.string(j["kind"], key_of(i, "kind"));
  ProtocolSegment s;
  s.index = i;
  if (kind == "static") {
    s.kind = Kind::kStatic;
    r.known_keys(j, at, {"kind", "pose", "duration_s", "heading_deg", "ramp"});
    if (!j.contains("pose")) r.fail(key_of(i, "pose"), "is required (x_up .. z_down or unknown)");
    const std::string pose = r.string(j["pose"], key_of(i, "pose"));
    if (pose != "unknown") {
      s.pose = calib::parse_label(pose);
      if (!s.pose || s.pose->motion != calib::Motion::kStatic)
        r.fail(key_of(i, "pose"),
               "= '" + pose + "' is not a pose (expected x_up x_down y_up y_down z_up z_down unknown)");
    }
    if (j.contains("heading_deg")) s.heading_deg = r.finite(j["heading_deg"], key_of(i, "heading_deg"));
  } else if (kind == "rate") {
    s.kind = Kind::kRate;
    r.known_keys(j, at, {"kind", "axis", "rate_deg_s", "rate_rad_s", "duration_s", "ramp"});
    if (!j.contains("axis")) r.fail(key_of(i, "axis"), "is required (\"+x\" .. \"-z\" or [x, y, z])");
    s.axis = read_axis(r, j["axis"], key_of(i, "axis"), s.axis_text);
    const bool deg = j.contains("rate_deg_s"), rad = j.contains("rate_rad_s");
    if (deg == rad)
      r.fail(key_of(i, "rate_deg_s"), "is required: give exactly one of rate_deg_s and rate_rad_s");
    s.rate = deg ? r.finite(j["rate_deg_s"], key_of(i, "rate_deg_s")) * kDegToRad
                 : r.finite(j["rate_rad_s"], key_of(i, "rate_rad_s"));
  } else if (kind == "rotation" || kind == "heading_step") {
    s.kind = kind == "rotation" ? Kind::kRotation : Kind::kHeadingStep;
    if (s.kind == Kind::kRotation) {
      r.known_keys(j, at, {"kind", "axis", "angle_deg", "duration_s"});
      if (!j.contains("axis")) r.fail(key_of(i, "axis"), "is required (\"+x\" .. \"-z\" or [x, y, z])");
      s.axis = read_axis(r, j["axis"], key_of(i, "axis"), s.axis_text);
    } else {
      r.known_keys(j, at, {"kind", "angle_deg", "duration_s"});
    }
    if (!j.contains("angle_deg")) r.fail(key_of(i, "angle_deg"), "is required (deg)");
    s.angle = r.finite(j["angle_deg"], key_of(i, "angle_deg")) * kDegToRad;
  } else {
    r.fail(key_of(i, "kind"),
           "= '" + kind + "' is not a segment kind (expected static, rate, rotation, heading_step)");
  }
  if (j.contains("duration_s")) s.duration_s = r.positive(j["duration_s"], key_of(i, "duration_s"));
  if (j.contains("ramp")) {
    const json& rj = j["ramp"];
    const std::string at_r = key_of(i, "ramp");
    r.object(rj, at_r);
    r.known_keys(rj, at_r, {"profile", "duration_s"});
    if (!rj.contains("profile")) r.fail(at_r + ".profile", "is required (\"cycloidal\")");
    if (!rj.contains("duration_s")) r.fail(at_r + ".duration_s", "is required (s, > 0)");
    Ramp ramp;
    ramp.profile = r.string(rj["profile"], at_r + ".profile");
    if (ramp.profile != "cycloidal")
      r.fail(at_r + ".profile", "= '" + ramp.profile +
                                    "' is not a ramp profile (expected \"cycloidal\": w0 + (w1 - w0) (u - "
                                    "sin(2 pi u) / 2 pi)); leave `ramp` out to mask the transition");
    ramp.duration_s = r.positive(rj["duration_s"], at_r + ".duration_s");
    s.ramp = ramp;
  }
  return s;
}

// A ramp joins the steady segment before it to its own: same axis, different rates.
void check_ramp(const JsonReader& r, const ProtocolSegment& prev, const ProtocolSegment& s) {
  const std::string at = key_of(s.index, "ramp");
  if (!prev.steady())
    r.fail(at, "follows a " + std::string(kind_name(prev.kind)) +
                   " segment: a ramp joins two consecutive static or rate segments");
  if (prev.kind != Kind::kRate && s.kind != Kind::kRate)
    r.fail(at, "joins two static segments (no rate change): leave it out");
  const ProtocolSegment& rest = prev.kind == Kind::kStatic ? prev : s;
  const ProtocolSegment& hold = prev.kind == Kind::kRate ? prev : s;
  if (rest.kind == Kind::kStatic && rest.pose &&
      std::abs(hold.axis.dot(Eigen::Vector3d::Unit(rest.pose->axis))) < 0.999)
    r.fail(at, "joins the static " + rest.pose->name() + " and a rate hold about " + hold.axis_text +
                   ": a ramp turns about the up axis of the static's pose");
  if (prev.kind == Kind::kRate && s.kind == Kind::kRate) {
    if ((prev.axis - s.axis).norm() > 1e-9)
      r.fail(at, "joins rate holds about different axes (" + prev.axis_text + ", " + s.axis_text +
                     "): a ramp changes the rate about one table axis; write both holds about the same axis");
    if (prev.rate == s.rate) r.fail(at, "joins two holds at the same rate (no ramp): leave it out");
  }
}

}  // namespace

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::kStatic: return "static";
    case Kind::kRate: return "rate";
    case Kind::kRotation: return "rotation";
    case Kind::kHeadingStep: return "heading_step";
  }
  return "?";
}

std::string ProtocolSegment::describe() const {
  std::string d = "segment " + std::to_string(index + 1) + " (" + kind_name(kind);
  switch (kind) {
    case Kind::kStatic: d += " " + (pose ? pose->name() : std::string("unknown pose")); break;
    case Kind::kRate: d += " " + axis_text + " at " + fmt(rate / kDegToRad) + " deg/s"; break;
    case Kind::kRotation: d += " " + axis_text + " by " + fmt(angle / kDegToRad) + " deg"; break;
    case Kind::kHeadingStep: d += " by " + fmt(angle / kDegToRad) + " deg"; break;
  }
  if (duration_s) d += ", " + fmt(*duration_s) + " s";
  return d + ")";
}

std::size_t Protocol::steady_count() const {
  std::size_t n = 0;
  for (const auto& s : segments) n += s.steady() ? 1 : 0;
  return n;
}

Protocol parse_protocol(const json& j, const std::string& source) {
  const JsonReader r(source);
  r.known_keys(j, "", {"format", "version", "site", "segments"});
  if (!j.contains("format")) r.fail("format", "is required (\"imucal.protocol\")");
  if (r.string(j["format"], "format") != "imucal.protocol")
    r.fail("format", "must be \"imucal.protocol\", got \"" + j["format"].get<std::string>() + "\"");
  if (!j.contains("version")) r.fail("version", "is required (1)");
  r.integer_in(j["version"], "version", 1, 1);
  Protocol p;
  p.source = source;
  if (!j.contains("site")) r.fail("site", "is required ({\"latitude_deg\": ...})");
  const json& site = j["site"];
  r.known_keys(site, "site", {"latitude_deg", "gravity_m_s2", "heading_deg"});
  if (!site.contains("latitude_deg")) r.fail("site.latitude_deg", "is required (deg, for the Earth rate)");
  p.latitude_deg = r.number_in(site["latitude_deg"], "site.latitude_deg", -90.0, 90.0);
  p.gravity_given = site.contains("gravity_m_s2");
  p.gravity = p.gravity_given ? r.number_in(site["gravity_m_s2"], "site.gravity_m_s2", 9.7, 9.9)
                              : normal_gravity(p.latitude_deg);
  if (site.contains("heading_deg")) p.heading_deg = r.finite(site["heading_deg"], "site.heading_deg");
  if (!j.contains("segments")) r.fail("segments", "is required (a non-empty array)");
  const json& segs = j["segments"];
  if (!segs.is_array() || segs.empty()) r.fail("segments", "must be a non-empty array of segments");
  for (std::size_t i = 0; i < segs.size(); ++i) {
    p.segments.push_back(read_segment(r, segs[i], i));
    if (p.segments.back().ramp) {
      if (i == 0)
        r.fail(key_of(0, "ramp"), "is on the first segment (a ramp joins it to the segment before)");
      check_ramp(r, p.segments[i - 1], p.segments[i]);
    }
  }
  if (p.steady_count() == 0) r.fail("segments", "has no static or rate segment (nothing to match)");
  return p;
}

Protocol read_protocol(const std::string& path) {
  const std::string text = read_file(path);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range (a number beyond a double)
    throw InputError(path + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  return parse_protocol(j, path);
}

}  // namespace imucal::host::protocol
