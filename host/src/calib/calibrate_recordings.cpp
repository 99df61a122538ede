#include "calib/calibrate_recordings.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "calib/calibrate.hpp"
#include "calib/ferraris.hpp"
#include "calib/hold_fit.hpp"
#include "calib/multi_position.hpp"
#include "calib/temperature_fit.hpp"
#include "io/errors.hpp"
#include "io/readers/read_recording.hpp"
#include "io/recording.hpp"
#include "model/earth.hpp"

namespace imucal::host::calib {
namespace {

// printf into the end of `s`.
__attribute__((format(printf, 2, 3))) void appendf(std::string& s, const char* fmt, ...) {
  va_list args, copy;
  va_start(args, fmt);
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, fmt, copy);
  va_end(copy);
  if (n > 0) {
    const std::size_t at = s.size();
    s.resize(at + std::size_t(n) + 1);
    std::vsnprintf(&s[at], std::size_t(n) + 1, fmt, args);
    s.resize(at + std::size_t(n));
  }
  va_end(args);
}

std::vector<Recording> read_inputs(const CalibrateRequest& r) {
  std::vector<Recording> recs = readers::read_recordings(r.format, r.inputs, r.read);
  for (const Recording& rec : recs) {
    for (const char* key : {"gyro_units", "accel_units"}) {
      if (rec.metadata_or(key, "") != recs.front().metadata_or(key, "")) {
        throw InputError(
            rec.source + ": " + key + " " + rec.metadata_or(key, "?") + ", but " + recs.front().source +
            " is in " + recs.front().metadata_or(key, "?") +
            ": one calibration needs recordings in the same units (see --gyro-units, --accel-units)");
      }
    }
  }
  return recs;
}

std::optional<double> metadata_number(const Recording& r, const char* key) {
  auto it = r.metadata.find(key);
  if (it == r.metadata.end()) return std::nullopt;
  try {
    return std::stod(it->second);
  } catch (const std::exception&) {
    throw InputError(r.source + ": metadata " + key + " '" + it->second + "' is not a number");
  }
}

double gravity_for(const CalibrateRequest& req, const Recording& r, double fallback) {
  if (req.gravity_m_s2) return *req.gravity_m_s2;
  return metadata_number(r, "gravity_m_s2").value_or(fallback);
}

CalibrateOutcome run_multi_position(const CalibrateRequest& req, const std::vector<Recording>& recs) {
  if (recs.size() != 1) {
    throw InputError("calibrate: multi-position takes one recording (-i FILE or --acc/--gyro)");
  }
  const Recording& rec = recs.front();
  MultiPositionOptions opt;
  opt.gravity = gravity_for(req, rec, kStandardGravity);
  const std::optional<double> meta_init = metadata_number(rec, "init_static_s");
  opt.detect.init_static_s = req.init_static_s ? *req.init_static_s : meta_init.value_or(0.0);
  opt.detect.min_pose_s = req.min_pose_s;
  opt.detect.window_s = req.window_s;
  const MultiPositionResult r = calibrate_multi_position(rec, opt);
  CalibrateOutcome out{r.calibration, {}};
  std::string& s = out.summary;
  appendf(s,
          "imucal calibrate: multi-position, %zu static poses (threshold %g x init variance), %zu motions\n",
          r.poses.size(), r.multiplier, r.poses.size() - 1);
  for (std::size_t i = 0; i < r.poses.size(); ++i) {
    const auto& p = r.poses[i];
    appendf(s, "  pose %2zu  %8.2f - %8.2f s  gravity dir %+.3f %+.3f %+.3f\n", i, p.t_start, p.t_end,
            p.gravity_dir(0), p.gravity_dir(1), p.gravity_dir(2));
  }
  const auto& c = r.calibration;
  appendf(s, "  accel: gravity residual rms %.3g m/s2; M diag %.6g %.6g %.6g, b %.6g %.6g %.6g (%s)\n",
          r.accel_residual_rms, c.accel.matrix(0, 0), c.accel.matrix(1, 1), c.accel.matrix(2, 2),
          c.accel.bias(0), c.accel.bias(1), c.accel.bias(2), c.accel.units.c_str());
  appendf(s, "  gyro: direction residual rms %.3g rad; M diag %.6g %.6g %.6g, b %.6g %.6g %.6g (%s)\n",
          r.gyro_residual_rms, c.gyro.matrix(0, 0), c.gyro.matrix(1, 1), c.gyro.matrix(2, 2), c.gyro.bias(0),
          c.gyro.bias(1), c.gyro.bias(2), c.gyro.units.c_str());
  if (!r.warning.empty()) appendf(s, "  warning: %s\n", r.warning.c_str());
  appendf(s, "  -> %s\n", req.output.c_str());
  return out;
}

CalibrateOutcome run_ferraris(const CalibrateRequest& req, const std::vector<Recording>& recs) {
  if (recs.size() != 1) throw InputError("calibrate: ferraris takes one recording (-i FILE)");
  const Recording& rec = recs.front();
  FerrarisOptions opt;
  opt.gravity = gravity_for(req, rec, kStandardGravity);
  opt.rotation_rad = req.rotation_deg * M_PI / 180.0;
  if (req.rate_hz) opt.rate_hz = *req.rate_hz;
  const Sections sec = req.sections.empty() ? sections_from_labels(rec) : read_section_list(req.sections);
  CalibrateOutcome out{calibrate_ferraris(rec, sec, opt), {}};
  const Calibration& c = out.calibration;
  std::string& s = out.summary;
  appendf(s, "imucal calibrate: ferraris, %zu sections, g %.6g m/s2, rotations %g deg\n", sec.size(),
          opt.gravity, req.rotation_deg);
  appendf(s, "  accel: M diag %.6g %.6g %.6g, b %.6g %.6g %.6g (%s)\n", c.accel.matrix(0, 0),
          c.accel.matrix(1, 1), c.accel.matrix(2, 2), c.accel.bias(0), c.accel.bias(1), c.accel.bias(2),
          c.accel.units.c_str());
  appendf(s, "  gyro: M diag %.6g %.6g %.6g, b %.6g %.6g %.6g (%s), g-sensitivity G in gyro units per m/s2\n",
          c.gyro.matrix(0, 0), c.gyro.matrix(1, 1), c.gyro.matrix(2, 2), c.gyro.bias(0), c.gyro.bias(1),
          c.gyro.bias(2), c.gyro.units.c_str());
  appendf(s, "  -> %s\n", req.output.c_str());
  return out;
}

CalibrateOutcome run_classical(const CalibrateRequest& req) {
  CalibrateOptions opt;
  opt.method = parse_method(req.method);
  opt.latitude_deg = req.latitude_deg;
  opt.gravity_m_s2 = req.gravity_m_s2;
  opt.rate_ref_rad_s = req.rate_ref_rad_s;
  opt.rate_tolerance = req.rate_tolerance;
  if (!req.segments.empty()) opt.segments = parse_segment_source(req.segments);
  std::vector<Recording> recs = read_inputs(req);
  const CalibrationResult res = calibrate_detailed(recs, opt);
  CalibrateOutcome out{res.calibration, {}};
  const auto& g = res.gyro_quality.residual_rms;
  const auto& f = res.accel_quality.residual_rms;
  appendf(out.summary,
          "imucal calibrate: %s, %zu segments, residual rms gyro %.3g %.3g %.3g %s, accel %.3g %.3g %.3g "
          "%s -> %s\n",
          method_name(opt.method).c_str(), res.segments.size(), g(0), g(1), g(2),
          res.calibration.gyro.units.c_str(), f(0), f(1), f(2), res.calibration.accel.units.c_str(),
          req.output.c_str());
  if (req.temp_degree != 0) {
    if (opt.method != Method::kLsq) throw InputError("calibrate: --temp-degree needs --method lsq");
    TemperatureFitOptions t;
    t.degree = req.temp_degree;
    t.t_ref_c = req.temp_ref_c;
    t.rate_ref_rad_s = opt.rate_ref_rad_s;
    t.rate_tolerance = opt.rate_tolerance;
    const TemperatureFitResult tr = fit_temperature_terms(recs, res, t);
    out.calibration = tr.calibration;
    out.summary += tr.summary;
  }
  return out;
}

CalibrateOutcome run_holds(const CalibrateRequest& req) {
  CalibrateRequest with_nan = req;
  with_nan.read.allow_non_finite = true;  // NaN truth: the rows `imucal truth` masks (tips, ramps); skipped
  std::vector<Recording> recs = read_inputs(with_nan);
  for (const Recording& r : recs) {
    if (r.metadata_or("gyro_units", "rad/s") != "rad/s" || r.metadata_or("accel_units", "m/s2") != "m/s2") {
      throw InputError(
          r.source +
          ": --method holds compares the measured values with truth in SI, but the file is held in " +
          r.metadata_or("gyro_units", "rad/s") + " / " + r.metadata_or("accel_units", "m/s2") +
          ": give --gyro-counts-per-deg-s / --accel-counts-per-g to read counts as SI");
    }
  }
  HoldFitOptions o;
  o.degree = req.temp_degree;
  o.t_ref_c = req.temp_ref_c;
  o.window_s = req.hold_window_s;
  o.guard_s = req.hold_guard_s;
  Calibration accel;
  if (!req.accel_from.empty()) {
    accel = read_calibration(req.accel_from);
    o.accel_from = &accel;
  }
  const HoldFitResult r = fit_on_holds(recs, o);
  CalibrateOutcome out{r.calibration, {}};
  appendf(out.summary, "imucal calibrate: holds (structured model on hold means against truth) -> %s\n",
          req.output.c_str());
  out.summary += r.summary;
  return out;
}

}  // namespace

CalibrateOutcome calibrate_recordings(const CalibrateRequest& req) {
  if (req.format != "imutk" && req.inputs.empty()) {
    throw InputError("calibrate: needs -i FILE (--format " + req.format + ")");
  }
  if (req.method == "holds") return run_holds(req);
  if (!req.accel_from.empty()) throw InputError("calibrate: --accel-from applies to --method holds only");
  if (req.temp_degree != 0 && req.method != "lsq")
    throw InputError("calibrate: --temp-degree needs --method lsq or holds");
  if (req.method == "multi-position") return run_multi_position(req, read_inputs(req));
  if (req.method == "ferraris") return run_ferraris(req, read_inputs(req));
  return run_classical(req);
}

}  // namespace imucal::host::calib
