#include "protocol/protocol_truth.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>

#include "io/channels.hpp"
#include "io/errors.hpp"
#include "io/units.hpp"
#include "model/earth.hpp"
#include "protocol/pose_attitude.hpp"
#include "protocol/ramp_fit.hpp"

namespace imucal::host::protocol {
namespace {

std::string fmt_deg(double rad) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", rad / kDegToRad);
  return b;
}

// The ramp into match segment k (its protocol segment has `ramp`) from segment k - 1: fits t0
// and writes truth on the rows between the two pieces.
RampTruth ramp_truth(const Recording& rec, const Protocol& p, const std::vector<AssignedTruth>& assigned,
                     std::size_t k, std::array<std::vector<double>, 6>& truth, std::vector<double>& heading) {
  const AssignedTruth &ta = assigned[k - 1], &tb = assigned[k];
  const MatchedSegment &a = *ta.segment, &b = *tb.segment;
  const ProtocolSegment &pa = *a.spec, &pb = *b.spec;
  const Ramp& ramp = *pb.ramp;
  const Eigen::Vector3d axis = pb.kind == Kind::kRate ? pb.axis : pa.axis;
  RampTruth rt;
  rt.segment = pb.index;
  rt.w0 = pa.kind == Kind::kRate ? pa.rate : 0.0;
  rt.w1 = pb.kind == Kind::kRate ? pb.rate : 0.0;
  const auto& t = rec.col(kTimeColumn);
  const std::string head = p.source + ": " + pb.describe() + ": the ramp from " + pa.describe() + ": ";
  const double dt = rec.rows() > 1 ? (t.back() - t.front()) / double(rec.rows() - 1) : 0.0;
  const std::size_t d_rows = dt > 0.0 ? std::size_t(std::lround(ramp.duration_s / dt)) : 0;
  const std::size_t margin = std::min({d_rows, (a.end - a.begin) / 2, (b.end - b.begin) / 2});
  const std::size_t lo = a.end - margin, hi = b.begin + margin;
  rt.gap_start = t[a.end - 1];
  rt.gap_end = t[b.begin];
  if (!(t[hi - 1] - t[lo] >= ramp.duration_s)) {
    char m[240];
    std::snprintf(m, sizeof m,
                  "expected a %g s ramp; the recording has %.3f s between the holds' middles (%.3f-%.3f s)",
                  ramp.duration_s, t[hi - 1] - t[lo], t[lo], t[hi - 1]);
    throw InputError(head + m + ": fix ramp.duration_s");
  }
  const double g0 = a.stats.gyro_mean.dot(axis), g1 = b.stats.gyro_mean.dot(axis);
  rt.scale = (g1 - g0) / (rt.w1 - rt.w0);
  if (!(rt.scale > 0.5 && rt.scale < 2.0)) {
    char m[240];
    std::snprintf(m, sizeof m,
                  "the holds' mean gyro about the table axis changes by %.4g deg/s for a commanded change of "
                  "%.4g deg/s (scale %.3g, expected 0.5..2)",
                  (g1 - g0) / kDegToRad, (rt.w1 - rt.w0) / kDegToRad, rt.scale);
    throw InputError(head + m + ": check the holds' rates and axis");
  }
  const Eigen::Vector3d a2 = axis.cwiseAbs2();
  const double sigma = std::sqrt(0.5 * (a2.dot(a.stats.gyro_var) + a2.dot(b.stats.gyro_var))) / rt.scale;
  std::vector<double> tw, ww;
  for (std::size_t i = lo; i < hi; ++i) {
    double g = 0.0;
    for (int c = 0; c < 3; ++c) g += axis(c) * rec.col(kSensorColumns[c])[i];
    tw.push_back(t[i]);
    ww.push_back(rt.w0 + (g - g0) / rt.scale);
  }
  const RampFit f = fit_ramp_start(tw, ww, rt.w0, rt.w1, ramp.duration_s, sigma);
  rt.t0 = f.t0;
  rt.sigma_t0 = f.sigma_t0;
  rt.rms = f.rms;
  rt.limit = f.limit;
  if (!f.ok()) {
    char m[320];
    std::snprintf(
        m, sizeof m,
        "the %s profile over %g s fitted at t0 = %.3f s leaves an RMS residual of %.4g deg/s, above "
        "the limit %.4g deg/s (the holds' noise + 5 of its standard errors + 1 %% of the step)",
        ramp.profile.c_str(), ramp.duration_s, f.t0, f.rms / kDegToRad, f.limit / kDegToRad);
    throw InputError(
        head + m +
        ": the table's transition does not follow the profile: fix ramp.profile / ramp.duration_s, "
        "or leave `ramp` out to mask the transition");
  }
  const double overlap = 0.25 * ramp.duration_s;
  if (f.t0 < rt.gap_start - overlap || f.t0 + ramp.duration_s > rt.gap_end + overlap) {
    char m[240];
    std::snprintf(m, sizeof m,
                  "the fitted ramp %.3f-%.3f s reaches more than %.3g s into the holds (gap %.3f-%.3f s)",
                  f.t0, f.t0 + ramp.duration_s, overlap, rt.gap_start, rt.gap_end);
    throw InputError(head + m + ": raise --guard, or check ramp.duration_s");
  }
  const AssignedTruth& on_axis = pb.kind == Kind::kRate ? tb : ta;  // its accel is g u
  const Eigen::Vector3d up = on_axis.accel / on_axis.accel.norm();
  const double earth_up = earth_rate_vertical(p.latitude_deg);
  for (std::size_t i = a.end; i < b.begin; ++i) {
    const double tau = t[i] - f.t0;
    Eigen::Vector3d g, acc;
    double h = NAN;
    if (tau < 0.0) {
      g = ta.gyro;
      acc = ta.accel;
      if (ta.heading_known) h = ta.heading;
    } else if (tau > ramp.duration_s) {
      g = tb.gyro;
      acc = tb.accel;
      if (tb.heading_known) h = tb.heading;
    } else {
      g = cycloidal_rate(rt.w0, rt.w1, ramp.duration_s, tau) * axis + earth_up * up;
      acc = on_axis.accel;
    }
    for (int c = 0; c < 3; ++c) {
      truth[c][i] = g(c);
      truth[c + 3][i] = acc(c);
    }
    heading[i] = h;
  }
  rt.rows = b.begin - a.end;
  return rt;
}

}  // namespace

