#include "protocol/match_protocol.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "io/channels.hpp"
#include "io/errors.hpp"
#include "io/units.hpp"

namespace imucal::host::protocol {
namespace {

using calib::Motion;
using calib::Segment;

std::string fmt(const char* f, double v) {
  char b[48];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// Prefix sums of the six sensor channels: mean of channel c over [a, b) in O(1).
struct Prefix {
  std::array<std::vector<double>, 6> s;
  explicit Prefix(const Recording& rec) {
    for (int c = 0; c < 6; ++c) {
      const auto& x = rec.col(kSensorColumns[c]);
      s[c].assign(x.size() + 1, 0.0);
      for (std::size_t i = 0; i < x.size(); ++i) s[c][i + 1] = s[c][i] + x[i];
    }
  }
  double mean(int c, std::size_t a, std::size_t b) const { return (s[c][b] - s[c][a]) / double(b - a); }
};

struct Piece {
  Motion motion;
  std::size_t begin, end;
};

// Largest change of the gyro mean across sample c: W after vs W before (rad/s).
double change_at(const Prefix& p, std::size_t c, std::size_t w) {
  double d = 0.0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(p.mean(k, c, c + w) - p.mean(k, c - w, c)));
  return d;
}

// Step 2 of the header: cut [b, e) where the gyro level changes by more than `thr`.
void split_levels(const Prefix& p, Piece piece, std::size_t w, double thr, double ext,
                  std::vector<Piece>& out) {
  const std::size_t b = piece.begin, e = piece.end;
  if (thr <= 0.0 || e - b < 3 * w) {
    out.push_back(piece);
    return;
  }
  std::size_t keep_from = b;
  std::size_t c = b + w;
  while (c + w <= e) {
    if (change_at(p, c, w) <= thr) {
      ++c;
      continue;
    }
    std::size_t lo = c, hi = c;
    while (lo > b + w && change_at(p, lo - 1, w) > ext) --lo;
    while (hi + 1 + w <= e && change_at(p, hi + 1, w) > ext) ++hi;
    // A centre c is off by more than `ext` only when [c - w, c + w) meets the change, and every
    // centre inside a change of at least w is off: the change lies within [lo, hi].
    if (lo > keep_from) out.push_back({piece.motion, keep_from, lo});
    keep_from = std::min(e, hi + 1);
    c = hi + 1;
  }
  if (e > keep_from) out.push_back({piece.motion, keep_from, e});
}

// Trims at most 3 W from each end of a piece while its edge window's mean differs from the
// piece's median window mean by more than the limits (the tail of a smooth ramp or tip that
// the steadiness test let through).
Piece trim_edges(const Prefix& p, Piece piece, std::size_t w, double ext_g, double ext_a) {
  if (piece.end - piece.begin < 4 * w) return piece;
  std::array<double, 6> level{};
  for (int c = 0; c < 6; ++c) {
    std::vector<double> m;
    for (std::size_t a = piece.begin; a + w <= piece.end; a += w) m.push_back(p.mean(c, a, a + w));
    std::nth_element(m.begin(), m.begin() + m.size() / 2, m.end());
    level[c] = m[m.size() / 2];
  }
  auto off = [&](std::size_t a) {
    for (int c = 0; c < 6; ++c) {
      if (std::abs(p.mean(c, a, a + w) - level[c]) > (c < 3 ? ext_g : ext_a)) return true;
    }
    return false;
  };
  const std::size_t step = std::max<std::size_t>(1, w / 8), cap = 3 * w;
  std::size_t b = piece.begin, e = piece.end;
  while (b - piece.begin < cap && b + 2 * w < e && off(b)) b += step;
  while (piece.end - e < cap && e > b + 2 * w && off(e - w)) e -= step;
  return {piece.motion, b, e};
}

std::string piece_text(const Recording& rec, const Segment& s) {
  std::string motion = s.label.motion == Motion::kStatic ? "static " : "rate ";
  const Eigen::Vector3d g = s.gyro_mean / kDegToRad;
  char b[200];
  std::snprintf(b, sizeof b, "%s%s segment %.2f-%.2f s of %s (mean gyro [%.3g, %.3g, %.3g] deg/s)",
                motion.c_str(), s.label.name().c_str(), s.t_start, s.t_end, rec.source.c_str(), g(0), g(1),
                g(2));
  return b;
}

int dominant(const Eigen::Vector3d& v) {
  int a = 0;
  v.cwiseAbs().maxCoeff(&a);
  return a;
}

// Empty when the piece agrees with the protocol segment; else what disagrees.
std::string disagreement(const ProtocolSegment& ps, const Segment& s, const MatchOptions& opt, double lost) {
  const double span = s.t_end - s.t_start;
  if (ps.kind == Kind::kStatic) {
    if (s.label.motion != Motion::kStatic) {
      return "expected a static segment, found a rate segment: if its mean gyro is the sensor's bias, raise "
             "--static-rate (now " +
             fmt("%g", opt.static_rate / kDegToRad) + " deg/s) above it";
    }
    if (ps.pose && *ps.pose != s.label) {
      return "expected the pose " + ps.pose->name() + ", found " + s.label.name() +
             ": fix the pose in the protocol (or write \"unknown\")";
    }
  } else if (ps.kind == Kind::kRate) {
    const double w = std::abs(ps.rate);
    if (s.label.motion == Motion::kStatic) {
      if (w >= opt.static_rate) {
        return "expected a rate hold, found a static segment: if the commanded rate is below the detector's "
               "static limit, lower --static-rate (now " +
               fmt("%g", opt.static_rate / kDegToRad) + " deg/s) below " + fmt("%g", w / kDegToRad) +
               " deg/s";
      }
    } else {
      const Eigen::Vector3d cmd = ps.axis * ps.rate;
      const bool cardinal = ps.axis.cwiseAbs().maxCoeff() > 0.999;
      if (cardinal && dominant(cmd) != s.label.axis) {
        return "expected a rate about body " + std::string(1, "xyz"[dominant(cmd)]) + ", found one about " +
               std::string(1, "xyz"[s.label.axis]) + ": fix the axis in the protocol";
      }
      if (cardinal && w >= 5.0 * opt.static_rate && (cmd(s.label.axis) > 0) != (s.label.sign > 0)) {
        return "expected the rate's sign " + std::string(cmd(s.label.axis) > 0 ? "+" : "-") + " about body " +
               std::string(1, "xyz"[s.label.axis]) + ", found " + s.label.name() +
               ": fix the sign of the rate or the axis in the protocol";
      }
    }
  }
  if (ps.duration_s) {
    const double d = *ps.duration_s;
    if (span > d + std::max(2.0, 0.1 * d) || span + lost + std::max(2.0, 0.1 * d) < d) {
      return "expected about " + fmt("%g", d) + " s (duration_s; a steady segment loses up to " +
             fmt("%g", lost) + " s to the trimmed ends), found " + fmt("%.2f", span) +
             " s: fix duration_s or the detection flags";
    }
  }
  return "";
}

}  // namespace

Match match_protocol(const Recording& rec, const Protocol& p, const MatchOptions& opt) {
  rec.require(time_and_sensor_columns());
  if (!(opt.window_s > 0.0) || !(opt.steady_factor > 0.0) || !(opt.static_rate > 0.0) ||
      !(opt.split_fraction > 0.0) || !(opt.min_segment_s >= 0.0)) {
    throw InputError(
        "truth: --window, --steady-factor, --static-rate and --split-fraction must be > 0, "
        "--min-segment >= 0");
  }
  calib::DetectOptions d;
  d.window_s = opt.window_s;
  d.steady_factor = opt.steady_factor;
  d.rate_ref = 10.0 * opt.static_rate;
  d.gravity = p.gravity;
  d.whole_turns = false;
  Match m;
  const std::vector<Segment> detected = calib::detect_segments(rec, 0, d, &m.report);
  const std::size_t w = m.report.window_samples;
  const auto& t = rec.col(kTimeColumn);
  const double dt = rec.rows() > 1 ? (t.back() - t.front()) / double(rec.rows() - 1) : 0.0;
  const double W = double(w) * dt;
  m.min_segment_s = opt.min_segment_s > 0.0 ? opt.min_segment_s : W;

  // The smallest step between consecutive holds (a static counts as rate 0 about the same axis).
  double step = 0.0;
  const ProtocolSegment* prev = nullptr;
  for (const auto& s : p.segments) {
    if (!s.steady()) {
      prev = nullptr;
      continue;
    }
    if (prev && (prev->kind == Kind::kRate || s.kind == Kind::kRate)) {
      const Eigen::Vector3d a =
          prev->kind == Kind::kRate ? Eigen::Vector3d(prev->axis * prev->rate) : Eigen::Vector3d::Zero();
      const Eigen::Vector3d b =
          s.kind == Kind::kRate ? Eigen::Vector3d(s.axis * s.rate) : Eigen::Vector3d::Zero();
      const double dw = (b - a).norm();
      if (dw > 0.0 && (step == 0.0 || dw < step)) step = dw;
    }
    prev = &s;
  }
  m.split_step = step;
  const Prefix pre(rec);
  const double thr = opt.split_fraction * step;
  std::vector<Piece> pieces;
  // The level-change windows span a smooth ramp between holds (a few s) whatever W is.
  const std::size_t ws =
      std::max<std::size_t>(w, dt > 0.0 ? static_cast<std::size_t>(std::lround(2.0 / dt)) : w);
  const double ext = std::max(4.0 * m.report.gyro_noise_floor * std::sqrt(2.0 / double(ws)), 0.05 * step);
  const double lost =
      2.0 * double(ws) * dt + 8.0 * W +
      2.0 * (opt.guard_s > 0.0 ? opt.guard_s
                               : W);  // a cut's (L each side), the detector's and trim_edges' ends
  for (const Segment& s : detected) split_levels(pre, {s.label.motion, s.begin, s.end}, ws, thr, ext, pieces);
  const double ext_g = std::max(4.0 * m.report.gyro_noise_floor / std::sqrt(double(w)), 2e-4);
  const double ext_a = std::max(4.0 * m.report.accel_noise_floor / std::sqrt(double(w)), 2e-4 * p.gravity);
  m.guard_s = opt.guard_s > 0.0 ? opt.guard_s : W;
  const std::size_t guard = dt > 0.0 ? static_cast<std::size_t>(std::lround(m.guard_s / dt)) : 0;
  std::vector<Segment> steady;
  for (Piece pc : pieces) {
    pc = trim_edges(pre, pc, w, ext_g, ext_a);
    if (pc.end - pc.begin <= 2 * guard) continue;
    pc.begin += guard;
    pc.end -= guard;
    if (double(pc.end - pc.begin) * dt < m.min_segment_s) continue;
    // The label from the piece's own means (a cut piece may differ from its parent).
    Segment s = calib::make_segment(rec, 0, {pc.motion, 0, 1}, pc.begin, pc.end);
    if (s.gyro_mean.norm() < opt.static_rate) {
      const int a = dominant(s.accel_mean);
      s.label = {Motion::kStatic, a, s.accel_mean(a) > 0 ? 1 : -1};
    } else {
      const int a = dominant(s.gyro_mean);
      s.label = {Motion::kRate, a, s.gyro_mean(a) > 0 ? 1 : -1};
    }
    steady.push_back(s);
  }

  const std::size_t expected = p.steady_count();
  const std::string flags = " (now --window " + fmt("%g", opt.window_s) + " s, --steady-factor " +
                            fmt("%g", opt.steady_factor) + ", --split-fraction " +
                            fmt("%g", opt.split_fraction) + ", --min-segment " + fmt("%g", m.min_segment_s) +
                            " s, --guard " + fmt("%g", m.guard_s) + " s)";
  // Steady segments too short to survive the detector's ends, the guards and --min-segment.
  const double shortest_kept = 2.0 * W + 2.0 * m.guard_s + m.min_segment_s;
  std::string too_short;
  for (const auto& ps : p.segments) {
    if (ps.steady() && ps.duration_s && *ps.duration_s < shortest_kept)
      too_short += (too_short.empty() ? "" : ", ") + std::to_string(ps.index + 1);
  }
  const std::string short_hint =
      too_short.empty() ? ""
                        : "; segment(s) " + too_short + " last less than the " + fmt("%g", shortest_kept) +
                              " s a steady segment needs here (2 windows + 2 guards + --min-segment): lower "
                              "--window, --guard and --min-segment";
  std::size_t k = 0;
  for (const auto& ps : p.segments) {
    if (!ps.steady()) continue;
    const std::string head = p.source + ": " + ps.describe() + " (steady segment " + std::to_string(k + 1) +
                             " of " + std::to_string(expected) + "): ";
    if (k >= steady.size()) {
      throw InputError(head + "expected a " + kind_name(ps.kind) + " segment, found none: the recording " +
                       rec.source + " has " + std::to_string(steady.size()) +
                       " steady segments for the protocol's " + std::to_string(expected) +
                       "; if two holds merged, lower --split-fraction or --steady-factor; if a hold was not "
                       "steady enough, raise --steady-factor" +
                       flags + short_hint);
    }
    const std::string why = disagreement(ps, steady[k], opt, lost);
    if (!why.empty()) {
      std::string hint;
      if (steady.size() != expected) {
        hint = "; the recording " + rec.source + " has " + std::to_string(steady.size()) +
               " steady segments for the protocol's " + std::to_string(expected) +
               (steady.size() > expected ? ": the protocol may lack a segment, or a hold was cut by a "
                                           "disturbance (raise --min-segment or "
                                           "--steady-factor)"
                                         : ": the protocol may list a segment the recording lacks, or holds "
                                           "merged (lower --split-fraction or "
                                           "--steady-factor)") +
               flags;
      }
      throw InputError(head + why + "; found: " + piece_text(rec, steady[k]) + hint + short_hint);
    }
    ++k;
  }
  if (steady.size() > expected) {
    throw InputError(
        p.source + ": the protocol has " + std::to_string(expected) + " steady segments, the recording " +
        rec.source + " " + std::to_string(steady.size()) +
        "; the first extra one: " + piece_text(rec, steady[expected]) +
        ": add it to the protocol, or raise --min-segment or --steady-factor if it is part of a move" +
        flags);
  }

  // Protocol order: steady segments get their piece, moves the gap around them.
  k = 0;
  for (const auto& ps : p.segments) {
    MatchedSegment ms;
    ms.spec = &ps;
    if (ps.steady()) {
      ms.stats = steady[k];
      ms.begin = steady[k].begin;
      ms.end = steady[k].end;
      ++k;
    } else {
      ms.begin = k == 0 ? 0 : steady[k - 1].end;
      ms.end = k < steady.size() ? steady[k].begin : rec.rows();
    }
    if (ms.end > ms.begin) {
      ms.t_start = t[ms.begin];
      ms.t_end = t[ms.end - 1];
    }
    m.segments.push_back(ms);
  }
  return m;
}

}  // namespace imucal::host::protocol
