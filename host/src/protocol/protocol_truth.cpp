#include "protocol/protocol_truth.hpp"

#include <cmath>
#include <cstdio>
#include <optional>

#include "io/channels.hpp"
#include "io/errors.hpp"
#include "io/units.hpp"
#include "model/earth.hpp"
#include "protocol/pose_attitude.hpp"

namespace imucal::host::protocol {
namespace {

std::string fmt_deg(double rad) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", rad / kDegToRad);
  return b;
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
  const std::size_t n = r.recording.rows();
  std::snprintf(b, sizeof b, "truth on %zu of %zu rows (%.1f %%); the other rows are NaN (masked)\n",
                r.rows_with_truth, n, n ? 100.0 * double(r.rows_with_truth) / double(n) : 0.0);
  out += b;
  return out;
}

}  // namespace imucal::host::protocol
