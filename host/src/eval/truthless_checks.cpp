#include "eval/truthless_checks.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

#include "apply/apply_runtime.hpp"
#include "apply/load_runtime.hpp"
#include "calib/segments.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"
#include "io/units.hpp"
#include "model/earth.hpp"

namespace imucal::host::eval {
namespace {

using protocol::Kind;

// A segment to check, found once on the raw recording.
struct Span {
  enum Type { kStatic, kHold, kMoves } type;
  std::size_t begin, end;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // hold, moves: body axis
  double expected = 0.0;  // hold: w_c + Omega sin(lat) u.a (rad/s); moves: the summed angle (rad)
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
};

Eigen::Vector3d mean_of(const Recording& r, int first, std::size_t b, std::size_t e) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (int c = 0; c < 3; ++c) {
    const auto& x = r.col(kSensorColumns[first + c]);
    double s = 0.0;
    for (std::size_t i = b; i < e; ++i) s += x[i];
    m(c) = s / double(e - b);
  }
  return m;
}

void add(TruthlessCheck& c, double e) {
  ++c.segments;
  c.rms += e * e;  // sum of squares until finish()
  c.max_abs = std::max(c.max_abs, std::abs(e));
}

void finish(TruthlessCheck& c) {
  c.rms = c.segments ? std::sqrt(c.rms / double(c.segments)) : NAN;
  if (!c.segments) c.max_abs = NAN;
}

std::vector<Span> spans_from_protocol(const Recording& rec, const protocol::Protocol& p,
                                      const protocol::MatchOptions& opt) {
  const protocol::Match m = protocol::match_protocol(rec, p, opt);
  const double earth_up = earth_rate_vertical(p.latitude_deg);
  std::vector<Span> out;
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < m.segments.size(); ++i) {
    const protocol::MatchedSegment& ms = m.segments[i];
    const protocol::ProtocolSegment& ps = *ms.spec;
    if (ps.kind == Kind::kStatic) {
      out.push_back({Span::kStatic, ms.begin, ms.end});
      up = ms.stats.accel_mean.normalized();
    } else if (ps.kind == Kind::kRate) {
      const double along = ms.stats.accel_mean.dot(ps.axis);
      up = (along > 0 ? 1.0 : -1.0) * ps.axis;
      Span s{Span::kHold, ms.begin, ms.end, ps.axis};
      s.expected = ps.rate + earth_up * up.dot(ps.axis);
      s.up = up;
      out.push_back(s);
    } else {
      const Eigen::Vector3d axis = ps.kind == Kind::kRotation ? ps.axis : up;
      if (!out.empty() && out.back().type == Span::kMoves && out.back().begin == ms.begin &&
          out.back().axis.isApprox(axis)) {
        out.back().expected += ps.angle;  // several moves in one gap, about the same axis
        continue;
      }
      if (axis.norm() == 0.0 || ms.end <= ms.begin + 1) continue;
      Span s{Span::kMoves, ms.begin, ms.end, axis};
      s.expected = ps.angle;
      s.up = up;
      out.push_back(s);
    }
  }
  return out;
}

TruthlessRow check_row(const std::string& name, const Recording& r, const std::vector<Span>& spans, double g,
                       double latitude_deg) {
  TruthlessCheck ca{"static |a| = g", "ug"}, cw{"static |w| = Earth rate", "deg/h"},
      ch{"rate hold = commanded", "deg/s"}, cr{"rotation = known angle", "deg"};
  const auto& t = r.col(kTimeColumn);
  const double earth_up = earth_rate_vertical(latitude_deg);
  for (const Span& s : spans) {
    if (s.type == Span::kStatic) {
      add(ca, (mean_of(r, 3, s.begin, s.end).norm() - g) * kUgPerMPerS2);
      add(cw, (mean_of(r, 0, s.begin, s.end).norm() - kEarthRateRadPerS) * kDegPerHourPerRadPerS);
    } else if (s.type == Span::kHold) {
      const double e = mean_of(r, 0, s.begin, s.end).dot(s.axis) - s.expected;
      add(ch, e / kDegToRad);
      if (s.expected != 0.0) ch.max_rel_pct = std::max(ch.max_rel_pct, 100.0 * std::abs(e / s.expected));
    } else {
      const auto &gx = r.col("gx"), &gy = r.col("gy"), &gz = r.col("gz");
      double angle = 0.0;
      for (std::size_t i = s.begin + 1; i < s.end; ++i) {
        const Eigen::Vector3d w0(gx[i - 1], gy[i - 1], gz[i - 1]), w1(gx[i], gy[i], gz[i]);
        angle += 0.5 * (w0 + w1).dot(s.axis) * (t[i] - t[i - 1]);  // trapezoid
      }
      angle -= earth_up * s.up.dot(s.axis) * (t[s.end - 1] - t[s.begin]);
      add(cr, (angle - s.expected) / kDegToRad);
    }
  }
  TruthlessRow row{name, {}};
  for (TruthlessCheck* c : {&ca, &cw, &ch, &cr}) {
    if (!c->segments) continue;
    finish(*c);
    row.checks.push_back(*c);
  }
  return row;
}

}  // namespace

