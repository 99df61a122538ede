// The temperature-term fit of `imucal calibrate --temp-degree N` (temperature_fit.hpp).
#include "calib/temperature_fit.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "calib/observations.hpp"
#include "calib/structured_row_fit.hpp"
#include "io/errors.hpp"

namespace imucal::host::calib {
namespace {

constexpr double kRadSToDegH = 180.0 / M_PI * 3600.0;

using nlohmann::json;

// One window of a segment: its pose (means and truth, observations.hpp) and mean temperature.
struct Window {
  Pose pose;
  double temp_c = 0.0;
};

struct WindowSet {
  std::vector<Window> windows;
  std::size_t skipped = 0;  // windows with a non-finite temp
};

double mean_of(const std::vector<double>& v, std::size_t b, std::size_t e) {
  double s = 0.0;
  for (std::size_t k = b; k < e; ++k) s += v[k];
  return s / double(e - b);
}

double var_of(const std::vector<double>& v, std::size_t b, std::size_t e, double mean) {
  if (e - b < 2) return 0.0;
  double s = 0.0;
  for (std::size_t k = b; k < e; ++k) s += (v[k] - mean) * (v[k] - mean);
  return s / double(e - b - 1);
}

WindowSet make_windows(const std::vector<Recording>& recs, const CalibrationResult& lin,
                       const TemperatureFitOptions& opt) {
  WindowSet out;
  static const char* kG[3] = {"gx", "gy", "gz"};
  static const char* kA[3] = {"ax", "ay", "az"};
  for (const Segment& seg : lin.segments) {
    const Recording& rec = recs.at(seg.file);
    if (!rec.has("temp")) {
      throw InputError(rec.source +
                       ": --temp-degree needs a temp column (deg C) in every recording; this one has none "
                       "(drop --temp-degree for a calibration without temperature terms)");
    }
    const std::vector<double>& temp = rec.col("temp");
    const std::size_t n = seg.samples();
    if (n < 2) continue;
    const double rate_hz = double(n - 1) / std::max(seg.t_end - seg.t_start, 1e-9);
    double len_s = opt.window_s;
    if (seg.label.motion == Motion::kRate) {  // whole turns of 2 pi / K
      const double turn_s = 2.0 * M_PI / opt.rate_ref_rad_s;
      len_s = turn_s * std::max(1.0, std::round(opt.window_s / turn_s));
    }
    std::size_t len = static_cast<std::size_t>(std::llround(len_s * rate_hz));
    if (len < 2 || len > n) len = n;  // a segment shorter than a window is one window
    for (std::size_t b = seg.begin; b + len <= seg.end; b += len) {
      const std::size_t e = b + len;
      bool finite = true;
      for (std::size_t k = b; k < e && finite; ++k) finite = std::isfinite(temp[k]);
      if (!finite) {
        ++out.skipped;
        continue;
      }
      Segment w = seg;
      w.begin = b;
      w.end = e;
      if (rec.has("t")) {
        w.t_start = rec.col("t")[b];
        w.t_end = rec.col("t")[e - 1];
      }
      for (int i = 0; i < 3; ++i) {
        const auto& g = rec.col(kG[i]);
        const auto& a = rec.col(kA[i]);
        w.gyro_mean(i) = mean_of(g, b, e);
        w.gyro_var(i) = var_of(g, b, e, w.gyro_mean(i));
        w.accel_mean(i) = mean_of(a, b, e);
        w.accel_var(i) = var_of(a, b, e, w.accel_mean(i));
      }
      const std::vector<Pose> p = make_poses({w}, lin.site, opt.rate_ref_rad_s, opt.rate_tolerance);
      if (p.size() != 1) continue;
      out.windows.push_back({p.front(), mean_of(temp, b, e)});
    }
  }
  return out;
}

// The sample-weighted RMS of y - (b + M_i x) over the rows' windows: the linear fit on them.
double linear_rms(const std::vector<RowObs>& obs, const SensorCal& lin, int i) {
  double ss = 0.0, sw = 0.0;
  for (const RowObs& o : obs) {
    const double e = o.y - lin.bias(i) - lin.matrix.row(i).dot(o.x);
    ss += o.w * e * e;
    sw += o.w;
  }
  return sw > 0 ? std::sqrt(ss / sw) : 0.0;
}

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

struct SensorOut {
  Eigen::Vector3d rms = Eigen::Vector3d::Zero(), rms_linear = Eigen::Vector3d::Zero();
  Eigen::Vector3d span = Eigen::Vector3d::Zero(), scale_span = Eigen::Vector3d::Zero();
  Eigen::Vector3d quad = Eigen::Vector3d::Zero();
  bool g_fitted[3] = {false, false, false};  // gyro rows whose G row was fitted
};

}  // namespace

TemperatureFitResult fit_temperature_terms(const std::vector<Recording>& recs, const CalibrationResult& lin,
                                           const TemperatureFitOptions& opt) {
  std::string files;
  for (const auto& r : recs) files += (files.empty() ? "" : ", ") + r.source;
  const int N = opt.degree;
  if (N < 1 || N > static_cast<int>(kMaxTempDegree)) {
    throw InputError("calibrate: --temp-degree must be 0 (none) to 3, got " + std::to_string(N));
  }
  if (lin.calibration.has_g_sensitivity) {
    throw InputError(
        files +
        ": --temp-degree: the linear fit has a g-sensitivity, which the temperature fit does not model");
  }
  const WindowSet ws = make_windows(recs, lin, opt);
  if (ws.windows.empty()) throw InputError(files + ": --temp-degree: no window with a finite temp");
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
  for (const Window& w : ws.windows) {
    t_min = std::min(t_min, w.temp_c);
    t_max = std::max(t_max, w.temp_c);
  }
  const double need = kMinSpanPerDegreeK * N;
  const std::string need_text = fmt("%.0f K", need);
  if (!(t_max - t_min >= need)) {
    throw InputError(files +
                     fmt(": --temp-degree %.0f: the recordings span %.2f K (%.2f", N, t_max - t_min, t_min) +
                     fmt(" to %.2f degC); degree %.0f needs >= ", t_max, N) + need_text +
                     ": record at several temperatures or over a ramp, or lower --temp-degree");
  }
  const double t_ref = opt.t_ref_c ? *opt.t_ref_c : 0.5 * (t_min + t_max);
  if (!std::isfinite(t_ref) || t_ref < -100.0 || t_ref > 200.0) {
    throw InputError("calibrate: --temp-ref must be within [-100, 200] degC");
  }
  const double h = std::max({std::abs(t_min - t_ref), std::abs(t_max - t_ref), 1.0});

  Calibration cal = lin.calibration;
  TemperatureTerms<double>& tt = cal.temperature;
  tt = TemperatureTerms<double>{};
  tt.degree = static_cast<std::uint32_t>(N);
  tt.t_ref = t_ref;
  tt.t_min = t_min;
  tt.t_max = t_max;
  SensorOut out[2];
  const char* axis = "xyz";
  for (int s = 0; s < 2; ++s) {
    const bool gyro = s == 0;
    const char* name = gyro ? "gyro" : "accel";
    SensorCal& sc = gyro ? cal.gyro : cal.accel;
    const SensorCal& sl = gyro ? lin.calibration.gyro : lin.calibration.accel;
    for (int i = 0; i < 3; ++i) {
      std::vector<RowObs> obs;
      double xmax = 0.0;
      for (const Window& w : ws.windows) {
        if (gyro && !w.pose.gyro_row_usable[static_cast<std::size_t>(i)]) continue;
        RowObs o;
        o.x = gyro ? w.pose.gyro_truth : w.pose.accel_truth;
        if (gyro) o.f = w.pose.accel_truth;
        o.y = gyro ? w.pose.gyro_mean(i) : w.pose.accel_mean(i);
        o.u = (w.temp_c - t_ref) / h;
        o.w = double(w.pose.samples);
        o.temp_c = w.temp_c;
        xmax = std::max(xmax, std::abs(o.x(i)));
        obs.push_back(o);
      }
      double lo = t_max, hi = t_min, slo = t_max, shi = t_min;
      for (const RowObs& o : obs) {
        lo = std::min(lo, o.temp_c);
        hi = std::max(hi, o.temp_c);
        if (std::abs(o.x(i)) > 0.5 * xmax) {
          slo = std::min(slo, o.temp_c);
          shi = std::max(shi, o.temp_c);
        }
      }
      out[s].span(i) = std::max(0.0, hi - lo);
      out[s].scale_span(i) = std::max(0.0, shi - slo);
      const std::string row = std::string(name) + " " + axis[i] + " row";
      if (!(hi - lo >= need)) {
        throw InputError(files + ": --temp-degree: the " + row + "'s windows span " + fmt("%.2f K", hi - lo) +
                         "; degree " + std::to_string(N) + " needs >= " + need_text +
                         ": record at several temperatures or over a ramp, or lower --temp-degree");
      }
      if (!(shi - slo >= need)) {
        throw InputError(files + ": --temp-degree: the windows that excite the " + row + "'s scale (" +
                         (gyro ? std::string("rotations about ") : std::string("poses with ")) + axis[i] +
                         (gyro ? "" : " vertical") + ") span " + fmt("%.2f K", std::max(0.0, shi - slo)) +
                         "; degree " + std::to_string(N) + " needs >= " + need_text +
                         ": repeat them at other temperatures, or lower --temp-degree");
      }
      RowFit f;
      RowLayout L;
      L.N = N;
      L.quadratic = opt.quadratic;
      L.g_sens = gyro && opt.g_sensitivity && g_observable(obs);
      if (!fit_row(obs, L, f)) {
        throw InputError(
            files + ": --temp-degree: the " + row + "'s " + std::to_string(L.size()) +
            " parameters are not observable from its " + std::to_string(obs.size()) +
            " windows (rank-deficient; a degree-" + std::to_string(N) + " polynomial needs windows at " +
            std::to_string(N + 1) + " or more distinct temperatures" +
            (opt.quadratic ? std::string(", and the quadratic scale inputs at +x, -x and 0 on the axis")
                           : "") +
            "): add poses / rotations at other temperatures or lower --temp-degree");
      }
      store_row(f, gyro, i, h, L.g_sens, cal);
      out[s].g_fitted[i] = L.g_sens;
      out[s].quad(i) = f.q;
      out[s].rms(i) = f.rms;
      out[s].rms_linear(i) = linear_rms(obs, sl, i);
    }
    if (std::abs(sc.matrix.determinant()) < 1e-9)
      throw InputError(files + ": --temp-degree: the fitted M is singular");
  }

  json q;
  q["degree"] = N;
  q["reference_c"] = t_ref;
  q["reference_source"] = opt.t_ref_c ? "--temp-ref" : "middle of the fitted range";
  q["min_c"] = t_min;
  q["max_c"] = t_max;
  q["windows"] = ws.windows.size();
  q["window_s"] = opt.window_s;
  q["windows_skipped_non_finite_temp"] = ws.skipped;
  q["min_span_k"] = need;
  for (int s = 0; s < 2; ++s) {
    const std::string u = s == 0 ? "rad_s" : "m_s2";
    json g;
    g["residual_rms_" + u] = vector3_json(out[s].rms);
    g["residual_rms_linear_" + u] = vector3_json(out[s].rms_linear);
    g["span_k"] = vector3_json(out[s].span);
    g["scale_span_k"] = vector3_json(out[s].scale_span);
    if (opt.quadratic)
      g["scale_quadratic_per_" + std::string(s == 0 ? "rad_s" : "m_s2")] = vector3_json(out[s].quad);
    if (s == 0 && opt.g_sensitivity) {
      g["g_sensitivity_fitted"] = json::array({out[0].g_fitted[0], out[0].g_fitted[1], out[0].g_fitted[2]});
    }
    q[s == 0 ? "gyro" : "accel"] = g;
  }
  q["residual_over"] =
      "every window's mean (static and whole-turn rate windows), sample-weighted; _linear: the same windows "
      "through the linear lsq fit (no temperature terms)";
  q["note"] = "M and b are the values at reference_c; the top-level gyro/accel quality is the linear fit's";
  cal.quality["temperature"] = q;

  TemperatureFitResult r{cal, {}};
  const SensorOut& g = out[0];
  const SensorOut& a = out[1];
  r.summary = fmt("  temperature terms: degree %.0f, T_ref %.2f degC, fitted range %.2f", N, t_ref, t_min) +
              fmt(" - %.2f degC, %.0f windows of ~", t_max, double(ws.windows.size())) +
              fmt("%.0f s\n", opt.window_s) +
              fmt("  window residual rms gyro %.3g %.3g %.3g rad/s", g.rms(0), g.rms(1), g.rms(2)) +
              fmt(" (linear %.3g %.3g %.3g)", g.rms_linear(0), g.rms_linear(1), g.rms_linear(2)) +
              fmt(", accel %.3g %.3g %.3g m/s2", a.rms(0), a.rms(1), a.rms(2)) +
              fmt(" (linear %.3g %.3g %.3g)\n", a.rms_linear(0), a.rms_linear(1), a.rms_linear(2));
  if (opt.quadratic) {
    r.summary += fmt("  quadratic scale gyro %.3g %.3g %.3g per rad/s", g.quad(0), g.quad(1), g.quad(2)) +
                 fmt(", accel %.3g %.3g %.3g per m/s2\n", a.quad(0), a.quad(1), a.quad(2));
  }
  if (opt.g_sensitivity) {
    const bool all = g.g_fitted[0] && g.g_fitted[1] && g.g_fitted[2];
    const bool none = !g.g_fitted[0] && !g.g_fitted[1] && !g.g_fitted[2];
    if (all) {
      const Eigen::Matrix3d& G = cal.g_sensitivity;
      r.summary +=
          fmt("  gyro g-sensitivity G fitted (deg/h per m/s2): diag %.3g %.3g", G(0, 0) * kRadSToDegH,
              G(1, 1) * kRadSToDegH) +
          fmt(" %.3g, largest |G_ij| %.3g\n", G(2, 2) * kRadSToDegH, G.cwiseAbs().maxCoeff() * kRadSToDegH);
    } else {
      r.summary +=
          std::string("  warning: gyro g-sensitivity G ") +
          (none ? "not fitted" : "fitted on some rows only") +
          ": the windows' specific forces do not span three directions (add the six-position poses to "
          "the recordings); an unmodelled G shows up as a bias that depends on attitude\n";
    }
  }
  if (ws.skipped > 0) r.summary += fmt("  %.0f windows skipped (non-finite temp)\n", double(ws.skipped));
  return r;
}

}  // namespace imucal::host::calib
