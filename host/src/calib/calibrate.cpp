#include "calib/calibrate.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "calib/classical.hpp"
#include "calib/correlated_noise.hpp"
#include "calib/random_walk_noise.hpp"
#include "calib/resolution.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"
#include "noise/flicker_band_kernel.hpp"

namespace imucal::host::calib {
namespace {

// The longest flicker band's end accepted, s: 30 years (the band kernel's tau_max^2 overflows near
// 1e154 s, which would leave white noise alone in the sigmas).
constexpr double kMaxFlickerTauMaxS = 1e9;

using nlohmann::json;

// The output axes where `pick(i)` holds, as CAL.json names them (["y", "z"]) and as a note lists
// them ("y, z").
struct AxisList {
  json names = json::array();
  std::string text;
};
template <typename Pick>
AxisList axes_where(Pick pick) {
  AxisList a;
  for (int i = 0; i < 3; ++i) {
    if (!pick(i)) continue;
    a.names.push_back(std::string(1, "xyz"[i]));
    a.text += std::string(a.text.empty() ? "" : ", ") + "xyz"[i];
  }
  return a;
}

std::string file_list(const std::vector<Recording>& recs) {
  std::string s;
  for (const auto& r : recs) s += (s.empty() ? "" : ", ") + r.source;
  return s;
}

// Rows of the linear model for one sensor (linear_fit.hpp) from the poses.
// flicker_tau_max_s > 0: the band's end (flicker_band_kernel.hpp); the excess c, measured at the
// blocks' length block_s, is then lifted to the band's floor (c / its Allan ratio at block_s).
// floor(i) > 0 (with the band's end): that axis' floor and its 1-sigma instead (CalibrateOptions).
// at_bound(i): that axis' c is its 1-sigma bound (correlated_noise.hpp); with the band's end the
// measured c (0) goes in instead, since the band's level error (c_sigma) pays for it already.
// Per axis the quantisation step (calib/resolution.hpp), the largest over the recordings.
std::array<double, 3> value_steps(const std::vector<Recording>& recs, bool gyro) {
  std::array<double, 3> step{};
  for (const auto& r : recs)
    for (std::size_t i = 0; i < 3; ++i)
      step[i] = std::max(step[i], data_resolution(r.col(gyro ? kGyroColumns[i] : kAccelColumns[i])));
  return step;
}

SensorRows sensor_rows(const std::vector<Pose>& poses, bool gyro, double flicker_tau_max_s, double block_s,
                       const Eigen::Vector3d& floor, const Eigen::Vector3d& floor_sigma,
                       const std::array<bool, 3>& at_bound) {
  const double lift = flicker_tau_max_s > 0.0 && block_s > 0.0
                          ? 1.0 / noise::flicker_band_allan_ratio(block_s, flicker_tau_max_s)
                          : 1.0;
  SensorRows rows;
  for (const auto& p : poses) {
    if (!gyro && !p.accel_usable) continue;
    for (int i = 0; i < 3; ++i) {
      if (gyro && !p.gyro_row_usable[i]) continue;
      FitRow r;
      r.x = gyro ? p.gyro_truth : p.accel_truth;
      r.y = gyro ? p.gyro_mean(i) : p.accel_mean(i);
      r.var = gyro ? p.gyro_var(i) : p.accel_var(i);
      r.n = double(p.samples);
      r.excess = gyro ? p.gyro_excess(i) : p.accel_excess(i);
      r.file_share = p.file_share;
      r.pose = p.index;
      r.walk_kernel = p.walk_kernel;
      r.walk2 = gyro ? p.gyro_walk2(i) : p.accel_walk2(i);
      for (const auto& w : p.windows) r.windows.push_back({w.file, w.t_start, w.t_end, w.samples});
      r.flicker_c = (gyro ? p.gyro_flicker_c(i) : p.accel_flicker_c(i)) * lift;
      if (flicker_tau_max_s > 0.0 && at_bound[std::size_t(i)]) r.flicker_c = 0.0;
      r.flicker_tau_max = flicker_tau_max_s;
      r.flicker_c_sigma = (gyro ? p.gyro_flicker_c_sigma(i) : p.accel_flicker_c_sigma(i)) * lift;
      if (flicker_tau_max_s > 0.0 && floor(i) > 0.0) {
        r.flicker_c = floor(i);
        r.flicker_c_sigma = floor_sigma(i);
      }
      rows[i].push_back(r);
    }
  }
  return rows;
}

SensorEstimate lsq_fit(const SensorRows& rows, const std::vector<Pose>& poses, bool gyro,
                       const std::string& files) {
  try {
    return fit_rows(rows);
  } catch (const std::invalid_argument& e) {
    std::vector<SegmentLabel> wanted = gyro ? all_rate_labels() : all_static_labels();
    const std::string missing = missing_labels(poses, wanted);
    throw InputError(files + ": lsq: the " + (gyro ? "gyro" : "accel") + " is not observable (" + e.what() +
                     ")" + (missing.empty() ? std::string() : ": " + missing));
  }
}

json sensor_quality(const SensorEstimate& est, const FitQuality& q, const std::string& units,
                    double excess_tau_s, const Eigen::Vector3d& excess, const Eigen::Vector3d& excess_sigma,
                    const Eigen::Vector3d& walk, double flicker_tau_max_s, const Eigen::Vector3d& floor,
                    const Eigen::Vector3d& floor_sigma) {
  json j;
  j["residual_rms"] = vector3_json(q.residual_rms);
  j["residual_rms_units"] = units;
  j["residual_over"] = "every pose's mean (static and rate), sample-weighted";
  j["birge_ratio"] = vector3_json(q.birge_ratio);
  j["birge_ratio_note"] =
      "sqrt(chi2/dof) of the pose residuals: ~1 white noise; >1 unmodelled or correlated "
      "errors, the sigmas are then optimistic by about this factor";
  const auto or_null = [](const Eigen::Vector3d& v) {
    json a = json::array();
    for (int i = 0; i < 3; ++i) a.push_back(std::isfinite(v(i)) ? json(v(i)) : json(nullptr));
    return a;
  };
  j["misfit_ratio"] = or_null(q.misfit_ratio);
  j["misfit_p"] = or_null(q.misfit_p);
  j["misfit_poses"] = {q.misfit_poses[0], q.misfit_poses[1], q.misfit_poses[2]};
  j["misfit_note"] =
      "whether the poses fit y = M x + b at all, whatever the method: the generalised least squares fit "
      "of the poses with a noise estimate (misfit_poses of them), each weighted by its mean's variance "
      "(within-pose variance / samples + correlated_excess + a given random walk; not the band floors "
      "of --noise-from), sqrt(chi2 / (misfit_poses - 4)) and its chi-square p-value; ~1 when it fits; "
      "null: not tested (<= 4 poses or a rank below 4). Ratio > 4 with p < 0.001 warns (quality.notes "
      "'pose misfit'): a systematic error (poses off level, wrong truth input, nonlinearity, "
      "temperature) that no sigma covers";
  j["condition_number"] = std::isfinite(q.condition) ? json(q.condition) : json(nullptr);
  j["condition_of"] = "W^1/2 [x, 1] per output row (largest), x in " + units;
  j["sigma"] = {{"bias", vector3_json(est.bias_sigma)},
                {"bias_units", units},
                {"matrix", matrix3_json(est.matrix_sigma)},
                {"matrix_units", "1 (dimensionless)"},
                {"from",
                 "white + correlated noise (flicker, drift): each pose mean's variance = within-pose sample "
                 "variance / samples + correlated_excess, propagated; scale and cross-axis terms: the "
                 "flicker of the pose means' differences from where their segments lie "
                 "(calib/flicker_kernel.hpp); 0 = not estimated"}};
  if (flicker_tau_max_s > 0.0) {
    j["sigma"]["from"] =
        "white + flicker with its band ending at flicker_tau_max_s (given: --gyro-flicker-tau-max / "
        "--accel-flicker-tau-max): every term, the bias included, from where the poses' segments lie "
        "(noise/flicker_band_kernel.hpp), the pose means' excess as that flicker, its level lifted from "
        "the blocks' length to the band's floor, and the level's own error paid for "
        "(correlated_excess.variance_sigma; calib/linear_fit.hpp); 0 = not estimated";
    j["sigma"]["flicker_tau_max_s"] = flicker_tau_max_s;
    if (floor.maxCoeff() > 0.0) {
      j["sigma"]["flicker_floor"] = vector3_json(floor);
      j["sigma"]["flicker_floor_sigma"] = vector3_json(floor_sigma);
      j["sigma"]["flicker_floor_from"] =
          "a long static run's B (--noise-from: (2 ln2 / pi) B^2 and its 1-sigma, units^2), on the axes > 0; "
          "the others from the static segments";
    }
  }
  j["sigma_white"] = {{"bias", vector3_json(est.bias_sigma_white)},
                      {"bias_units", units},
                      {"matrix", matrix3_json(est.matrix_sigma_white)},
                      {"matrix_units", "1 (dimensionless)"},
                      {"from",
                       "white noise only: within-pose sample variance / samples, propagated (too small "
                       "when the noise has flicker or drift); 0 = not estimated"}};
  j["correlated_excess"] = {{"variance", vector3_json(excess)},
                            {"variance_sigma", vector3_json(excess_sigma)},
                            {"variance_units", "(" + units + ")^2"},
                            {"block_s", excess_tau_s},
                            {"from",
                             "static segments in 4 blocks: Allan variance of the block means minus its white "
                             "part (calib/correlated_noise.hpp), added to every pose mean's variance; "
                             "variance_sigma: its standard error over the segments (0: fewer than 2); "
                             "where the mean came out <= 0, variance is variance_sigma (its 1-sigma upper "
                             "bound; at_bound_axes)"}};
  if (!walk.isZero(0.0)) {
    j["rate_random_walk"] = {{"k", vector3_json(walk)},
                             {"k_units", units + "/sqrt(s)"},
                             {"from",
                              "given (--gyro-rate-random-walk / --accel-rate-random-walk, a long static "
                              "run's Allan K): the bias's walk from "
                              "each recording's start, its covariance across the poses added to sigma "
                              "(calib/random_walk_noise.hpp)"}};
  }
  return j;
}

// A pose's mean minus the fitted model, y - (M x + b), per axis in the sensor's units (null for a
// row the fit did not use), and for a static pose the gravity magnitude residual
// |M_a^-1 (y_a - b_a)| - |f_true| (m/s^2): what the report plots per pose.
void add_pose_residuals(json& pose, const Pose& p, const SensorEstimate& gyro, const SensorEstimate& accel) {
  const Eigen::Vector3d g = p.gyro_mean - (gyro.matrix * p.gyro_truth + gyro.bias);
  const Eigen::Vector3d a = p.accel_mean - (accel.matrix * p.accel_truth + accel.bias);
  json gr = json::array(), ar = json::array();
  for (int i = 0; i < 3; ++i) {
    gr.push_back(p.gyro_row_usable[i] ? json(g(i)) : json(nullptr));
    ar.push_back(p.accel_usable ? json(a(i)) : json(nullptr));
  }
  pose["gyro_residual"] = gr;
  pose["accel_residual"] = ar;
  if (p.accel_usable && p.label.motion == Motion::kStatic) {
    const Eigen::Vector3d f = accel.matrix.inverse() * (p.accel_mean - accel.bias);
    pose["gravity_residual_m_s2"] = f.norm() - p.accel_truth.norm();
  }
}

// Refuses a flicker band's end (s; 0 = none) the band kernel cannot stand on: beyond
// kMaxFlickerTauMaxS, with fewer than 2 static segments (c's own error comes from their scatter),
// or shorter than the blocks c is measured on (c would be mostly white noise there and the sigmas
// too small). flag names it in the message.
void check_flicker_band(const std::string& files, const char* flag, double tau, double block_s,
                        std::size_t segments) {
  if (!(tau > 0.0)) return;
  char msg[320];
  if (tau > kMaxFlickerTauMaxS) {
    std::snprintf(msg, sizeof msg,
                  ": %s %.4g s is beyond %.0e s (30 years); give where the flicker band ends, or leave it "
                  "out (0) for the rule that does not use it",
                  flag, tau, kMaxFlickerTauMaxS);
  } else if (segments < 2) {
    std::snprintf(msg, sizeof msg,
                  ": %s needs 2 or more static segments of 40 samples or more (the flicker level's own "
                  "error comes from their scatter)",
                  flag);
  } else if (tau < block_s) {
    std::snprintf(msg, sizeof msg,
                  ": %s %.4g s is shorter than the blocks (%.3g s) the flicker level is measured on; give "
                  "imucal allan's flicker_band.end_s of a long static run, where its Allan deviation "
                  "has fallen to 0.81 of its floor (when unsure, the longer value)",
                  flag, tau, block_s);
  } else {
    return;
  }
  throw InputError(files + msg);
}

double sample_rate(const Recording& r) {
  const auto& t = r.col("t");
  if (t.size() < 2 || !(t.back() > t.front())) return 0.0;
  return double(t.size() - 1) / (t.back() - t.front());
}

}  // namespace

Method parse_method(const std::string& name) {
  if (name == "six-position") return Method::kSixPosition;
  if (name == "rate-test") return Method::kRateTest;
  if (name == "lsq") return Method::kLsq;
  throw InputError("unknown calibration method '" + name + "' (expected six-position, rate-test or lsq)");
}

std::string method_name(Method m) {
  switch (m) {
    case Method::kSixPosition: return "six-position";
    case Method::kRateTest: return "rate-test";
    case Method::kLsq: return "lsq";
  }
  return "?";
}

SegmentSource parse_segment_source(const std::string& name) {
  if (name == "auto") return SegmentSource::kAuto;
  if (name == "label") return SegmentSource::kLabel;
  throw InputError("unknown segment source '" + name + "' (expected auto or label)");
}

CalibrationResult calibrate_detailed(const std::vector<Recording>& recs, const CalibrateOptions& opt) {
  if (recs.empty()) throw InputError("calibrate: no recordings");
  if (!(opt.rate_ref_rad_s > 0.0)) throw InputError("calibrate: the rate reference must be positive");
  if (!(opt.rate_tolerance > 0.0 && opt.rate_tolerance < 1.0))
    throw InputError("calibrate: the rate tolerance must be a fraction in (0, 1)");
  const std::string files = file_list(recs);
  CalibrationResult res;
  res.site = resolve_site(opt.latitude_deg, opt.gravity_m_s2, recs);

  DetectOptions det;
  det.window_s = opt.window_s;
  det.rate_ref = opt.rate_ref_rad_s;
  det.gravity = res.site.gravity;
  json detection = json::array();
  for (std::size_t f = 0; f < recs.size(); ++f) {
    std::string used;
    DetectReport rep;
    auto segs = find_segments(recs[f], f, opt.segments, det, &used, &rep);
    json d = {{"file", recs[f].source}, {"source", used}, {"segments", segs.size()}};
    if (used == "auto") {
      d["window_samples"] = rep.window_samples;
      d["gyro_noise_floor_rad_s"] = rep.gyro_noise_floor;
      d["accel_noise_floor_m_s2"] = rep.accel_noise_floor;
      d["gyro_threshold_rad_s"] = rep.gyro_threshold;
      d["accel_threshold_m_s2"] = rep.accel_threshold;
    }
    detection.push_back(d);
    res.segments.insert(res.segments.end(), segs.begin(), segs.end());
  }
  if (res.segments.empty()) {
    throw InputError(files +
                     ": no static or constant-rate segments found (need holds of several seconds "
                     "with each axis up and down, and rotations at the rate reference)");
  }
  res.poses = make_poses(res.segments, res.site, opt.rate_ref_rad_s, opt.rate_tolerance, opt.rate_spread);
  res.correlated = correlated_noise(recs, res.segments);
  add_correlated_noise(res.poses, res.segments, res.correlated);
  {
    std::vector<double> t0;
    for (const auto& r : recs) t0.push_back(r.col("t").empty() ? 0.0 : r.col("t").front());
    add_random_walk(res.poses, res.segments, t0, opt.gyro_rate_random_walk, opt.accel_rate_random_walk);
  }

  // The flicker band's end: lsq only (calibrate_recordings refuses it for the other methods).
  const bool lsq = opt.method == Method::kLsq;
  const double gyro_band = lsq ? opt.gyro_flicker_tau_max_s : 0.0;
  const double accel_band = lsq ? opt.accel_flicker_tau_max_s : 0.0;
  const double block_s = res.correlated.block_s;
  check_flicker_band(files, "--gyro-flicker-tau-max", gyro_band, block_s, res.correlated.segments);
  check_flicker_band(files, "--accel-flicker-tau-max", accel_band, block_s, res.correlated.segments);
  const SensorRows grows = sensor_rows(res.poses, true, gyro_band, block_s, opt.gyro_flicker_floor,
                                       opt.gyro_flicker_floor_sigma, res.correlated.gyro_at_bound);
  const SensorRows arows = sensor_rows(res.poses, false, accel_band, block_s, opt.accel_flicker_floor,
                                       opt.accel_flicker_floor_sigma, res.correlated.accel_at_bound);
  std::vector<std::string> notes;
  if (opt.method == Method::kLsq) {
    res.accel = lsq_fit(arows, res.poses, false, files);
    res.gyro = lsq_fit(grows, res.poses, true, files);
  } else {
    const ClassicalResult c =
        opt.method == Method::kSixPosition ? six_position(res.poses, files) : rate_test(res.poses, files);
    res.gyro = c.gyro;
    res.accel = c.accel;
    notes = c.notes;
  }
  for (const SensorEstimate* est : {&res.gyro, &res.accel}) {
    if (!est->matrix.allFinite() || !est->bias.allFinite()) {
      throw InputError(files + ": the fit gave non-finite parameters (input values out of range?)");
    }
  }
  res.gyro_quality = assess(res.gyro, grows);
  res.accel_quality = assess(res.accel, arows);
  if (!res.site.latitude_deg) {
    notes.push_back(
        "no latitude: the Earth's rate is not modelled (pass --latitude for the vertical "
        "component Omega sin(lat) in gyro static and rate poses)");
  } else {
    notes.push_back("static poses constrain only the gyro row of their vertical axis (heading unknown)");
  }

  Calibration& cal = res.calibration;
  cal.gyro.matrix = res.gyro.matrix;
  cal.gyro.bias = res.gyro.bias;
  cal.accel.matrix = res.accel.matrix;
  cal.accel.bias = res.accel.bias;
  // The units the recordings are held in (io/readers: rad/s | counts, m/s2 | counts).
  cal.gyro.units = recs.front().metadata_or("gyro_units", "rad/s");
  cal.accel.units = recs.front().metadata_or("accel_units", "m/s2");
  auto id = recs.front().metadata.find("sensor_id");
  if (id != recs.front().metadata.end()) cal.sensor_id = id->second;
  cal.rate_hz = sample_rate(recs.front());

  json q;
  q["method"] = method_name(opt.method);
  q["gravity_m_s2"] = res.site.gravity;
  q["gravity_source"] = res.site.gravity_source;
  q["latitude_deg"] = res.site.latitude_deg ? json(*res.site.latitude_deg) : json(nullptr);
  q["latitude_source"] = res.site.latitude_source;
  q["earth_rate_vertical_rad_s"] = res.site.earth_rate_vertical;
  q["rate_ref_rad_s"] = opt.rate_ref_rad_s;
  q["segment_detection"] = detection;
  json segs = json::array();
  for (const auto& s : res.segments) {
    segs.push_back({{"label", s.label.name()},
                    {"file", s.source},
                    {"start_s", s.t_start},
                    {"end_s", s.t_end},
                    {"samples", s.samples()}});
  }
  q["segments"] = segs;
  json poses = json::array();
  for (const auto& p : res.poses) {
    json pose = {{"label", p.label.name()}, {"segments", p.segments}, {"samples", p.samples}};
    add_pose_residuals(pose, p, res.gyro, res.accel);
    poses.push_back(pose);
  }
  q["poses"] = poses;
  q["gyro"] = sensor_quality(res.gyro, res.gyro_quality, cal.gyro.units, res.correlated.block_s,
                             res.correlated.gyro, res.correlated.gyro_sigma, opt.gyro_rate_random_walk,
                             gyro_band, opt.gyro_flicker_floor, opt.gyro_flicker_floor_sigma);
  q["accel"] = sensor_quality(res.accel, res.accel_quality, cal.accel.units, res.correlated.block_s,
                              res.correlated.accel, res.correlated.accel_sigma, opt.accel_rate_random_walk,
                              accel_band, opt.accel_flicker_floor, opt.accel_flicker_floor_sigma);
  q["notes"] = notes;
  // The axes whose excess was not resolved from 0 and is taken at its 1-sigma bound
  // (correlated_noise.hpp): named in the JSON and in a note.
  for (const bool gyro : {true, false}) {
    const auto& at = gyro ? res.correlated.gyro_at_bound : res.correlated.accel_at_bound;
    const double band = gyro ? gyro_band : accel_band;
    const Eigen::Vector3d& fl = gyro ? opt.gyro_flicker_floor : opt.accel_flicker_floor;
    // a --noise-from floor replaces c
    const AxisList axes =
        axes_where([&](int i) { return at[std::size_t(i)] && !(band > 0.0 && fl(i) > 0.0); });
    if (axes.text.empty()) continue;
    const char* sensor = gyro ? "gyro" : "accel";
    q[sensor]["correlated_excess"]["at_bound_axes"] = axes.names;
    q["notes"].push_back(std::string(kExcessBoundNote) + sensor + " " + axes.text +
                         ": the static segments' flicker excess came out <= 0 there (not resolved from "
                         "the white noise over so few segments), so its 1-sigma upper bound is taken "
                         "(correlated_excess.variance_sigma): those axes' 1-sigma cover a flicker up to "
                         "that level; for one measured, use --method lsq with --noise-from an allan run "
                         "of a long static record whose every axis shows a band end");
  }
  // The output axes whose 1-sigma leaves the flicker out (linear_fit.hpp sigma_has_flicker; the
  // classical methods take the same c). Named in the JSON and in a note (calibrate_recordings
  // prints it).
  for (const bool gyro : {true, false}) {
    const SensorRows& rows = gyro ? grows : arows;
    std::array<bool, 3>& no_flicker = gyro ? res.gyro_no_flicker : res.accel_no_flicker;
    for (std::size_t i = 0; i < 3; ++i) no_flicker[i] = !sigma_has_flicker(rows[i]);
    const AxisList axes = axes_where([&](int i) { return no_flicker[std::size_t(i)]; });
    if (axes.text.empty()) continue;
    const char* sensor = gyro ? "gyro" : "accel";
    q[sensor]["sigma"]["no_flicker_axes"] = axes.names;
    q["notes"].push_back(
        std::string(kNoFlickerNote) + sensor + " " + axes.text +
        ": the static segments' flicker excess came out <= 0 there with no spread to bound it (fewer "
        "than two static segments, or no noise), so those output axes' bias, scale and cross-axis "
        "1-sigma leave the flicker out "
        "(white noise, and the random walk when given, only) and are too small if the sensor has "
        "flicker; for a 1-sigma that covers it use --method lsq with --noise-from an allan run of a "
        "long static record whose every axis shows a band end");
  }
  // The output axes whose pose means miss M x + b by more than their full noise (linear_fit.hpp
  // misfit_p): named in a note that calibrate_recordings prints as a warning.
  for (const bool gyro : {true, false}) {
    const FitQuality& fq = gyro ? res.gyro_quality : res.accel_quality;
    std::string ratios;
    const AxisList axes = axes_where([&](int i) {
      if (!(fq.misfit_p(i) < kMisfitP && fq.misfit_ratio(i) > kMisfitRatio)) return false;
      char r[32];
      std::snprintf(r, sizeof r, "%.3g", fq.misfit_ratio(i));
      ratios += std::string(ratios.empty() ? "" : ", ") + r;
      return true;
    });
    if (axes.text.empty()) continue;
    const char* sensor = gyro ? "gyro" : "accel";
    q["notes"].push_back(std::string(kMisfitNote) + sensor + " " + axes.text +
                         ": the pose means miss the best linear fit M x + b by " + ratios +
                         " x their noise (sqrt(chi2 / (poses - 4)), chi-square p < 0.001, quality." + sensor +
                         ".misfit_ratio): a systematic error the 1-sigma figures do not cover (poses off "
                         "level or not at the labelled orientation, a rate off its reference, a nonlinear "
                         "sensor or a gyro g-sensitivity, temperature drift); --method lsq's "
                         "quality.poses residuals show which poses; re-record those, use --method "
                         "multi-position for hand-held poses, or --method holds (truth columns) to model "
                         "g-sensitivity, quadratic scale and temperature");
  }
  // Quantised coarser than the noise: where a pose's spread is below half the step between the
  // samples' values, rounding is not dithered away and the mean carries up to half a step of error
  // the 1-sigma does not see. Warned (calibrate_recordings prints it).
  for (const bool gyro : {true, false}) {
    const std::array<double, 3> lsb = value_steps(recs, gyro);
    double worst = 0.0;
    const AxisList axes = axes_where([&](int i) {
      if (!(lsb[std::size_t(i)] > 0.0)) return false;
      bool coarse = false;
      for (const auto& p : res.poses) {
        const double var = gyro ? p.gyro_var(i) : p.accel_var(i);
        if (p.samples > 1 && std::sqrt(var) < 0.5 * lsb[std::size_t(i)]) coarse = true;
      }
      if (coarse) worst = std::max(worst, lsb[std::size_t(i)]);
      return coarse;
    });
    if (axes.text.empty()) continue;
    const char* sensor = gyro ? "gyro" : "accel";
    char b[96];
    std::snprintf(b, sizeof b, "%.3g %s", worst, gyro ? cal.gyro.units.c_str() : cal.accel.units.c_str());
    q["notes"].push_back(std::string(kQuantisedNote) + sensor + " " + axes.text +
                         ": a pose's samples spread less than half the step between their values (up to " +
                         b +
                         "), so rounding is not averaged out: each mean may be off by up to half a step, "
                         "which the 1-sigma does not cover; record at a finer resolution (a smaller range "
                         "or more bits), or with the sensor's noise left in (no filtering before rounding)");
  }
  cal.quality = q;
  return res;
}

Calibration calibrate(const std::vector<Recording>& recs, const CalibrateOptions& opt) {
  return calibrate_detailed(recs, opt).calibration;
}

}  // namespace imucal::host::calib