TruthlessReport truthless_checks(const Recording& rec, const std::vector<NamedBlob>& models,
                                 const protocol::Protocol* p, const protocol::MatchOptions& opt) {
  rec.require(time_and_sensor_columns());
  TruthlessReport rep;
  rep.source = rec.source;
  double g = kStandardGravity, lat = 0.0;
  std::vector<Span> spans;
  if (p) {
    g = p->gravity;
    lat = p->latitude_deg;
    spans = spans_from_protocol(rec, *p, opt);
  } else {
    const std::string gm = rec.metadata_or("gravity_m_s2", "");
    if (!gm.empty()) g = std::stod(gm);
    calib::DetectOptions d;
    d.window_s = opt.window_s;
    d.steady_factor = opt.steady_factor;
    d.rate_ref = 10.0 * opt.static_rate;
    d.gravity = g;
    for (const calib::Segment& s : calib::detect_segments(rec, 0, d)) {
      if (s.gyro_mean.norm() < opt.static_rate) spans.push_back({Span::kStatic, s.begin, s.end});
    }
  }
  std::size_t n[3] = {0, 0, 0};
  for (const Span& s : spans) ++n[s.type];
  auto note = [&](std::size_t count, const std::string& what, const std::string& why) {
    if (count)
      rep.possible.push_back(what + " (" + std::to_string(count) + " segments)");
    else
      rep.not_possible.push_back(what + ": " + why);
  };
  const std::string none_found = p ? "the protocol has none" : "no static segment was found";
  note(n[Span::kStatic], "static |a| = g and |w| = Earth rate", none_found);
  note(n[Span::kHold], "rate hold = commanded rate",
       p ? "the protocol has no rate hold" : "needs --protocol");
  note(n[Span::kMoves], "rotation = known angle",
       p ? "the protocol has no rotation or heading step" : "needs --protocol");

  rep.rows.push_back(check_row("raw", rec, spans, g, lat));
  for (const NamedBlob& b : models) {
    const std::unique_ptr<HostRuntime> rt = load_runtime(b.bytes, b.source);
    rep.rows.push_back(check_row(b.name, apply_runtime(*rt, rec), spans, g, lat));
  }
  return rep;
}

std::string truthless_table(const TruthlessReport& r) {
  std::string out =
      r.source + ": no truth columns; the checks that need none (error = measured - expected)\n";
  for (const auto& s : r.possible) out += "  possible:     " + s + "\n";
  for (const auto& s : r.not_possible) out += "  not possible: " + s + "\n";
  char b[256];
  std::snprintf(b, sizeof b, "  %-22s %-26s %9s %12s %12s %9s\n", "", "check", "segments", "rms", "max |e|",
                "max %");
  out += b;
  for (const TruthlessRow& row : r.rows) {
    for (const TruthlessCheck& c : row.checks) {
      const std::string pct = c.unit == "deg/s" ? std::to_string(c.max_rel_pct).substr(0, 6) : "-";
      std::snprintf(b, sizeof b, "  %-22s %-26s %9zu %12.4g %12.4g %9s  %s\n", row.name.c_str(),
                    c.name.c_str(), c.segments, c.rms, c.max_abs, pct.c_str(), c.unit.c_str());
      out += b;
    }
  }
  return out;
}

}  // namespace imucal::host::eval
