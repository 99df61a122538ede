// `imucal calibrate --method holds`: see hold_fit.hpp.
#include "calib/hold_fit.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "calib/structured_row_fit.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"

namespace imucal::host::calib {
namespace {

using nlohmann::json;

constexpr double kMinSpanPerDegreeK = 5.0;  // as the temperature fit's
constexpr double kRadSToDegH = 180.0 / M_PI * 3600.0;
const char* const kG[3] = {"gx", "gy", "gz"};
const char* const kA[3] = {"ax", "ay", "az"};
const char* const kTG[3] = {"true_gx", "true_gy", "true_gz"};
const char* const kTA[3] = {"true_ax", "true_ay", "true_az"};

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

// One window of a hold: means of the measured values, of the truth and of the temperature.
struct Window {
  Eigen::Vector3d gyro, accel, true_rate, true_force;
  double temp_c = 0.0;
  double samples = 0.0;
};

struct Windows {
  std::vector<Window> list;
  std::size_t holds = 0;
};

bool row_finite(const Recording& r, std::size_t k, bool temp) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(r.col(kG[i])[k]) || !std::isfinite(r.col(kA[i])[k]) ||
        !std::isfinite(r.col(kTG[i])[k]) || !std::isfinite(r.col(kTA[i])[k]))
      return false;
  }
  return !temp || std::isfinite(r.col("temp")[k]);
}

bool same_hold(const Recording& r, std::size_t a, std::size_t k) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(r.col(kTG[i])[k] - r.col(kTG[i])[a]) > kHoldToleranceRadS) return false;
    if (std::abs(r.col(kTA[i])[k] - r.col(kTA[i])[a]) > kHoldToleranceMS2) return false;
  }
  return true;
}

double rate_of(const Recording& r) {
  if (r.has("t") && r.rows() > 1) {
    const auto& t = r.col("t");
    const double span = t.back() - t.front();
    if (span > 0.0) return double(r.rows() - 1) / span;
  }
  const double hz = std::atof(r.metadata_or("rate_hz", "0").c_str());
  return hz > 0.0 ? hz : 0.0;
}

Windows make_windows(const std::vector<Recording>& recs, const HoldFitOptions& opt) {
  Windows out;
  const bool temp = opt.degree > 0;
  for (const Recording& r : recs) {
    const double hz = rate_of(r);
    if (!(hz > 0.0))
      throw InputError(r.source +
                       ": holds: no sample rate (no t column, no rate_hz metadata): give --rate HZ");
    const std::size_t guard = static_cast<std::size_t>(std::llround(opt.guard_s * hz));
    const std::size_t len =
        std::max<std::size_t>(2, static_cast<std::size_t>(std::llround(opt.window_s * hz)));
    const std::size_t n = r.rows();
    std::size_t a = 0;
    while (a < n) {
      if (!row_finite(r, a, temp)) {
        ++a;
        continue;
      }
      std::size_t e = a + 1;
      while (e < n && row_finite(r, e, temp) && same_hold(r, a, e)) ++e;
      // [a, e) is one hold; keep [a + guard, e - guard) in whole windows (a shorter rest is one window
      // when it is at least half a window long)
      if (e - a > 2 * guard) {
        const std::size_t b0 = a + guard, e0 = e - guard;
        std::size_t count = (e0 - b0) / len;
        if (count == 0 && (e0 - b0) * 2 >= len) count = 1;
        if (count > 0) ++out.holds;
        const std::size_t wl = count > 0 ? (e0 - b0) / count : 0;
        for (std::size_t c = 0; c < count; ++c) {
          const std::size_t b = b0 + c * wl, we = b + wl;
          Window w;
          w.gyro = w.accel = w.true_rate = w.true_force = Eigen::Vector3d::Zero();
          for (std::size_t k = b; k < we; ++k) {
            for (int i = 0; i < 3; ++i) {
              w.gyro(i) += r.col(kG[i])[k];
              w.accel(i) += r.col(kA[i])[k];
              w.true_rate(i) += r.col(kTG[i])[k];
              w.true_force(i) += r.col(kTA[i])[k];
            }
            if (temp) w.temp_c += r.col("temp")[k];
          }
          const double m = double(we - b);
          w.gyro /= m;
          w.accel /= m;
          w.true_rate /= m;
          w.true_force /= m;
          w.temp_c /= m;
          w.samples = m;
          out.list.push_back(w);
        }
      }
      a = e;
    }
  }
  return out;
}

