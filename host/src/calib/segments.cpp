#include "calib/segments.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "calib/resolution.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"

namespace imucal::host::calib {
namespace {

const char* kAxisNames = "xyz";

double median_dt(const std::vector<double>& t) {
  if (t.size() < 2) return 0.0;
  std::vector<double> dt;
  const std::size_t step = std::max<std::size_t>(1, t.size() / 10000);
  for (std::size_t i = step; i < t.size(); i += step) dt.push_back((t[i] - t[i - step]) / double(step));
  std::nth_element(dt.begin(), dt.begin() + dt.size() / 2, dt.end());
  return dt[dt.size() / 2];
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(p * double(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

int dominant_axis(const Eigen::Vector3d& v) {
  int a = 0;
  v.cwiseAbs().maxCoeff(&a);
  return a;
}

// Mean and std (population) of channel x over rows [b, e), two-pass.
void window_stats(const std::vector<double>& x, std::size_t b, std::size_t e, double& mean, double& sd) {
  double sum = 0.0;
  for (std::size_t i = b; i < e; ++i) sum += x[i];
  mean = sum / double(e - b);
  double ss = 0.0;
  for (std::size_t i = b; i < e; ++i) ss += (x[i] - mean) * (x[i] - mean);
  sd = std::sqrt(ss / double(e - b));
}

}  // namespace

std::string SegmentLabel::name() const {
  const std::string a(1, kAxisNames[axis]);
  if (motion == Motion::kStatic) return a + (sign > 0 ? "_up" : "_down");
  return "rot_" + a + (sign > 0 ? "_ccw" : "_cw");
}

std::optional<SegmentLabel> parse_label(const std::string& text) {
  for (const auto& l : all_static_labels())
    if (l.name() == text) return l;
  for (const auto& l : all_rate_labels())
    if (l.name() == text) return l;
  return std::nullopt;
}

std::vector<SegmentLabel> all_static_labels() {
  std::vector<SegmentLabel> v;
  for (int a = 0; a < 3; ++a)
    for (int s : {1, -1}) v.push_back({Motion::kStatic, a, s});
  return v;
}

std::vector<SegmentLabel> all_rate_labels() {
  std::vector<SegmentLabel> v;
  for (int a = 0; a < 3; ++a)
    for (int s : {1, -1}) v.push_back({Motion::kRate, a, s});
  return v;
}

Segment make_segment(const Recording& rec, std::size_t file, const SegmentLabel& label, std::size_t begin,
                     std::size_t end) {
  Segment s;
  s.label = label;
  s.file = file;
  s.source = rec.source;
  s.begin = begin;
  s.end = end;
  const auto& t = rec.col("t");
  s.t_start = t[begin];
  s.t_end = t[end - 1];
  const double n = double(end - begin);
  for (int c = 0; c < 6; ++c) {
    const auto& x = rec.col(kSensorColumns[c]);
    double sum = 0.0;
    for (std::size_t i = begin; i < end; ++i) sum += x[i];
    const double mean = sum / n;
    double ss = 0.0;
    for (std::size_t i = begin; i < end; ++i) ss += (x[i] - mean) * (x[i] - mean);
    const double var = n > 1 ? ss / (n - 1) : 0.0;
    if (c < 3) {
      s.gyro_mean(c) = mean;
      s.gyro_var(c) = var;
    } else {
      s.accel_mean(c - 3) = mean;
      s.accel_var(c - 3) = var;
    }
  }
  return s;
}

// A labelled run must be one steady pose: a sample more than 8 robust standard deviations
// (1.4826 MAD, at least the data's resolution q: on a channel that sits on two or three values
// the MAD is 0, yet a neighbouring value is noise, not a glitch) from the run's median on any
// channel is a glitch or a wrong label, and pooling it would silently bias the fit, so it is
// refused with its line.
static void check_labelled_run(const Recording& rec, const std::string& label, std::size_t b, std::size_t e) {
  for (const char* ch : kSensorColumns) {
    const std::vector<double>& x = rec.col(ch);
    std::vector<double> v(x.begin() + static_cast<std::ptrdiff_t>(b),
                          x.begin() + static_cast<std::ptrdiff_t>(e));
    const double med = percentile(v, 0.5);
    for (double& d : v) d = std::abs(d - med);
    const double mad = percentile(v, 0.5);
    const double q = data_resolution(x, b, e);
    const double sigma = std::max(1.4826 * mad, q);
    const double limit = 8.0 * std::max(sigma, 1e-6 * (std::abs(med) + 1.0));
    for (std::size_t i = b; i < e; ++i) {
      if (std::abs(x[i] - med) > limit) {
        throw InputError(where(rec.source, rec.line_of(i)) + "column '" + ch + "' = " + std::to_string(x[i]) +
                         " deviates from its '" + label + "' segment (median " + std::to_string(med) +
                         ", robust sigma " + std::to_string(sigma) +
                         "): a glitch or a wrong label; fix the label or use --segments auto");
      }
    }
  }
}

std::vector<Segment> segments_from_labels(const Recording& rec, std::size_t file) {
  auto it = rec.text.find("label");
  if (it == rec.text.end()) throw InputError(rec.source + ": no 'label' column (use --segments auto)");
  const auto& lab = it->second;
  std::vector<Segment> out;
  std::size_t i = 0;
  while (i < lab.size()) {
    if (lab[i].empty()) {
      ++i;
      continue;
    }
    const auto parsed = parse_label(lab[i]);
    if (!parsed) {
      throw InputError(where(rec.source, rec.line_of(i)) + "unknown label '" + lab[i] +
                       "' (expected x_up .. z_down, rot_x_cw .. rot_z_ccw, or empty)");
    }
    std::size_t j = i;
    while (j < lab.size() && lab[j] == lab[i]) ++j;
    if (j - i >= 2) {
      check_labelled_run(rec, lab[i], i, j);
      out.push_back(make_segment(rec, file, *parsed, i, j));
    }
    i = j;
  }
  return out;
}

namespace {

// b0 of the header: among the steady windows (every window-length-th as a candidate), the gyro
// mean that explains the most steady windows as a rest or as a rotation about gravity at K; then
// the mean of the windows within 0.1 K of it.
Eigen::Vector3d static_gyro_level(const std::vector<Eigen::Vector3d>& gmean,
                                  const std::vector<Eigen::Vector3d>& amean, const std::vector<bool>& steady,
                                  std::size_t every, double rate_ref) {
  std::vector<std::size_t> idx;
  for (std::size_t k = 0; k < steady.size(); k += every)
    if (steady[k]) idx.push_back(k);
  if (idx.empty()) return Eigen::Vector3d::Zero();
  std::size_t best = idx.front(), best_score = 0;
  for (std::size_t c : idx) {
    std::size_t score = 0;
    for (std::size_t j : idx) {
      const Eigen::Vector3d d = gmean[j] - gmean[c];
      const double r = d.norm();
      if (r < 0.1 * rate_ref) {
        ++score;
      } else if (std::abs(r - rate_ref) < 0.25 * rate_ref &&
                 d.cross(amean[j].normalized()).norm() < 0.2 * r) {
        ++score;
      }
    }
    if (score > best_score) {
      best_score = score;
      best = c;
    }
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double count = 0.0;
  for (std::size_t j : idx) {
    if ((gmean[j] - gmean[best]).norm() < 0.1 * rate_ref) {
      sum += gmean[j];
      count += 1.0;
    }
  }
  return sum / count;
}

double sensor_resolution(const Recording& rec, const std::array<const char*, 3>& cols) {
  double q = 0.0;
  for (const char* c : cols) q = std::max(q, data_resolution(rec.col(c)));
  return q;
}

}  // namespace

std::vector<Segment> detect_segments(const Recording& rec, std::size_t file, const DetectOptions& opt,
                                     DetectReport* report) {
  const std::size_t n = rec.rows();
  const double dt = median_dt(rec.col("t"));
  if (!(dt > 0.0)) throw InputError(rec.source + ": cannot find segments: fewer than 2 samples");
  const std::size_t w = std::max<std::size_t>(8, static_cast<std::size_t>(std::lround(opt.window_s / dt)));
  if (n < 3 * w) return {};
  const std::size_t h = w / 2;
  const std::size_t stride = std::max<std::size_t>(1, w / 8);
  std::array<const std::vector<double>*, 6> ch;
  for (int c = 0; c < 6; ++c) ch[c] = &rec.col(kSensorColumns[c]);

  // Windows [k stride, k stride + w), centred on row k stride + h.
  const std::size_t m = (n - w) / stride + 1;
  std::vector<double> gsd(m), asd(m);
  std::vector<Eigen::Vector3d> gmean(m), amean(m), asdv(m);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t b = k * stride, e = b + w;
    double gs = 0.0, as = 0.0;
    for (int c = 0; c < 3; ++c) {
      double mean, sd;
      window_stats(*ch[c], b, e, mean, sd);
      gmean[k](c) = mean;
      gs = std::max(gs, sd);
      window_stats(*ch[c + 3], b, e, mean, sd);
      amean[k](c) = mean;
      asdv[k](c) = sd;
      as = std::max(as, sd);
    }
    gsd[k] = gs;
    asd[k] = as;
  }
  DetectReport rep;
  rep.window_samples = w;
  rep.gyro_resolution = sensor_resolution(rec, kGyroColumns);
  rep.accel_resolution = sensor_resolution(rec, kAccelColumns);
  const double uniform = 1.0 / std::sqrt(12.0);  // std of a uniform rounding error, in steps
  rep.gyro_noise_floor = std::max(percentile(gsd, opt.noise_percentile), uniform * rep.gyro_resolution);
  rep.accel_noise_floor = std::max(percentile(asd, opt.noise_percentile), uniform * rep.accel_resolution);
  rep.gyro_threshold = std::max(opt.steady_factor * rep.gyro_noise_floor, 1e-3 * opt.rate_ref);
  rep.accel_threshold = std::max(opt.steady_factor * rep.accel_noise_floor, 1e-3 * opt.gravity);

  std::vector<bool> steady(m);
  for (std::size_t k = 0; k < m; ++k) steady[k] = gsd[k] < rep.gyro_threshold && asd[k] < rep.accel_threshold;
  const std::size_t per_window = std::max<std::size_t>(1, w / stride);  // windows one window apart
  const Eigen::Vector3d b0 = static_gyro_level(gmean, amean, steady, per_window, opt.rate_ref);
  rep.gyro_static_level = b0;
  if (report) *report = rep;
  const double window_s = double(w) * dt;

  // Window label: 0..5 static, 6..11 rate about gravity, 12..17 rate about a horizontal axis
  // (index into the static / rate label lists), -1 none.
  std::vector<int> code(m, -1);
  for (std::size_t k = 0; k < m; ++k) {
    const Eigen::Vector3d wc = gmean[k] - b0;
    const double rate = wc.norm();
    if (!(gsd[k] < rep.gyro_threshold)) {
      // A rotation whose rate ripples (a servo's dither): a larger std is steady when the window's
      // mean equals those one window before and after it (a ramp's does not).
      const bool ripple = rate >= 0.1 * opt.rate_ref && gsd[k] < opt.rate_ripple * rate && k >= per_window &&
                          k + per_window < m &&
                          (gmean[k + per_window] - gmean[k]).norm() < rep.gyro_threshold &&
                          (gmean[k] - gmean[k - per_window]).norm() < rep.gyro_threshold;
      if (!ripple) continue;
    }
    const Eigen::Vector3d& a = amean[k];
    if (asd[k] < rep.accel_threshold) {
      const Eigen::Vector3d up = a.normalized();
      if (rate < 0.1 * opt.rate_ref) {
        // Gravity turns by |w_c x up| W within the window: more than the accel's noise is a tilt.
        if (opt.gravity * wc.cross(up).norm() * window_s > rep.accel_threshold) continue;
        const int ax = dominant_axis(a);
        if (std::abs(a(ax)) < 0.8 * a.norm()) continue;  // tilted, not one of the six poses
        code[k] = 2 * ax + (a(ax) > 0 ? 0 : 1);
      } else {
        if (wc.cross(up).norm() > 0.2 * rate) continue;  // not about gravity: a tilt
        const int ax = dominant_axis(wc);
        if (std::abs(wc(ax)) < 0.8 * rate) continue;
        code[k] = 6 + 2 * ax + (wc(ax) > 0 ? 0 : 1);
      }
    } else if (rate >= 0.5 * opt.rate_ref) {
      const int ax = dominant_axis(wc);
      if (std::abs(wc(ax)) < 0.8 * rate) continue;
      if (!(asdv[k](ax) < std::max(rep.accel_threshold, 0.05 * opt.gravity))) continue;
      if (std::abs(a(ax)) > 0.2 * opt.gravity) continue;
      double perp = 0.0;  // mean square of the two other accel components
      for (int j = 0; j < 3; ++j)
        if (j != ax) perp += asdv[k](j) * asdv[k](j) + a(j) * a(j);
      if (std::abs(std::sqrt(perp) - opt.gravity) > 0.2 * opt.gravity) continue;
      code[k] = 12 + 2 * ax + (wc(ax) > 0 ? 0 : 1);
    }
  }

  const auto statics = all_static_labels();
  const auto rates = all_rate_labels();
  std::vector<Segment> out;
  std::size_t k = 0;
  while (k < m) {
    if (code[k] < 0) {
      ++k;
      continue;
    }
    std::size_t j = k;
    while (j < m && code[j] == code[k]) ++j;
    // Windows [k, j) are steady: centres k stride + h .. (j-1) stride + h, trimmed by h more.
    const std::size_t b = k * stride + 2 * h;
    const std::size_t e = (j - 1) * stride + 1;
    if (e > b && e - b >= w) {
      const SegmentLabel lab = code[k] < 6 ? statics[code[k]] : rates[(code[k] - 6) % 6];
      out.push_back(make_segment(rec, file, lab, b, e));
    }
    k = j;
  }
  return out;
}

bool is_horizontal_axis(const Segment& s) {
  if (s.label.motion != Motion::kRate) return false;
  const int a = s.label.axis;
  double along = 0.0, total = 0.0;
  for (int j = 0; j < 3; ++j) {
    const double ms = s.accel_var(j) + s.accel_mean(j) * s.accel_mean(j);
    total += ms;
    if (j == a) along = ms;
  }
  return std::sqrt(along) < 0.2 * std::sqrt(total);
}

// The whole turns of a rate segment (see the header); nullopt: less than one turn about a
// horizontal axis.
std::optional<Segment> whole_turns(const Recording& rec, const Segment& s, double rate_ref) {
  const auto& t = rec.col("t");
  const double dt = median_dt(t);
  if (!(dt > 0.0)) return s;
  if (is_horizontal_axis(s)) {
    // Gravity's angle in the plane normal to the axis, unwrapped; keep [begin, first row at n turns).
    const int a = s.label.axis;
    const auto& y = rec.col(kAccelColumns[(a + 1) % 3]);
    const auto& z = rec.col(kAccelColumns[(a + 2) % 3]);
    std::vector<double> angle(s.samples());
    double prev = std::atan2(z[s.begin], y[s.begin]), acc = 0.0;
    for (std::size_t i = s.begin; i < s.end; ++i) {
      const double now = std::atan2(z[i], y[i]);
      acc += std::remainder(now - prev, 2.0 * 3.14159265358979323846);
      prev = now;
      angle[i - s.begin] = std::abs(acc);
    }
    const double turns = std::floor(angle.back() / (2.0 * 3.14159265358979323846));
    if (turns < 1.0) return std::nullopt;
    std::size_t keep = 0;
    while (keep < angle.size() && angle[keep] < turns * 2.0 * 3.14159265358979323846) ++keep;
    Segment out = make_segment(rec, s.file, s.label, s.begin, s.begin + std::max<std::size_t>(keep, 2));
    out.horizontal_axis = true;
    return out;
  }
  const double period = 2.0 * 3.14159265358979323846 / rate_ref;
  bool gaps = false;
  for (std::size_t i = s.begin + 1; i < s.end && !gaps; ++i) gaps = t[i] - t[i - 1] > 1.5 * dt;
  if (gaps) {  // samples missing: count the turns on t
    const double span = t[s.end - 1] - t[s.begin] + dt;
    if (span < period) return s;
    const double keep_s = std::floor(span / period) * period;
    std::size_t e = s.begin;
    while (e < s.end && t[e] - t[s.begin] < keep_s - 0.5 * dt) ++e;
    if (e >= s.end || e < s.begin + 2) return s;
    return make_segment(rec, s.file, s.label, s.begin, e);
  }
  const double span = double(s.samples()) * dt;
  if (span < period) return s;
  const auto keep = static_cast<std::size_t>(std::lround(std::floor(span / period) * period / dt));
  if (keep >= s.samples() || keep < 2) return s;
  return make_segment(rec, s.file, s.label, s.begin, s.begin + keep);
}

std::vector<Segment> find_segments(const Recording& rec, std::size_t file, SegmentSource source,
                                   const DetectOptions& opt, std::string* used, DetectReport* report) {
  rec.require(time_and_sensor_columns());
  const bool has_labels = rec.text.count("label") != 0;
  const bool use_labels =
      source == SegmentSource::kLabel || (source == SegmentSource::kDefault && has_labels);
  if (used) *used = use_labels ? "label" : "auto";
  auto segs = use_labels ? segments_from_labels(rec, file) : detect_segments(rec, file, opt, report);
  std::vector<Segment> out;
  for (auto& s : segs) {
    if (s.label.motion != Motion::kRate) {
      out.push_back(s);
      continue;
    }
    s.horizontal_axis = is_horizontal_axis(s);
    if (!opt.whole_turns) {
      out.push_back(s);
      continue;
    }
    const std::optional<Segment> cut = whole_turns(rec, s, opt.rate_ref);
    if (cut) {
      out.push_back(*cut);
    } else if (use_labels) {
      throw InputError(rec.source + ": " + s.label.name() + " segment at t=" + format_number(s.t_start) +
                       ".." + format_number(s.t_end) +
                       " s: the rotation axis is horizontal and gravity turns less than one whole turn "
                       "in it: hold the rotation for at least one turn (2 pi / rate ref s), or label "
                       "a tilt as a transition (empty label)");
    }  // auto: a tilt about a horizontal axis, a transition
  }
  return out;
}

}  // namespace imucal::host::calib
