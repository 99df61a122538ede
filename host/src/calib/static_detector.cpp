#include "calib/static_detector.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>

#include "calib/resolution.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"

namespace imucal::host::calib {
namespace {

void fill_stats(const Recording& rec, StaticPose& p) {
  const auto& t = rec.col("t");
  p.t_start = t[p.begin];
  p.t_end = t[p.end - 1];
  const double n = double(p.samples());
  for (int i = 0; i < 3; ++i) {
    const auto& a = rec.col(kAccelColumns[i]);
    const auto& g = rec.col(kGyroColumns[i]);
    double sa = 0, sg = 0;
    for (std::size_t k = p.begin; k < p.end; ++k) {
      sa += a[k];
      sg += g[k];
    }
    p.accel_mean(i) = sa / n;
    p.gyro_mean(i) = sg / n;
    double va = 0, vg = 0;
    for (std::size_t k = p.begin; k < p.end; ++k) {
      va += (a[k] - p.accel_mean(i)) * (a[k] - p.accel_mean(i));
      vg += (g[k] - p.gyro_mean(i)) * (g[k] - p.gyro_mean(i));
    }
    p.accel_var(i) = n > 1 ? va / (n - 1) : 0.0;
    p.gyro_var(i) = n > 1 ? vg / (n - 1) : 0.0;
  }
}

Eigen::Matrix<double, 1, 9> geometry_row(const Eigen::Vector3d& u) {
  Eigen::Matrix<double, 1, 9> r;
  r << u(0) * u(0), u(0) * u(1), u(0) * u(2), u(1) * u(1), u(1) * u(2), u(2) * u(2), u(0), u(1), u(2);
  return r;
}

std::string cardinal_name(int axis, int sign) {
  return std::string(sign > 0 ? "+" : "-") + "XYZ"[axis] + " up";
}

}  // namespace

namespace {

// The initial period must be static: a window inside it whose variance is above kInitMotionFactor
// times the period's median window (at least (LSB / 2)^2, for quantised records whose windows are
// mostly 0) means the motion started before --init-static ended, and s0 (every threshold) would
// take the motion's variance. InputError naming where, with an --init-static that ends before it.
void refuse_motion_in_init(const Recording& rec, const StaticNoise& s, std::size_t half, double init_s) {
  if (s.init_end < 2 * half + 3) return;  // too short for whole windows: nothing to compare
  std::vector<double> inside(s.moving.begin() + std::ptrdiff_t(half),
                             s.moving.begin() + std::ptrdiff_t(s.init_end - half));
  std::nth_element(inside.begin(), inside.begin() + std::ptrdiff_t(inside.size() / 2), inside.end());
  // A quantised record's windows are mostly 0 but may reach (LSB / 2)^2 per axis when static: the
  // level is at least that, the LSB the smallest step between the period's distinct values.
  double floor2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double lsb = data_resolution(rec.col(kAccelColumns[i]), 0, s.init_end);
    floor2 += std::pow(lsb * lsb / 4.0, 2);
  }
  const double level = std::max(inside[inside.size() / 2], std::sqrt(floor2));
  const auto& t = rec.col("t");
  for (std::size_t k = half; k + half < s.init_end; ++k) {
    if (!(s.moving[k] > kInitMotionFactor * level)) continue;
    const double at = t[k - half] - t[0];  // the first window that sees it starts here
    char b[400];
    if (k <= 3 * half) {  // at the very start: a start-up glitch or a record begun in motion
      std::snprintf(b, sizeof b,
                    ": the initial static period (--init-static %.6g s) is not static from its start (its "
                    "first 1 s windows' accel variance is %.3g x the period's median): an outlier or "
                    "motion in the first rows (t < %.3g s); drop those rows",
                    init_s, s.moving[k] / level, t[std::min(s.init_end - 1, k + half)] - t[0]);
      throw InputError(rec.source + b);
    }
    std::snprintf(b, sizeof b,
                  ": the initial static period (--init-static %.6g s) moves from about t = %.4g s (its 1 s "
                  "window's accel variance is %.3g x the period's median): the rest ended before it; give "
                  "--init-static %.4g or less",
                  init_s, at, s.moving[k] / level, std::max(0.0, std::floor(at) - 1.0));
    throw InputError(rec.source + b);
  }
}

}  // namespace

