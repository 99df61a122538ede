// Truth columns from a matched test protocol (match_protocol.hpp): true_gx..true_gz (rad/s),
// true_ax..true_az (m/s^2) and true_heading (rad) on the rows of each steady segment, NaN on
// every other row (transitions, rotations, heading steps, the ends the match trims): the masked
// rows, which `train` and `evaluate` skip.
//   static, pose known, heading h known:  q_nb = Rz(h) q_pose (pose_attitude.hpp)
//       w = R_bn Omega [0, cos lat, sin lat],   f = R_bn [0, 0, g],   true_heading = h
//   static, heading unknown (pose known or not):   u = up in the body frame (the pose's, or the
//       unit mean accel when the pose is "unknown"),  f = g u,  w = Omega sin(lat) u: the
//       horizontal Earth rate Omega cos(lat) (10 deg/h at 48 deg) is unobservable without the
//       heading and is left out; true_heading NaN
//   rate hold about body axis a at w_c (rad/s): the table axis must be vertical (|mean accel . a|
//       >= 0.9 |mean accel|; else InputError), u = sign(mean accel . a) a,
//       w = w_c a + Omega sin(lat) u,  f = g u  (the horizontal Earth rate, which turns with the
//       table at an unknown phase, is left out); true_heading NaN
// The heading: the rig heading starts at site.heading_deg (unknown when absent), heading steps add
// their angle, a rotation about the up axis adds its signed angle; a rate hold makes it unknown
// for the statics after it in the same pose; a new pose (a tip about a horizontal axis) is taken
// at the rig heading; a static's own heading_deg sets it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "io/recording.hpp"
#include "protocol/match_protocol.hpp"
#include "protocol/protocol.hpp"

namespace imucal::host::protocol {

struct AssignedTruth {
  const MatchedSegment* segment = nullptr;
  bool has_truth = false;                           // steady segments
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   // rad/s
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  // m/s^2
  bool heading_known = false;
  double heading = 0.0;  // rad
  std::string note;      // "Earth rate full (heading 30 deg)", "Earth rate vertical only (heading unknown)"
};

struct TruthResult {
  Recording recording;  // the input with true_gx..true_az, true_heading set
  Match match;
  std::vector<AssignedTruth> assigned;  // one per protocol segment
  std::size_t rows_with_truth = 0;
};

// Throws InputError on a mismatch (match_protocol) or a rate hold about a non-vertical axis.
TruthResult protocol_truth(const Recording& rec, const Protocol& p, const MatchOptions& opt);

// The segment table `imucal truth` prints: kind, start/end (s), rows, what was assigned (units).
std::string truth_table(const TruthResult& r);

}  // namespace imucal::host::protocol