TruthResult protocol_truth(const Recording& rec, const Protocol& p, const MatchOptions& opt) {
  TruthResult r;
  r.match = match_protocol(rec, p, opt);
  r.recording = rec;
  const std::size_t n = rec.rows();
  std::array<std::vector<double>, 6> truth;
  for (auto& c : truth) c.assign(n, NAN);
  std::vector<double> heading(n, NAN);

  const Eigen::Vector3d earth_n = earth_rate_enu(p.latitude_deg);
  const double earth_up = earth_rate_vertical(p.latitude_deg);
  std::optional<double> rig;
  if (p.heading_deg) rig = *p.heading_deg * kDegToRad;
  bool lost = false;  // the heading after a rate hold, until a new pose
  std::optional<calib::SegmentLabel> last_pose;
  Eigen::Vector3d last_up = Eigen::Vector3d::Zero();

  for (const MatchedSegment& ms : r.match.segments) {
    const ProtocolSegment& ps = *ms.spec;
    AssignedTruth a;
    a.segment = &ms;
    if (ps.kind == Kind::kHeadingStep) {
      if (rig) *rig += ps.angle;
      a.note = "masked (transition)";
    } else if (ps.kind == Kind::kRotation) {
      const double along_up = ps.axis.dot(last_up);
      if (std::abs(along_up) > 0.999) {
        if (rig) *rig += ps.angle * (along_up > 0 ? 1.0 : -1.0);
      }
      a.note = "masked (transition)";
    } else if (ps.kind == Kind::kStatic) {
      a.has_truth = true;
      const bool new_pose = ps.pose && (!last_pose || *last_pose != *ps.pose);
      if (ps.heading_deg) {
        rig = *ps.heading_deg * kDegToRad;
        lost = false;
      } else if (new_pose) {
        lost = false;
      }
      Eigen::Vector3d up;
      if (ps.pose) {
        up = Eigen::Vector3d::Unit(ps.pose->axis) * double(ps.pose->sign);
      } else {
        if (!(ms.stats.accel_mean.norm() > 0.5 * p.gravity)) {
          throw InputError(p.source + ": " + ps.describe() + ": the mean accel over " +
                           std::to_string(ms.t_start) + "-" + std::to_string(ms.t_end) + " s is " +
                           std::to_string(ms.stats.accel_mean.norm()) +
                           " m/s^2, too far below g to give the up direction (is the accel in m/s^2?)");
        }
        up = ms.stats.accel_mean.normalized();
      }
      a.accel = p.gravity * up;
      if (ps.pose && rig && !lost) {
        const Eigen::Matrix3d r_bn = pose_attitude(*ps.pose, *rig).toRotationMatrix().transpose();
        a.gyro = r_bn * earth_n;
        a.accel = r_bn * Eigen::Vector3d(0.0, 0.0, p.gravity);
        a.heading_known = true;
        a.heading = *rig;
        a.note = "Earth rate full (heading " + fmt_deg(*rig) + " deg)";
      } else {
        a.gyro = earth_up * up;
        a.note =
            std::string("Earth rate vertical only (") + (ps.pose ? "heading unknown" : "pose unknown") + ")";
      }
      last_pose = ps.pose;
      last_up = up;
    } else {  // rate hold
      a.has_truth = true;
      const Eigen::Vector3d& am = ms.stats.accel_mean;
      const double along = am.dot(ps.axis);
      if (!(std::abs(along) >= 0.9 * am.norm()) || !(am.norm() > 0.5 * p.gravity)) {
        char b[160];
        std::snprintf(b, sizeof b, "the mean accel along the table axis is %.3g of |a| = %.4g m/s^2", along,
                      am.norm());
        throw InputError(
            p.source + ": " + ps.describe() + " at " + std::to_string(ms.t_start) + "-" +
            std::to_string(ms.t_end) + " s: expected a vertical table axis, found " + b +
            ": `imucal truth` models vertical table axes only (gravity and Earth rate fixed in the "
            "body frame); check the axis in the protocol");
      }
      const Eigen::Vector3d up = (along > 0 ? 1.0 : -1.0) * ps.axis;
      a.gyro = ps.rate * ps.axis + earth_up * up;
      a.accel = p.gravity * up;
      a.note = "commanded rate + vertical Earth rate";
      lost = true;
      last_up = up;
    }
    if (a.has_truth) {
      for (std::size_t i = ms.begin; i < ms.end; ++i) {
        for (int c = 0; c < 3; ++c) {
          truth[c][i] = a.gyro(c);
          truth[c + 3][i] = a.accel(c);
        }
        if (a.heading_known) heading[i] = a.heading;
      }
      r.rows_with_truth += ms.end - ms.begin;
    }
    r.assigned.push_back(a);
  }
  for (std::size_t k = 1; k < r.assigned.size(); ++k) {
    if (!r.match.segments[k].spec->ramp) continue;
    r.ramps.push_back(ramp_truth(rec, p, r.assigned, k, truth, heading));
    r.rows_with_truth += r.ramps.back().rows;
  }
  for (int c = 0; c < 6; ++c) r.recording.set_numeric(kTruthColumns[c], std::move(truth[c]));
  r.recording.set_numeric(kTrueHeadingColumn, std::move(heading));
  return r;
}

