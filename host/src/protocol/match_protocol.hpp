// Matching a test protocol (protocol.hpp) to a recording by segmentation.
//   1. steady segments: calib::detect_segments (segments.hpp: windows of W s, steady when the
//      window std is below steady_factor x the noise floor; static when |gyro mean| < 0.1 K,
//      K = 10 x static_rate), taken in time order.
//   2. level changes: a detected segment is cut where the mean gyro of the L s after a sample
//      differs from that of the L s before it (L = max(W, 2 s), longer than a smooth ramp) by more than
//      split_fraction x the smallest step between consecutive protocol rate holds (|w_i+1 - w_i|, rad/s):
//      adjacent holds whose ramp is too gentle for the steadiness test (step-rates) become separate segments.
//      The cut removes the centres whose windows meet the change (up to L s on each side); then at most 3 W
//      is trimmed from each end of a piece while its edge window's mean is off the piece's median level.
//   3. a guard of guard_s (default W) is dropped at both ends of every piece: the tail of a smooth
//      ramp looks steady before it has reached the level (a 10 s s-curve reversal of +-1 rad/s
//      is still 3e-3 rad/s off 0.6 s before its end), and pieces shorter than min_segment_s are
//      dropped (a momentary steadiness inside a move).
//   4. the i-th piece is the i-th steady (static or rate) protocol segment; rotations and heading
//      steps are the gap between the pieces around them. A piece must agree with its segment:
//      static <-> a static piece, in the pose when the pose is known; rate <-> a rate piece about
//      the axis's dominant body axis (its sign checked when |w| >= 5 static_rate), or a static
//      piece when |w| < static_rate (the detector cannot tell); duration_s, when given,
//      >= the piece's span - max(2 s, 10 %) and <= 2 L + 8 W + 2 guard + max(2 s, 10 %) longer
//      than it. Otherwise InputError
//      naming the protocol segment, what was expected, what was found and which flag to change.
// Units: t s, gyro rad/s, accel m/s^2; rows [begin, end).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "calib/segments.hpp"
#include "io/recording.hpp"
#include "protocol/protocol.hpp"

namespace imucal::host::protocol {

struct MatchOptions {
  double window_s = 1.0;        // W, s (--window)
  double steady_factor = 4.0;   // (--steady-factor)
  double static_rate = 0.1;     // rad/s: a steady |gyro mean| below it is static (--static-rate, deg/s)
  double split_fraction = 0.5;  // of the smallest step between consecutive holds (--split-fraction)
  double min_segment_s = 0.0;   // 0: W (--min-segment)
  double guard_s = 0.0;         // 0: W (--guard)
};

struct MatchedSegment {
  const ProtocolSegment* spec = nullptr;
  std::size_t begin = 0, end = 0;  // steady: the piece; move: the gap between the pieces around it
  double t_start = 0.0, t_end = 0.0;
  calib::Segment stats;  // means and variances over [begin, end) (steady segments)
};

struct Match {
  std::vector<MatchedSegment> segments;  // one per protocol segment, in order
  calib::DetectReport report;
  double min_segment_s = 0.0;
  double guard_s = 0.0;
  double split_step = 0.0;  // rad/s, 0 when no cut was looked for
};

// The recording needs t, gx..az. Throws InputError on any disagreement (see above).
Match match_protocol(const Recording& rec, const Protocol& p, const MatchOptions& opt);

}  // namespace imucal::host::protocol
