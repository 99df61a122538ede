// The test protocol of a bench recording (`imucal.protocol` version 1, docs/protocol.md): the
// segments of the test in order, and the site. `imucal truth` matches it to the recording
// (match_protocol.hpp) and writes truth columns from it (protocol_truth.hpp).
//   static        the rig at rest; pose "x_up" .. "z_down" (body axis pointing up) or "unknown";
//                 optional heading_deg (rig heading, deg, right-handed about Up, 0 = the pose table
//                 of docs/protocol.md at body x East for z_up)
//   rate          a rate hold: the table turns at rate_deg_s or rate_rad_s (signed, right-handed
//                 about `axis`), `axis` a body axis "+x" .. "-z" or a body vector [x, y, z]
//   rotation      a turn by angle_deg (deg, signed) about a body axis; a transition in the recording
//   heading_step  a turn about Up by angle_deg (deg, ccw seen from above); a transition
// Every segment may give duration_s (s, > 0), which the match checks. A static or rate segment
// right after another static or rate segment may give `ramp` {"profile": "cycloidal",
// "duration_s": D}: the table's commanded transition from the previous segment's rate to this
// one's about the rate hold's axis (a static is rate 0), w(tau) = w0 + (w1 - w0) (u - sin(2 pi u) /
// 2 pi), u = tau / D in [0, 1] (zero acceleration at both ends); `imucal truth` fits its start
// time in the recording and writes truth on it (ramp_fit.hpp) instead of masking the gap. Site: latitude_deg
// (deg, required), gravity_m_s2 (m/s^2, default the WGS84 normal gravity there), heading_deg (the rig heading
// at the start, deg; default unknown). Units are in the key names.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calib/segments.hpp"

namespace imucal::host::protocol {

enum class Kind { kStatic, kRate, kRotation, kHeadingStep };
const char* kind_name(Kind k);  // "static", "rate", "rotation", "heading_step"

// The commanded transition into a steady segment from the one before it.
struct Ramp {
  std::string profile = "cycloidal";  // the only profile so far
  double duration_s = 0.0;            // D, s
};

struct ProtocolSegment {
  Kind kind = Kind::kStatic;
  std::size_t index = 0;                            // position in "segments" (0-based)
  std::optional<calib::SegmentLabel> pose;          // static: nullopt = "unknown"
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // rate, rotation: unit body axis
  std::string axis_text;                            // as written ("+z", "[0, 0, 1]")
  double rate = 0.0;                                // rate: rad/s
  double angle = 0.0;                               // rotation, heading_step: rad
  std::optional<double> duration_s;                 // s
  std::optional<double> heading_deg;                // static: deg
  std::optional<Ramp> ramp;                         // static, rate: the transition into it
  bool steady() const { return kind == Kind::kStatic || kind == Kind::kRate; }
  // "segment 3 (rate +z at -57.2958 deg/s)": for messages and tables (1-based number).
  std::string describe() const;
};

struct Protocol {
  std::string source;  // file name, for messages
  double latitude_deg = 0.0;
  double gravity = 0.0;  // m/s^2
  bool gravity_given = false;
  std::optional<double> heading_deg;  // rig heading at the start, deg
  std::vector<ProtocolSegment> segments;
  std::size_t steady_count() const;
};

// Strict: an unknown key, a wrong type or a missing required key is an InputError naming the file
// and the key path ("P.json: 'segments[2].rate_deg_s' must be a number").
Protocol parse_protocol(const nlohmann::json& j, const std::string& source);
Protocol read_protocol(const std::string& path);

}  // namespace imucal::host::protocol
