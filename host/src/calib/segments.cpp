#include "calib/segments.hpp"

#include <algorithm>
#include <array>
#include <cmath>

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
// (1.4826 MAD) from the run's median on any channel is a glitch or a wrong label, and pooling it
// would silently bias the fit, so it is refused with its line.
static void check_labelled_run(const Recording& rec, const std::string& label, std::size_t b, std::size_t e) {
  for (const char* ch : kSensorColumns) {
    const std::vector<double>& x = rec.col(ch);
    std::vector<double> v(x.begin() + static_cast<std::ptrdiff_t>(b),
                          x.begin() + static_cast<std::ptrdiff_t>(e));
    const double med = percentile(v, 0.5);
    for (double& d : v) d = std::abs(d - med);
    const double mad = percentile(v, 0.5);
    const double limit = 8.0 * std::max(1.4826 * mad, 1e-6 * (std::abs(med) + 1.0));
    for (std::size_t i = b; i < e; ++i) {
      if (std::abs(x[i] - med) > limit) {
        throw InputError(where(rec.source, rec.line_of(i)) + "column '" + ch + "' = " + std::to_string(x[i]) +
                         " deviates from its '" + label + "' segment (median " + std::to_string(med) +
                         ", robust sigma " + std::to_string(1.4826 * mad) +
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
  std::vector<Eigen::Vector3d> gmean(m), amean(m);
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
      as = std::max(as, sd);
    }
    gsd[k] = gs;
    asd[k] = as;
  }
  DetectReport rep;
  rep.window_samples = w;
  rep.gyro_noise_floor = percentile(gsd, opt.noise_percentile);
  rep.accel_noise_floor = percentile(asd, opt.noise_percentile);
  rep.gyro_threshold = std::max(opt.steady_factor * rep.gyro_noise_floor, 1e-3 * opt.rate_ref);
  rep.accel_threshold = std::max(opt.steady_factor * rep.accel_noise_floor, 1e-3 * opt.gravity);
  if (report) *report = rep;

  // Window label: 0..5 static, 6..11 rate (index into static / rate label lists), -1 none.
  std::vector<int> code(m, -1);
  for (std::size_t k = 0; k < m; ++k) {
    if (!(gsd[k] < rep.gyro_threshold && asd[k] < rep.accel_threshold)) continue;
    const Eigen::Vector3d& g = gmean[k];
    if (g.norm() < 0.1 * opt.rate_ref) {
      const Eigen::Vector3d& a = amean[k];
      const int ax = dominant_axis(a);
      if (std::abs(a(ax)) < 0.8 * a.norm()) continue;  // tilted, not one of the six poses
      code[k] = 2 * ax + (a(ax) > 0 ? 0 : 1);
    } else {
      const int ax = dominant_axis(g);
      if (std::abs(g(ax)) < 0.8 * g.norm()) continue;
      code[k] = 6 + 2 * ax + (g(ax) > 0 ? 0 : 1);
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
      const SegmentLabel lab = code[k] < 6 ? statics[code[k]] : rates[code[k] - 6];
      out.push_back(make_segment(rec, file, lab, b, e));
    }
    k = j;
  }
  return out;
}

// The first whole turns of a rate segment (see the header).
Segment whole_turns(const Recording& rec, const Segment& s, double rate_ref) {
  const double dt = median_dt(rec.col("t"));
  const double period = 2.0 * 3.14159265358979323846 / rate_ref;
  const double span = double(s.samples()) * dt;
  if (!(dt > 0.0) || span < period) return s;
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
  if (opt.whole_turns) {
    for (auto& s : segs)
      if (s.label.motion == Motion::kRate) s = whole_turns(rec, s, opt.rate_ref);
  }
  return segs;
}

}  // namespace imucal::host::calib
