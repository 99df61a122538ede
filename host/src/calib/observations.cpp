#include "calib/observations.hpp"

#include <cmath>
#include <cstdio>

#include "io/errors.hpp"

namespace imucal::host::calib {
namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string where_segment(const Segment& s) {
  return s.source + ": " + s.label.name() + " segment at t=" + fmt(s.t_start) + ".." + fmt(s.t_end) + " s: ";
}

std::string hint(const SegmentLabel& l) {
  const char axis = static_cast<char>('X' + l.axis);
  if (l.motion == Motion::kStatic)
    return std::string("add a pose with ") + (l.sign > 0 ? "+" : "-") + axis + " up";
  return std::string("add a ") + (l.sign > 0 ? "counter-clockwise (positive)" : "clockwise (negative)") +
         " rotation about " + axis + " held vertical";
}

// The gyro bias next to a rate segment: the mean of the nearest static segment before it and the
// nearest after it in the same file (either alone when only one exists). `from` describes them.
bool adjacent_static_bias(const Segment& s, const std::vector<Segment>& segs, Eigen::Vector3d& bias,
                          std::string& from) {
  const Segment* before = nullptr;
  const Segment* after = nullptr;
  for (const auto& o : segs) {
    if (o.file != s.file || o.label.motion != Motion::kStatic) continue;
    if (o.t_end <= s.t_start && (!before || o.t_end > before->t_end)) before = &o;
    if (o.t_start >= s.t_end && (!after || o.t_start < after->t_start)) after = &o;
  }
  if (!before && !after) return false;
  bias.setZero();
  from.clear();
  int count = 0;
  for (const Segment* o : {before, after}) {
    if (!o) continue;
    bias += o->gyro_mean;
    from += (from.empty() ? "" : " and ") + o->label.name() + " at t=" + fmt(o->t_start) + ".." +
            fmt(o->t_end) + " s";
    ++count;
  }
  bias /= double(count);
  return true;
}

// The true inputs of one segment (see the header).
void segment_truth(const Segment& s, const std::vector<Segment>& segs, const Site& site, double rate_ref,
                   double tol, Eigen::Vector3d& w, Eigen::Vector3d& f, double& measured_rate) {
  measured_rate = 0.0;
  const int a = s.label.axis;
  w.setZero();
  f.setZero();
  if (s.label.motion == Motion::kStatic) {
    const double up = s.accel_mean(a);
    if (std::abs(std::abs(up) - site.gravity) > 0.1 * site.gravity || up * s.label.sign <= 0) {
      throw InputError(where_segment(s) + "accel along the up axis reads " + fmt(up) + " m/s2, expected " +
                       (s.label.sign > 0 ? "+" : "-") + fmt(site.gravity) + " (wrong label or units?)");
    }
    f(a) = s.label.sign * site.gravity;
    w(a) = s.label.sign * site.earth_rate_vertical;
    return;
  }
  const double up = s.accel_mean(a);
  if (!s.horizontal_axis && std::abs(up) < 0.8 * s.accel_mean.norm()) {
    throw InputError(where_segment(s) + "the rotation axis is neither vertical nor horizontal (accel mean " +
                     fmt(s.accel_mean(0)) + ", " + fmt(s.accel_mean(1)) + ", " + fmt(s.accel_mean(2)) +
                     " m/s2): turn about a vertical or a horizontal table axis, or label the segment as a "
                     "transition (empty label)");
  }
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  std::string from;
  const bool have_bias = adjacent_static_bias(s, segs, bias, from);
  const double raw = s.gyro_mean(a);
  const double rate = raw - bias(a);
  measured_rate = rate;
  if (rate * s.label.sign <= 0 || std::abs(std::abs(rate) - rate_ref) > tol * rate_ref) {
    const double needed = std::abs(std::abs(rate) - rate_ref) / rate_ref;
    const double suggest = std::ceil(needed * 120.0) / 100.0;  // 20 % above what this segment needs
    std::string msg = where_segment(s) + "turns at " + fmt(rate) + " rad/s";
    msg += have_bias ? " (gyro " + fmt(raw) + " rad/s minus the bias " + fmt(bias(a)) +
                           " rad/s of the static " + from + ")"
                     : " (no static segment in this file to take the gyro bias from: record a rest before "
                       "or after the rotation)";
    msg += ", not within " + fmt(100 * tol) + " % of the rate reference " + (s.label.sign > 0 ? "+" : "-") +
           fmt(rate_ref) + " rad/s: set --rate-ref to the table's rate";
    const double ratio = std::abs(rate) / rate_ref;
    if (std::abs(ratio * M_PI / 180.0 - 1.0) < 0.1) {
      msg += " (" + fmt(ratio) +
             " x the reference: the file's gyro reads deg/s, not rad/s? give --gyro-units "
             "deg/s)";
    } else if (ratio < 0.01) {
      msg += " (no turn on the gyro's " + std::string(1, char('x' + a)) +
             " axis: a dead axis, or the turn was about another one: check the label and the gyro column)";
    } else if (rate * s.label.sign > 0 && needed <= kPlausibleScaleError) {
      msg += ", or, if the gyro's scale error is that large, --rate-tolerance " + fmt(suggest);
    } else if (rate * s.label.sign > 0) {
      msg += " (a gyro scale error of " + fmt(100 * needed) +
             " % is no sensor's: the labels rot_<axis>_cw / _ccw mean turns at the one rate reference; a "
             "recording at several rates, such as step-rates, needs --method holds with truth columns)";
    }
    throw InputError(msg);
  }
  if (s.horizontal_axis) {
    // Whole turns about a horizontal axis: gravity and the Earth rate normal to the axis average out;
    // the Earth rate along it (Omega cos(lat) times the cosine of the axis' heading, unknown) is not
    // modelled. The accel mean is no observation (its truth, 0, holds only over exact turns).
    w(a) = s.label.sign * rate_ref;
    return;
  }
  const double u = up > 0 ? 1.0 : -1.0;
  f(a) = u * site.gravity;
  w(a) = s.label.sign * rate_ref + u * site.earth_rate_vertical;
}

}  // namespace

