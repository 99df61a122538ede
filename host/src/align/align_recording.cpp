#include "align/align_recording.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <limits>

#include "align/frame_rotation.hpp"
#include "align/gaussian_smooth.hpp"
#include "align/reference_signal.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"
#include "model/earth.hpp"

namespace imucal::host::align {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

double median_step(const std::vector<double>& t) {
  std::vector<double> d;
  for (std::size_t k = 1; k < t.size(); ++k) d.push_back(t[k] - t[k - 1]);
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

double std_dev(const std::vector<double>& x) {
  double m = 0.0, s = 0.0;
  for (double v : x) m += v;
  m /= double(x.size());
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / double(x.size()));
}

double metadata_number(const Recording& r, const std::string& key) {
  const std::string s = r.metadata_or(key, "");
  if (s.empty()) return kNaN;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() ? v : kNaN;
}

}  // namespace

AlignResult align_recording(const Recording& imu, const ReferenceSeries& ref, const AlignOptions& opt_in) {
  AlignResult out;
  imu.require({kTimeColumn, kGyroColumns[0], kGyroColumns[1], kGyroColumns[2]});
  for (const char* c : kTruthColumns) {
    if (imu.has(c) && !opt_in.replace) {
      throw InputError(imu.source +
                       ": already has truth columns (true_gx..true_az): pass --replace to overwrite them");
    }
  }
  if (imu.metadata_or("gyro_units", "rad/s") == "counts") {
    throw InputError(
        imu.source +
        ": gyro held in counts; the alignment compares rates in rad/s: give --gyro-counts-per-deg-s N");
  }
  const std::size_t n = imu.rows();
  const std::vector<double>& tabs = imu.col(kTimeColumn);
  const long double t0 = tabs.front();
  std::vector<double> t(n);
  Eigen::Matrix3Xd w(3, n);
  std::vector<double> wn(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = static_cast<double>(static_cast<long double>(tabs[i]) - t0);
    for (int c = 0; c < 3; ++c) w(c, i) = imu.col(kGyroColumns[c])[i];
    if (!w.col(i).allFinite()) {
      throw InputError(where(imu.source, imu.line_of(i)) +
                       "gyro not finite: the alignment needs every sample");
    }
    wn[i] = w.col(i).norm();
  }
  out.imu_period_s = median_step(t);
  out.reference_period_s = ref.median_step();
  const ReferenceSignal sig(ref);
  // The fit's signals: both smoothed alike (gaussian_smooth.hpp), their one-sided ends left out.
  out.smooth_s = opt_in.smooth_s.value_or(std::max(out.imu_period_s, out.reference_period_s));
  ReferenceSeries ref_s = ref;
  Eigen::Matrix3Xd w_s = w;
  if (out.smooth_s > 0.0) {
    for (auto& ch : ref_s.sig) ch = gaussian_smooth(ref.t_rel, ch, out.smooth_s);
    for (int c = 0; c < 3; ++c) {
      std::vector<double> x(n);
      for (std::size_t i = 0; i < n; ++i) x[i] = w(c, i);
      x = gaussian_smooth(t, x, out.smooth_s);
      for (std::size_t i = 0; i < n; ++i) w_s(c, i) = x[i];
    }
  }
  const ReferenceSignal sig_s(ref_s, 3.0 * out.smooth_s);
  const std::vector<double> rn = sig_s.sample_norms();
  for (std::size_t i = 0; i < n; ++i) wn[i] = w_s.col(i).norm();
  out.motion_rad_s = std_dev(rn);
  if (out.motion_rad_s < opt_in.min_motion) {
    throw InputError(
        ref.source + ": too little motion to align: the reference's rate norm varies by " +
        fmt("%.3g", out.motion_rad_s) + " rad/s (std), below " + fmt("%.3g", opt_in.min_motion) +
        " rad/s (--min-motion); record the reference and the IMU through a stretch of turns or shakes");
  }
  const long double rel = ref.t0 - t0;  // offset = lag + rel at skew 0
  CoarseOptions co = opt_in.coarse;
  if (opt_in.max_offset) {
    co.max_lag = *opt_in.max_offset;
    co.lag_centre = static_cast<double>(static_cast<long double>(opt_in.offset_guess.value_or(0.0)) - rel);
  }
  out.coarse = coarse_offset(t, wn, ref.t_rel, rn, co);
  out.coarse_offset_s = static_cast<double>(out.coarse.lag + rel);
  if (out.coarse.ambiguity > opt_in.max_ambiguity) {
    throw InputError(
        ref.source + ": ambiguous correlation of the rate norms: a second peak at offset " +
        fmt("%.6f", static_cast<double>(out.coarse.second_lag + rel)) + " s is " +
        fmt("%.0f", 100.0 * out.coarse.ambiguity) + " % of the peak at " +
        fmt("%.6f", static_cast<double>(out.coarse.lag_coarse + rel)) +
        " s; record less periodic motion, or narrow the search with --offset-guess S --max-offset S");
  }
  const SkewStart s0 = chunk_skew(t, wn, ref.t_rel, rn, out.coarse, opt_in.chunk_s, 300e-6);
  out.skew_start_ppm = s0.skew * 1e6;
  out.skew_chunks = s0.chunks;
  FitOptions fo = opt_in.fit;
  fo.edge_s = 3.0 * out.smooth_s;
  out.fit = fit_clock(t, w_s, sig_s, s0.lag_at_half, s0.skew, fo);
  const ClockFit& f = out.fit;
  // offset = tau0 + c - (1 + s)(t0 + t_mid); offset_mid = tau0 + c - t0 - t_mid.
  const long double tm = t0 + f.t_mid;
  out.t_mid_s = tm;
  out.offset_s = ref.t0 + f.c - (1.0L + f.skew) * tm;
  out.offset_mid_s = ref.t0 + f.c - tm;
  out.offset_mid_sigma_s = f.sigma_c;
  const double tmd = static_cast<double>(tm);
  out.offset_sigma_s = std::sqrt(
      std::max(0.0, f.sigma_c * f.sigma_c + tmd * tmd * f.sigma_skew * f.sigma_skew - 2.0 * tmd * f.cov_cs));
  out.skew_ppm = f.skew * 1e6;
  out.skew_sigma_ppm = f.sigma_skew * 1e6;
  if (f.sigma_c > opt_in.max_sigma_periods * out.imu_period_s) {
    throw InputError(ref.source + ": too little motion to align: the offset's 1-sigma " +
                     fmt("%.3g", f.sigma_c * 1e3) + " ms exceeds " + fmt("%.3g", opt_in.max_sigma_periods) +
                     " IMU sample periods (" + fmt("%.3g", out.imu_period_s * 1e3) +
                     " ms); record more rotation shared by both");
  }

  // The frame: the best rotation from the reference frame to the IMU's over the used samples.
  std::vector<Eigen::Vector3d> vs, ws;
  std::size_t hint = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (f.state[i] != SampleState::kUsed) continue;
    Eigen::Vector3d v, dv;
    sig.eval(f.tau(t[i]), hint, v, dv);
    vs.push_back(v);
    ws.push_back(w.col(i));
  }
  if (ref.kind == ReferenceKind::kAngle) {
    const Eigen::Vector3d a = f.A.col(0).normalized();
    out.rotation_deg = std::acos(std::clamp(a.dot(ref.axis), -1.0, 1.0)) / kDegToRad;
    if (out.rotation_deg > opt_in.max_frame_deg) {
      throw InputError(ref.source + ": the IMU turns about a body axis " + fmt("%.1f", out.rotation_deg) +
                       " deg away from --axis (fitted direction " + fmt("%.3f", a(0)) + ", " +
                       fmt("%.3f", a(1)) + ", " + fmt("%.3f", a(2)) + "): give the table's axis");
    }
  } else {
    const Eigen::Matrix3d R = kabsch_rotation(vs, ws);
    out.rotation_deg = rotation_angle_deg(R);
    if (opt_in.frame == "fit") {
      out.rotation = R;
    } else if (out.rotation_deg > opt_in.max_frame_deg) {
      throw InputError(
          ref.source + ": the reference's frame is " + fmt("%.1f", out.rotation_deg) +
          " deg from the IMU's (best rotation of the rate vectors): pass --frame fit to rotate the "
          "reference into the IMU frame");
    }
  }

  // Truth columns.
  double lat = opt_in.latitude_deg.value_or(metadata_number(imu, "latitude_deg"));
  const bool attitude = ref.kind != ReferenceKind::kRate;
  if (attitude && !std::isfinite(lat)) {
    throw InputError(imu.source + ": the attitude-derived truth needs the latitude: pass --latitude DEG");
  }
  if (!std::isfinite(lat)) lat = 0.0;
  double g = metadata_number(imu, "gravity_m_s2");
  if (!std::isfinite(g)) g = normal_gravity(lat);
  const Eigen::Vector3d w_ie_n =
      kEarthRateRadPerS * Eigen::Vector3d(0.0, std::cos(lat * kDegToRad), std::sin(lat * kDegToRad));
  const Eigen::Vector3d g_n(0.0, 0.0, g);
  std::optional<CubicSpline> accel, angle;
  if (!ref.accel.empty()) accel.emplace(ref.t_rel, ref.accel);
  if (ref.kind == ReferenceKind::kAngle) angle.emplace(ref.t_rel, ref.sig);
  const Eigen::Quaterniond q_up = Eigen::Quaterniond::FromTwoVectors(ref.axis, Eigen::Vector3d::UnitZ());
  const double h0 = opt_in.heading0_deg * kDegToRad;

  Recording rec = imu;
  std::vector<std::vector<double>> truth(6, std::vector<double>(n, kNaN));
  std::vector<double> heading(n, kNaN), resid(n, kNaN);
  std::vector<std::string> state(n);
  hint = 0;
  std::size_t ahint = 0;
  for (std::size_t i = 0; i < n; ++i) {
    resid[i] = f.residual[i];
    if (f.state[i] == SampleState::kUncovered) {
      state[i] = "uncovered";
      ++out.rows_uncovered;
      continue;
    }
    if (f.state[i] == SampleState::kMasked) {
      state[i] = "masked";
      ++out.rows_masked;
      continue;
    }
    state[i] = "used";
    ++out.rows_truth;
    const double tau = f.tau(t[i]);
    Eigen::Vector3d v, dv, tg, ta(kNaN, kNaN, kNaN);
    sig.eval(tau, hint, v, dv);
    if (ref.kind == ReferenceKind::kRate) {
      tg = out.rotation * v;
      if (accel) {
        ahint = accel->interval(tau, ahint);
        ta = out.rotation * Eigen::Vector3d(accel->value(0, tau, ahint), accel->value(1, tau, ahint),
                                            accel->value(2, tau, ahint));
      }
    } else if (ref.kind == ReferenceKind::kQuaternion) {
      const std::vector<double>& x = sig.times();
      const std::size_t k = std::min(ref.q_nb.size() - 2,
                                     std::size_t(std::upper_bound(x.begin(), x.end(), tau) - x.begin()) - 1);
      const double u = (tau - x[k]) / (x[k + 1] - x[k]);
      const Eigen::Quaterniond q = ref.q_nb[k].slerp(u, ref.q_nb[k + 1]);
      tg = out.rotation * (v + q.conjugate() * w_ie_n);
      ta = out.rotation * (q.conjugate() * g_n);
    } else {
      ahint = angle->interval(tau, ahint);
      const double th = angle->value(0, tau, ahint);
      const Eigen::Quaterniond q = Eigen::AngleAxisd(h0 + th, Eigen::Vector3d::UnitZ()) * q_up;
      tg = ref.axis * v(0) + q.conjugate() * w_ie_n;
      ta = q.conjugate() * g_n;
      heading[i] = h0 + th;
    }
    for (int c = 0; c < 3; ++c) {
      truth[c][i] = tg(c);
      truth[3 + c][i] = ta(c);
    }
  }
  for (int c = 0; c < 6; ++c) {
    rec.column_order.erase(std::remove(rec.column_order.begin(), rec.column_order.end(), kTruthColumns[c]),
                           rec.column_order.end());
    rec.set_numeric(kTruthColumns[c], truth[c]);
  }
  // A true_heading the input had (replaced truth) is not the reference's: dropped unless rewritten.
  rec.column_order.erase(std::remove(rec.column_order.begin(), rec.column_order.end(), kTrueHeadingColumn),
                         rec.column_order.end());
  rec.numeric.erase(kTrueHeadingColumn);
  if (ref.kind == ReferenceKind::kAngle) rec.set_numeric(kTrueHeadingColumn, heading);
  for (const char* c : {"align_residual", "align_state"}) {
    rec.column_order.erase(std::remove(rec.column_order.begin(), rec.column_order.end(), c),
                           rec.column_order.end());
    rec.numeric.erase(c);
    rec.text.erase(c);
  }
  rec.set_numeric("align_residual", resid);
  rec.column_order.push_back("align_state");
  rec.text["align_state"] = state;
  rec.metadata["truth_source"] = std::string("align ") + ref.source;
  out.recording = std::move(rec);
  return out;
}

}  // namespace imucal::host::align