std::string truth_table(const TruthResult& r) {
  std::string out =
      "  #  kind          protocol                         start_s     end_s    rows  true gyro [deg/s]      "
      "             "
      "true accel [m/s^2]          note\n";
  char b[512];
  for (const AssignedTruth& a : r.assigned) {
    const MatchedSegment& ms = *a.segment;
    const ProtocolSegment& ps = *ms.spec;
    std::string what = ps.describe();
    what = what.substr(what.find('(') + 1);
    what.pop_back();
    if (a.has_truth) {
      const Eigen::Vector3d g = a.gyro / kDegToRad;
      std::snprintf(
          b, sizeof b,
          "%3zu  %-12s  %-31s %8.2f  %8.2f  %6zu  [%10.6g %10.6g %10.6g]  [%7.4f %7.4f %7.4f]  %s\n",
          ps.index + 1, kind_name(ps.kind), what.c_str(), ms.t_start, ms.t_end, ms.end - ms.begin, g(0), g(1),
          g(2), a.accel(0), a.accel(1), a.accel(2), a.note.c_str());
    } else {
      std::snprintf(b, sizeof b, "%3zu  %-12s  %-31s %8.2f  %8.2f  %6zu  %s\n", ps.index + 1,
                    kind_name(ps.kind), what.c_str(), ms.t_start, ms.t_end, ms.end - ms.begin,
                    a.note.c_str());
    }
    out += b;
  }
  if (!r.ramps.empty()) {
    out +=
        "ramps (commanded profile, start t0 fitted to the hold-calibrated gyro about the table axis):\n"
        "  into  w0 -> w1 [deg/s]          gap_start_s  gap_end_s        t0_s  t0-gap_start_s  sigma_t0_ms  "
        "rms/limit  scale      rows\n";
    double lo = INFINITY, hi = -INFINITY, worst = 0.0, sig = 0.0;
    for (const RampTruth& rt : r.ramps) {
      std::snprintf(b, sizeof b,
                    "  %4zu  %9.4g -> %-9.4g       %9.2f  %9.2f  %10.4f  %14.4f  %11.3f  %9.3f  %.5f  %6zu\n",
                    rt.segment + 1, rt.w0 / kDegToRad, rt.w1 / kDegToRad, rt.gap_start, rt.gap_end, rt.t0,
                    rt.t0 - rt.gap_start, 1e3 * rt.sigma_t0, rt.rms / rt.limit, rt.scale, rt.rows);
      out += b;
      lo = std::min(lo, rt.t0 - rt.gap_start);
      hi = std::max(hi, rt.t0 - rt.gap_start);
      worst = std::max(worst, rt.rms / rt.limit);
      sig = std::max(sig, rt.sigma_t0);
    }
    std::snprintf(
        b, sizeof b,
        "%zu ramps fitted: t0 - gap start %.4f..%.4f s, sigma_t0 <= %.3f ms, residual <= %.3f of its "
        "limit\n",
        r.ramps.size(), lo, hi, 1e3 * sig, worst);
    out += b;
  }
  const std::size_t n = r.recording.rows();
  std::snprintf(b, sizeof b, "truth on %zu of %zu rows (%.1f %%); the other rows are NaN (masked)\n",
                r.rows_with_truth, n, n ? 100.0 * double(r.rows_with_truth) / double(n) : 0.0);
  out += b;
  return out;
}

}  // namespace imucal::host::protocol
