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
//   ramp into a segment (protocol `ramp`, ramp_fit.hpp) on the rows between the two pieces: the
//       start t0 fitted, then w = w_cmd(t - t0) a + Omega sin(lat) u (the commanded profile about the
//       table axis, the holds' Earth-rate term), f = g u (the holds' accel: the sensor is taken to sit
//       on the table axis; an off-axis lever arm r would add r w^2 and r w', unknown and left out);
//       the rows before t0 get the previous hold's truth, those after t0 + D the next one's;
//       true_heading NaN on the ramp. A fit residual above its limit is an InputError (the profile
//       or its duration does not match); a gap without `ramp` stays masked.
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

struct RampTruth {
  std::size_t segment = 0;                // protocol index of the segment the ramp leads into
  double w0 = 0.0, w1 = 0.0;              // rad/s about the table axis
  double gap_start = 0.0, gap_end = 0.0;  // s, the rows between the pieces
  double t0 = 0.0, sigma_t0 = 0.0;        // s
  double rms = 0.0, limit = 0.0;          // rad/s
  double scale = 1.0;                     // hold-calibrated gyro scale (g1 - g0) / (w1 - w0)
  std::size_t rows = 0;                   // rows given truth
};

struct TruthResult {
  Recording recording;  // the input with true_gx..true_az, true_heading set
  Match match;
  std::vector<AssignedTruth> assigned;  // one per protocol segment
  std::vector<RampTruth> ramps;         // one per protocol `ramp`, in order
  std::size_t rows_with_truth = 0;
};

// Throws InputError on a mismatch (match_protocol) or a rate hold about a non-vertical axis.
TruthResult protocol_truth(const Recording& rec, const Protocol& p, const MatchOptions& opt);

// The segment table `imucal truth` prints: kind, start/end (s), rows, what was assigned (units).
std::string truth_table(const TruthResult& r);

}  // namespace imucal::host::protocol
