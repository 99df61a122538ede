// `imucal evaluate` on a recording without truth columns (a real bench): the checks that need
// none, for the raw samples and for each blob's correction (the target runtime over the recording),
// on segments found once in the raw recording (with --protocol: match_protocol.hpp; without:
// calib::detect_segments, statics only):
//   static |a| = g          e = |mean accel| - g over each static segment              ug
//   static |w| = Omega      e = |mean gyro| - Omega (Earth rate, 15.04 deg/h) per static  deg/h
//   rate hold (protocol)    e = mean gyro . a - (w_c + Omega sin(lat) u . a) per hold     deg/s, %
//   known angle (protocol)  e = sum over the gap of (gyro . a - Omega sin(lat) u . a) dt - angle
//                           per gap holding rotations / heading steps (their angles summed) deg
// (a = table or rotation axis, a heading step's axis = the up axis u of the static before it).
// Each check is reported as its segment count, RMS and largest |e|; a check that the recording
// or the protocol cannot give is listed as not possible, with the reason. g: the protocol's, else
// the recording's gravity_m_s2 metadata, else the standard 9.80665 m/s^2.
#pragma once

#include <string>
#include <vector>

#include "eval/evaluation.hpp"
#include "io/recording.hpp"
#include "protocol/match_protocol.hpp"
#include "protocol/protocol.hpp"

namespace imucal::host::eval {

struct TruthlessCheck {
  std::string name;  // "static |a| = g", ...
  std::string unit;  // "ug", "deg/h", "deg/s", "deg"
  std::size_t segments = 0;
  double rms = 0.0, max_abs = 0.0;  // in `unit`
  double max_rel_pct = 0.0;         // rate holds: largest |e| / |w_c|, %
};

struct TruthlessRow {
  std::string name;  // "raw" or the blob's
  std::vector<TruthlessCheck> checks;
};

struct TruthlessReport {
  std::string source;
  std::vector<TruthlessRow> rows;
  std::vector<std::string> possible, not_possible;  // check names; not_possible with its reason
};

// `protocol` null: statics from the detector. Throws InputError on a protocol mismatch or a refused blob.
TruthlessReport truthless_checks(const Recording& rec, const std::vector<NamedBlob>& models,
                                 const protocol::Protocol* protocol, const protocol::MatchOptions& opt);
std::string truthless_table(const TruthlessReport& r);

}  // namespace imucal::host::eval