// Every axis of the windows' true specific force both above +g/2 and below -g/2 (poses up and down).
bool up_and_down(const Windows& ws) {
  for (int i = 0; i < 3; ++i) {
    bool up = false, down = false;
    for (const Window& w : ws.list) {
      up = up || w.true_force(i) > 0.5 * 9.80665;
      down = down || w.true_force(i) < -0.5 * 9.80665;
    }
    if (!up || !down) return false;
  }
  return true;
}

}  // namespace

HoldFitResult fit_on_holds(const std::vector<Recording>& recs, const HoldFitOptions& opt) {
  std::string files;
  for (const auto& r : recs) files += (files.empty() ? "" : ", ") + r.source;
  const int N = opt.degree;
  if (N < 0 || N > static_cast<int>(kMaxTempDegree))
    throw InputError("calibrate: --temp-degree must be 0 (none) to 3, got " + std::to_string(N));
  if (recs.empty()) throw InputError("calibrate: holds: no recording");
  for (const Recording& r : recs) {
    for (int i = 0; i < 3; ++i) {
      for (const char* c : {kG[i], kA[i], kTG[i], kTA[i]}) {
        if (!r.has(c))
          throw InputError(
              r.source + ": --method holds needs column '" + c +
              "' (truth: `imucal truth` from the test protocol, `imucal align` from a reference, or "
              "a simulated recording)");
      }
    }
    if (N > 0 && !r.has("temp"))
      throw InputError(r.source + ": --method holds --temp-degree " + std::to_string(N) +
                       " needs a temp column (deg C); give --temp-degree 0 for no temperature terms");
  }
  if (opt.accel_from && opt.accel_from->temperature.degree != 0)
    throw InputError(
        "calibrate: --accel-from: that calibration has temperature terms, which cannot be merged with these "
        "(their T_ref and range differ); give one without (e.g. a six-position test at one temperature)");

  const Windows ws = make_windows(recs, opt);
  if (ws.list.size() < 8)
    throw InputError(
        files + fmt(": --method holds: %.0f window", double(ws.list.size())) +
        " of holds found (truth constant within 1e-3 rad/s and 0.02 m/s^2 for >= half a window "
        "beyond the guards); record rate holds (a step protocol) and give it truth with `imucal truth`");
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
  for (const Window& w : ws.list) {
    t_min = std::min(t_min, w.temp_c);
    t_max = std::max(t_max, w.temp_c);
  }
  const double need = kMinSpanPerDegreeK * N;
  if (N > 0 && !(t_max - t_min >= need)) {
    throw InputError(files +
                     fmt(": --temp-degree %.0f: the holds span %.2f K (%.2f", N, t_max - t_min, t_min) +
                     fmt(" to %.2f degC); degree %.0f needs >= ", t_max, N) + fmt("%.0f K", need) +
                     ": record over a wider temperature range or lower --temp-degree");
  }
  const double t_ref = N == 0 ? 0.0 : (opt.t_ref_c ? *opt.t_ref_c : 0.5 * (t_min + t_max));
  if (!std::isfinite(t_ref) || t_ref < -100.0 || t_ref > 200.0)
    throw InputError("calibrate: --temp-ref must be within [-100, 200] degC");
  const double h = N == 0 ? 1.0 : std::max({std::abs(t_min - t_ref), std::abs(t_max - t_ref), 1.0});

  Calibration cal;
  cal.sensor_id = recs.front().metadata_or("sensor_id", "unknown");
  cal.rate_hz = rate_of(recs.front());
  TemperatureTerms<double>& tt = cal.temperature;
  tt.degree = static_cast<std::uint32_t>(N);
  if (N > 0) {
    tt.t_ref = t_ref;
    tt.t_min = t_min;
    tt.t_max = t_max;
  }
  json quality;
  quality["method"] = "holds";
  quality["windows"] = ws.list.size();
  quality["holds"] = ws.holds;
  quality["window_s"] = opt.window_s;
  quality["guard_s"] = opt.guard_s;
  std::string summary = fmt("  holds: %.0f windows of ~%.0f s from %.0f holds", double(ws.list.size()),
                            opt.window_s, double(ws.holds));
  summary += N > 0 ? fmt(", temperature degree %.0f, T_ref %.2f degC, range %.2f", N, t_ref, t_min) +
                         fmt(" - %.2f degC\n", t_max)
                   : std::string(", no temperature terms\n");
  const char* axis = "xyz";
  for (int s = 0; s < 2; ++s) {
    const bool gyro = s == 0;
    if (!gyro && opt.accel_from) {
      cal.accel = opt.accel_from->accel;
      quality["accel"] = {{"from", "--accel-from"}};
      summary += "  accel: taken from --accel-from\n";
      if (opt.accel_from->has_g_sensitivity) {
        summary +=
            "  note: the --accel-from calibration also has a gyro g-sensitivity G, which is not taken (only "
            "its accelerometer part is): G is fitted here when the holds observe it (a six-position "
            "recording with truth among them)\n";
      }
      if (up_and_down(ws)) {
        summary +=
            "  note: these holds have every axis both up and down (e.g. a six-position recording among "
            "them), "
            "which observes the accelerometer: without --accel-from it is fitted here, with its temperature "
            "terms\n";
      }
      continue;
    }
    SensorCal& sc = gyro ? cal.gyro : cal.accel;
    json qs;
    Eigen::Vector3d rms, quad;
    Eigen::Matrix3d g_sigma = Eigen::Matrix3d::Zero();
    std::vector<std::string> not_fitted;
    for (int i = 0; i < 3; ++i) {
      std::vector<RowObs> obs;
      for (const Window& w : ws.list) {
        RowObs o;
        o.x = gyro ? w.true_rate : w.true_force;
        o.f = w.true_force;
        o.y = gyro ? w.gyro(i) : w.accel(i);
        o.u = (w.temp_c - t_ref) / h;
        o.w = w.samples;
        o.temp_c = w.temp_c;
        obs.push_back(o);
      }
      RowLayout L;
      L.N = N;
      L.quadratic = N > 0 && distinct_levels(obs, i) >= 3;
      L.g_sens = gyro && g_observable(obs);
      const std::string row = std::string(gyro ? "gyro" : "accel") + " " + axis[i] + " row";
      if (N > 0 && !L.quadratic) not_fitted.push_back(std::string("q_") + axis[i]);
      if (gyro && !L.g_sens) not_fitted.push_back(std::string("G_") + axis[i]);
      RowFit f;
      if (!fit_row(obs, L, f)) {
        throw InputError(
            files + ": --method holds: the " + row + "'s " + std::to_string(L.size()) +
            " parameters are not observable from its " + std::to_string(obs.size()) + " windows" +
            (gyro ? std::string(
                        ": record rate holds about every axis (each axis up in turn), at several rates")
                  : std::string(": bias and scale need each axis both up and down: add a six-position "
                                "recording with truth (`imucal truth` from its protocol) to the -i files, or "
                                "give the accelerometer part with --accel-from CAL.json")) +
            (N > 0 ? fmt(", over >= %.0f K of temperature", need) : std::string()));
      }
      // q and the scale tempcos confounded (levels swept in step with a monotonic temperature drift:
      // s u ~ a s + b s^2): dropping either term leaves the other absorbing it (measured: worse than the
      // linear fit on unseen tests), so the fit is refused
      double worst = L.quadratic ? f.inflation_q : 0.0;
      for (double v : f.inflation_kappa) worst = std::max(worst, v);
      if (worst > kMaxInflation) {
        throw InputError(
            files + ": --method holds: the " + row +
            "'s scale tempco and quadratic scale are not separable on these holds (variance inflation " +
            fmt("%.3g", worst) +
            "): the rate levels were swept in step with the temperature; sweep them both ways "
            "(-K..+K..-K) or in a shuffled order, or hold the temperature; --temp-degree 0 fits "
            "without temperature terms");
      }
      store_row(f, gyro, i, h, L.g_sens, cal);
      g_sigma.row(i) = f.g_sigma.transpose();
      rms(i) = f.rms;
      quad(i) = f.q;
    }
    if (std::abs(sc.matrix.determinant()) < 1e-9)
      throw InputError(files + ": --method holds: the fitted M is singular");
    const std::string u = gyro ? "rad_s" : "m_s2";
    qs["residual_rms_" + u] = vector3_json(rms);
    qs["scale_quadratic_per_" + u] = vector3_json(quad);
    qs["not_fitted"] = not_fitted;
    if (gyro && cal.has_g_sensitivity) {
      qs["g_sensitivity_sigma"] = matrix3_json(g_sigma);
      qs["g_sensitivity_units"] = "rad/s per m/s2";
      qs["g_sensitivity_sigma_from"] =
          "the windows' residual scatter, windows independent (optimistic when the bias drifts)";
    }
    quality[gyro ? "gyro" : "accel"] = qs;
    const double k = gyro ? kRadSToDegH : 1e6 / 9.80665;
    summary += fmt(gyro ? "  gyro window residual rms %.3g %.3g %.3g deg/h"
                        : "  accel window residual rms %.3g %.3g %.3g ug",
                   rms(0) * k, rms(1) * k, rms(2) * k) +
               fmt(gyro ? ", quadratic scale %.3g %.3g %.3g per rad/s\n"
                        : ", quadratic scale %.3g %.3g %.3g per m/s2\n",
                   quad(0), quad(1), quad(2));
    if (gyro && cal.has_g_sensitivity) {
      const Eigen::Matrix3d& G = cal.g_sensitivity;
      const double u = kRadSToDegH * 9.80665;  // rad/s per m/s^2 -> deg/h per g
      summary += fmt("  gyro g-sensitivity G fitted (deg/h per g): diag %.3g %.3g %.3g", G(0, 0) * u,
                     G(1, 1) * u, G(2, 2) * u) +
                 fmt(" (1-sigma %.2g %.2g %.2g)", g_sigma(0, 0) * u, g_sigma(1, 1) * u, g_sigma(2, 2) * u) +
                 fmt(", largest off-diagonal |G_ij| %.3g\n",
                     (G - Eigen::Matrix3d(G.diagonal().asDiagonal())).cwiseAbs().maxCoeff() * u);
    }
    if (!not_fitted.empty()) {
      std::string list;
      for (const auto& p : not_fitted) list += (list.empty() ? "" : ", ") + p;
      summary +=
          std::string("  warning: ") + (gyro ? "gyro" : "accel") +
          " terms not observable from these holds, left at 0: " + list +
          (gyro ? " (q needs three or more rate levels per axis and --temp-degree >= 1; G needs poses with "
                  "each axis up and down: add a six-position recording with truth to the -i files, `imucal "
                  "truth` from its protocol; unfitted, it shows up as a bias that depends on attitude)\n"
                : " (q needs three levels per axis: up, down and level)\n");
    }
  }
  quality["residual_over"] = "every window's mean, sample-weighted";
  cal.quality = quality;
  return {cal, summary};
}

}  // namespace imucal::host::calib