StaticNoise static_noise(const Recording& rec, const StaticDetectOptions& opt) {
  rec.require({"t", "ax", "ay", "az"});
  const auto& t = rec.col("t");
  const std::size_t n = t.size();
  if (!(opt.init_static_s > 0.0)) {
    throw InputError(rec.source + ": multi-position needs the initial static time (--init-static SECONDS)");
  }
  StaticNoise s;
  while (s.init_end < n && t[s.init_end] - t[0] <= opt.init_static_s) ++s.init_end;
  if (s.init_end < 10 || s.init_end >= n) {
    throw InputError(rec.source + ": --init-static " + format_number(opt.init_static_s) + " s covers " +
                     std::to_string(s.init_end) + " of " + std::to_string(n) +
                     " samples (need at least 10 and some motion after it)");
  }
  const double dt = (t[n - 1] - t[0]) / double(n - 1);
  std::size_t half = std::size_t(std::lround(opt.window_s / dt / 2.0));
  if (half < 1) half = 1;
  s.window = 2 * half + 1;
  if (s.window > n) throw InputError(rec.source + ": the detection window is longer than the recording");
  // Variance of the initial period, per axis, then its norm.
  Eigen::Vector3d var0;
  for (int i = 0; i < 3; ++i) {
    const auto& a = rec.col(kAccelColumns[i]);
    double m = 0;
    for (std::size_t k = 0; k < s.init_end; ++k) m += a[k];
    m /= double(s.init_end);
    double v = 0;
    for (std::size_t k = 0; k < s.init_end; ++k) v += (a[k] - m) * (a[k] - m);
    var0(i) = v / double(s.init_end - 1);
  }
  // Floor for noise-free or heavily quantised data: (1e-6 |mean accel|)^2, so that rounding alone is static.
  Eigen::Vector3d mean0;
  for (int i = 0; i < 3; ++i) {
    const auto& a = rec.col(kAccelColumns[i]);
    double m = 0;
    for (std::size_t k = 0; k < s.init_end; ++k) m += a[k];
    mean0(i) = m / double(s.init_end);
  }
  s.init_variance_norm = std::max(var0.norm(), 1e-12 * mean0.squaredNorm());
  // Sliding centred variance by running sums of (a - a_0) (shifted for precision), window clipped at the
  // ends.
  s.moving.assign(n, 0.0);
  std::vector<double> var(n, 0.0);
  for (int i = 0; i < 3; ++i) {
    const auto& a = rec.col(kAccelColumns[i]);
    const double shift = a[0];
    std::vector<double> c1(n + 1, 0.0), c2(n + 1, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      const double d = a[k] - shift;
      c1[k + 1] = c1[k] + d;
      c2[k + 1] = c2[k] + d * d;
    }
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t lo = k >= half ? k - half : 0, hi = std::min(n, k + half + 1);
      const double m = double(hi - lo);
      const double mean = (c1[hi] - c1[lo]) / m;
      const double v = std::max(0.0, ((c2[hi] - c2[lo]) - m * mean * mean) / (m - 1));
      s.moving[k] += v * v;
    }
  }
  for (double& v : s.moving) v = std::sqrt(v);
  refuse_motion_in_init(rec, s, half, opt.init_static_s);
  return s;
}

std::vector<StaticPose> detect_static_poses(const Recording& rec, const StaticNoise& noise, double k,
                                            const StaticDetectOptions& opt) {
  const auto& t = rec.col("t");
  const std::size_t n = t.size();
  const double thr = k * noise.init_variance_norm;
  std::vector<StaticPose> poses;
  // The initial static period is the first pose, whatever the threshold.
  StaticPose first;
  first.begin = 0;
  first.end = noise.init_end;
  std::size_t k0 = noise.init_end;
  while (k0 < n && noise.moving[k0] <= thr) ++k0;  // the initial pose may last longer
  first.end = k0;
  fill_stats(rec, first);
  poses.push_back(first);
  std::size_t i = k0;
  while (i < n) {
    while (i < n && noise.moving[i] > thr) ++i;
    const std::size_t b = i;
    while (i < n && noise.moving[i] <= thr) ++i;
    if (i > b && t[i - 1] - t[b] >= opt.min_pose_s) {
      StaticPose p;
      p.begin = b;
      p.end = i;
      fill_stats(rec, p);
      poses.push_back(p);
    }
  }
  return poses;
}

double pose_geometry_condition(const std::vector<Eigen::Vector3d>& dirs) {
  if (dirs.size() < 9) return std::numeric_limits<double>::infinity();
  Eigen::MatrixXd a(dirs.size(), 9);
  for (std::size_t i = 0; i < dirs.size(); ++i) a.row(Eigen::Index(i)) = geometry_row(dirs[i].normalized());
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a);
  const auto& s = svd.singularValues();
  if (!(s(8) > 1e-12 * s(0))) return std::numeric_limits<double>::infinity();
  return s(0) / s(8);
}

std::vector<std::string> suggest_orientations(std::vector<Eigen::Vector3d> dirs, double limit,
                                              int max_suggestions) {
  std::vector<std::string> out;
  while (int(out.size()) < max_suggestions && !(pose_geometry_condition(dirs) < limit)) {
    double best = std::numeric_limits<double>::infinity();
    int best_axis = -1, best_sign = 1;
    Eigen::Vector3d best_dir;
    for (int axis = 0; axis < 3; ++axis) {
      for (int sign : {1, -1}) {
        Eigen::Vector3d u = Eigen::Vector3d::Zero();
        u(axis) = sign;
        // A tilted pose next to the cardinal one (20 deg towards the next axis) also excites the cross terms.
        Eigen::Vector3d tilt = u;
        tilt((axis + 1) % 3) = std::tan(20.0 * M_PI / 180.0);
        for (const Eigen::Vector3d& cand : {u, Eigen::Vector3d(tilt.normalized())}) {
          auto trial = dirs;
          trial.push_back(cand);
          // Below 9 poses the condition is infinite: rank the candidate by the distance to existing poses.
          double c = pose_geometry_condition(trial);
          if (!std::isfinite(c)) {
            double nearest = 2.0;
            for (const auto& d : dirs) nearest = std::min(nearest, (d.normalized() - cand).norm());
            c = 1e300 / (1.0 + nearest);
          }
          if (c < best) {
            best = c;
            best_axis = axis;
            best_sign = sign;
            best_dir = cand;
          }
        }
      }
    }
    if (best_axis < 0) break;
    out.push_back(cardinal_name(best_axis, best_sign) +
                  (best_dir.cwiseAbs().maxCoeff() < 0.999 ? " (tilted ~20 deg)" : ""));
    dirs.push_back(best_dir);
  }
  return out;
}

std::string orientation_advice(const std::vector<std::string>& s) {
  std::string out;
  for (const auto& x : s) out += (out.empty() ? "" : "; ") + std::string("add a pose with ") + x;
  return out;
}

}  // namespace imucal::host::calib