std::vector<Pose> make_poses(const std::vector<Segment>& segs, const Site& site, double rate_ref,
                             double rate_tolerance, double rate_spread) {
  std::vector<SegmentLabel> order = all_static_labels();
  for (const auto& l : all_rate_labels()) order.push_back(l);
  std::vector<Pose> out;
  for (const auto& label : order) {
    Pose p;
    p.label = label;
    Eigen::Vector3d gsum = Eigen::Vector3d::Zero(), asum = Eigen::Vector3d::Zero();
    Eigen::Vector3d gss = Eigen::Vector3d::Zero(), ass = Eigen::Vector3d::Zero();
    Eigen::Vector3d wsum = Eigen::Vector3d::Zero(), fsum = Eigen::Vector3d::Zero();
    double dof = 0.0;
    const Segment *slowest = nullptr, *fastest = nullptr;
    double lo = 0.0, hi = 0.0;
    for (const auto& s : segs) {
      if (s.label != label) continue;
      Eigen::Vector3d w, f;
      double rate = 0.0;
      segment_truth(s, segs, site, rate_ref, rate_tolerance, w, f, rate);
      if (label.motion != Motion::kStatic) {
        if (!slowest || std::abs(rate) < lo) slowest = &s, lo = std::abs(rate);
        if (!fastest || std::abs(rate) > hi) fastest = &s, hi = std::abs(rate);
      }
      if (s.horizontal_axis) p.accel_usable = false;
      const double n = double(s.samples());
      gsum += n * s.gyro_mean;
      asum += n * s.accel_mean;
      wsum += n * w;
      fsum += n * f;
      gss += (n - 1) * s.gyro_var;
      ass += (n - 1) * s.accel_var;
      dof += n - 1;
      p.samples += s.samples();
      ++p.segments;
    }
    if (p.samples == 0) continue;
    if (slowest && hi > (1.0 + rate_spread) * lo) {
      throw InputError(where_segment(*slowest) + "turns at " + fmt(lo) +
                       " rad/s, but the one at t=" + fmt(fastest->t_start) + ".." + fmt(fastest->t_end) +
                       " s" + (fastest->source == slowest->source ? "" : " of " + fastest->source) + " at " +
                       fmt(hi) +
                       " rad/s (each less the gyro bias of its static neighbours): segments of one label "
                       "must turn at one rate (the rate reference), these differ by " +
                       fmt(100 * (hi / lo - 1.0)) +
                       " %: label each rate's segments apart, or, for a recording at several rates (such as "
                       "step-rates), use --method holds with truth columns");
    }
    const double n = double(p.samples);
    p.gyro_mean = gsum / n;
    p.accel_mean = asum / n;
    p.gyro_truth = wsum / n;  // the model is linear: the pooled mean sees the mean truth
    p.accel_truth = fsum / n;
    if (dof > 0) {
      p.gyro_var = gss / dof;
      p.accel_var = ass / dof;
    }
    if (label.motion == Motion::kStatic && site.latitude_deg) {
      for (int i = 0; i < 3; ++i) p.gyro_row_usable[i] = (i == label.axis);
    }
    out.push_back(p);
  }
  return out;
}

const Pose* find_pose(const std::vector<Pose>& poses, const SegmentLabel& label) {
  for (const auto& p : poses)
    if (p.label == label) return &p;
  return nullptr;
}

std::string missing_labels(const std::vector<Pose>& poses, const std::vector<SegmentLabel>& wanted) {
  std::string msg;
  for (const auto& l : wanted) {
    if (find_pose(poses, l)) continue;
    if (!msg.empty()) msg += "; ";
    msg += "no " + l.name() + " segment found: " + hint(l);
  }
  return msg;
}

}  // namespace imucal::host::calib
