#include "calib/calibrate_recordings.hpp"

#include <Eigen/LU>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <optional>

#include <nlohmann/json.hpp>
#include "calib/calibrate.hpp"
#include "calib/ferraris.hpp"
#include "calib/hold_fit.hpp"
#include "calib/multi_position.hpp"
#include "calib/noise_from_allan.hpp"
#include "calib/site.hpp"
#include "calib/temperature_fit.hpp"
#include "io/corrected_mark.hpp"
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
    refuse_corrected_input(rec, "calibrate");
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

// A time in s, %8.2f, or %8.4g when that would run to hundreds of digits (t = 1e300 in a file).
std::string seconds_text(double t) {
  char b[48];
  std::snprintf(b, sizeof b, std::abs(t) < 1e9 ? "%8.2f" : "%8.4g", t);
  return b;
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

// The saturation ranges of the calibration, in the recording's units: the flags, else metadata
// gyro_range / accel_range, else the simulator's imu_spec (SI: only when the recording is held in
// rad/s and m/s2), else none (0). A source is named in the summary; none is said too.
void carry_ranges(const CalibrateRequest& req, const Recording& rec, CalibrateOutcome& out) {
  Calibration& cal = out.calibration;
  std::optional<nlohmann::json> spec;
  const std::string spec_text = rec.metadata_or("imu_spec", "");
  if (!spec_text.empty()) {
    try {
      spec = nlohmann::json::parse(spec_text);
    } catch (const nlohmann::json::exception&) {
      spec.reset();
    }
  }
  struct Part {
    const char* name;
    const std::optional<double>& flag;
    SensorCal& sensor;
    const char* spec_key;  // in the spec's units (deg/s, m/s2)
    double spec_to_si;
    const char* si_units;
  };
  const Part parts[2] = {{"gyro", req.gyro_range, cal.gyro, "range_deg_per_s", M_PI / 180.0, "rad/s"},
                         {"accel", req.accel_range, cal.accel, "range_m_per_s2", 1.0, "m/s2"}};
  std::string none;
  for (const Part& p : parts) {
    const std::string meta_key = std::string(p.name) + "_range";
    if (p.flag) {
      p.sensor.range = *p.flag;
    } else if (const std::optional<double> m = metadata_number(rec, meta_key.c_str())) {
      if (!(*m >= 0) || !std::isfinite(*m))
        throw InputError(rec.source + ": metadata " + meta_key + " must be a finite number >= 0");
      p.sensor.range = *m;
    } else if (spec && p.sensor.units == p.si_units && spec->contains(p.name) &&
               (*spec)[p.name].is_object() && (*spec)[p.name].contains(p.spec_key) &&
               (*spec)[p.name][p.spec_key].is_number()) {
      p.sensor.range = (*spec)[p.name][p.spec_key].get<double>() * p.spec_to_si;
    }
    if (!(p.sensor.range > 0)) none += (none.empty() ? "" : " and ") + std::string(p.name);
  }
  if (!none.empty()) {
    appendf(out.summary,
            "  note: no %s saturation range (flags --gyro-range/--accel-range or metadata gyro_range/"
            "accel_range): the blob will not flag saturated samples\n",
            none.c_str());
  }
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
    appendf(s, "  pose %2zu  %s - %s s  gravity dir %+.3f %+.3f %+.3f\n", i, seconds_text(p.t_start).c_str(),
            seconds_text(p.t_end).c_str(), p.gravity_dir(0), p.gravity_dir(1), p.gravity_dir(2));
  }
  const auto& c = r.calibration;
  appendf(s, "  accel: gravity residual rms %.3g m/s2; M diag %.6g %.6g %.6g, b %.6g %.6g %.6g (%s)\n",
          r.accel_residual_rms, c.accel.matrix(0, 0), c.accel.matrix(1, 1), c.accel.matrix(2, 2),
          c.accel.bias(0), c.accel.bias(1), c.accel.bias(2), c.accel.units.c_str());
  appendf(s, "  gyro: direction residual rms %.3g rad; M diag %.6g %.6g %.6g, b %.6g %.6g %.6g (%s)\n",
          r.gyro_residual_rms, c.gyro.matrix(0, 0), c.gyro.matrix(1, 1), c.gyro.matrix(2, 2), c.gyro.bias(0),
          c.gyro.bias(1), c.gyro.bias(2), c.gyro.units.c_str());
  if (!r.warning.empty()) appendf(s, "  warning: %s\n", r.warning.c_str());
  if (!r.rest_warning.empty()) appendf(s, "  warning: %s\n", r.rest_warning.c_str());
  if (!r.dof_warning.empty()) appendf(s, "  warning: %s\n", r.dof_warning.c_str());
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
  const Site site = resolve_site(req.latitude_deg, std::nullopt, recs);  // as the classical methods take it
  opt.latitude_deg = site.latitude_deg;
  const std::string gyro_units = rec.metadata_or("gyro_units", "rad/s");
  std::string earth_note;
  if (site.latitude_source == "metadata" && gyro_units != "rad/s") {  // an explicit --latitude is refused
    opt.latitude_deg.reset();
    earth_note = "the recording's latitude_deg is not used: its gyro is held in " + gyro_units +
                 ", whose Earth rate is unknown (read it in rad/s with --gyro-counts-per-deg-s to remove it)";
  }
  opt.gyro_random_walk = req.gyro_rate_random_walk;
  opt.accel_random_walk = req.accel_rate_random_walk;
  opt.gyro_flicker_floor = req.gyro_flicker_floor;
  opt.gyro_flicker_floor_sigma = req.gyro_flicker_floor_sigma;
  opt.accel_flicker_floor = req.accel_flicker_floor;
  opt.accel_flicker_floor_sigma = req.accel_flicker_floor_sigma;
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
  appendf(s, "  Earth's rate: %s\n",
          opt.latitude_deg
              ? ("vertical part removed at latitude " + format_number(*opt.latitude_deg) + " deg (" +
                 site.latitude_source +
                 "); the horizontal part (heading unknown) is left in b_g and G, and through b_g in M_g")
                    .c_str()
          : earth_note.empty()
              ? "ignored (no --latitude, none in the recording), as the peer does: it is in b_g and G"
              : ("ignored, as the peer does: " + earth_note).c_str());
  appendf(s, "  1-sigma (noise only, quality.<sensor>.sigma): white + flicker of the section means, %s\n",
          req.noise_from.empty()
              ? "the flicker level from the static sections (wide where white noise hides it: --noise-from "
                "ALLAN.json takes it from a long static run)"
              : "the flicker level from --noise-from on the axes it gives one for (quality.noise)");
  for (const auto& note : c.quality.value("notes", nlohmann::json::array()))
    if (note.is_string() && note.get<std::string>().rfind(kFerrarisGapNote, 0) == 0)
      appendf(s, "  note: %s\n", note.get<std::string>().c_str());
  appendf(s, "  -> %s\n", req.output.c_str());
  return out;
}

CalibrateOutcome run_classical(const CalibrateRequest& req, const std::vector<Recording>& recs) {
  CalibrateOptions opt;
  opt.method = parse_method(req.method);
  opt.latitude_deg = req.latitude_deg;
  opt.gravity_m_s2 = req.gravity_m_s2;
  opt.rate_ref_rad_s = req.rate_ref_rad_s;
  opt.rate_tolerance = req.rate_tolerance;
  if (req.temp_degree != 0) opt.rate_spread = kSameLabelRateSpreadTemperature;  // rates move with T
  if (!req.segments.empty()) opt.segments = parse_segment_source(req.segments);
  opt.gyro_rate_random_walk = Eigen::Vector3d::Constant(req.gyro_rate_random_walk);
  opt.accel_rate_random_walk = Eigen::Vector3d::Constant(req.accel_rate_random_walk);
  opt.gyro_flicker_tau_max_s = req.gyro_flicker_tau_max_s;
  opt.accel_flicker_tau_max_s = req.accel_flicker_tau_max_s;
  opt.gyro_flicker_floor = req.gyro_flicker_floor;
  opt.gyro_flicker_floor_sigma = req.gyro_flicker_floor_sigma;
  opt.accel_flicker_floor = req.accel_flicker_floor;
  opt.accel_flicker_floor_sigma = req.accel_flicker_floor_sigma;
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
  appendf(out.summary, "  gravity %.7g m/s2 (%s)%s\n", res.site.gravity, res.site.gravity_source.c_str(),
          res.site.gravity_source == "standard"
              ? ": no --gravity, latitude or gravity_m_s2 metadata; local gravity is 9.78-9.83 m/s2, up to "
                "0.3 % from this, and the accel scale takes the difference: give --gravity or --latitude"
              : "");
  // Said on the console, not only in the JSON: a sigma without flicker, poses that miss the model
  // by more than their noise, and six-position without rotations (the gyro scale stays identity).
  std::string axes;
  for (const auto& note : res.calibration.quality.value("notes", nlohmann::json::array())) {
    if (!note.is_string()) continue;
    const std::string text = note.get<std::string>(), scale = "gyro scale factor ";
    if (text.rfind(calib::kNoFlickerNote, 0) == 0 || text.rfind(calib::kExcessBoundNote, 0) == 0)
      appendf(out.summary, "  note: %s\n", text.c_str());
    if (text.rfind(calib::kMisfitNote, 0) == 0 || text.rfind(calib::kQuantisedNote, 0) == 0)
      appendf(out.summary, "  warning: %s\n", text.c_str());
    if (text.rfind(scale, 0) == 0) axes += (axes.empty() ? "" : ", ") + text.substr(scale.size(), 1);
  }
  if (!axes.empty()) {
    appendf(
        out.summary,
        "  note: gyro scale factor %s not estimated (no rot_<axis>_cw/ccw rotations found): the gyro matrix "
        "diagonal stays 1 (identity); record rotations at the rate reference for it (see quality.notes)\n",
        axes.c_str());
  }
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
  carry_ranges(req, recs.front(), out);
  return out;
}

// --noise-from, before any recording is read: the file's terms (refused beside the flags it sets).
AllanNoise read_noise_from(const CalibrateRequest& req) {
  if (req.gyro_rate_random_walk > 0.0 || req.accel_rate_random_walk > 0.0 ||
      req.gyro_flicker_tau_max_s > 0.0 || req.accel_flicker_tau_max_s > 0.0) {
    throw InputError(
        "calibrate: --noise-from " + req.noise_from +
        " sets --gyro-/--accel-rate-random-walk and --gyro-/--accel-flicker-tau-max: give either the file or "
        "the flags");
  }
  return read_allan_noise(req.noise_from);
}

// The request with the allan terms n (noise_from_allan.hpp: the floors are 0 without an end), once
// the recordings are known to be in SI, and the console line.
// The allan run must be of the recordings' sensor (a noise model of another part gives sigmas that
// look right and are not): refused on a different sensor_id, said when one side states none.
std::string check_allan_sensor(const std::string& path, const AllanNoise& n,
                               const std::vector<Recording>& recs) {
  const auto named = [](const std::string& id) { return id.empty() ? std::string() : " '" + id + "'"; };
  if (n.sensor_id.empty()) {
    std::string ids;
    for (const Recording& rec : recs) {
      const std::string id = rec.metadata_or("sensor_id", "");
      if (!id.empty() && id != "unknown" && ids.find(named(id)) == std::string::npos) ids += named(id);
    }
    return "  note: " + path +
           " states no sensor_id: --noise-from not checked against the recordings' sensor" + ids +
           " (make sure the allan run is of this sensor)\n";
  }
  std::string notes;
  for (const Recording& rec : recs) {  // every recording: a mismatch anywhere is refused
    std::string id = rec.metadata_or("sensor_id", "");
    if (id == "unknown") id.clear();
    if (id.empty()) {
      notes += "  note: " + rec.source + " states no sensor_id: --noise-from not checked against " + path +
               "'s sensor" + named(n.sensor_id) + " (make sure the allan run is of this sensor)\n";
    } else if (id != n.sensor_id) {
      throw InputError("calibrate: --noise-from " + path + " is an allan run of sensor '" + n.sensor_id +
                       "', but " + rec.source + " is sensor '" + id +
                       "': run imucal allan on a long static record of this sensor (or give "
                       "--gyro-/--accel-rate-random-walk by hand)");
    }
  }
  return notes;
}

CalibrateRequest with_allan_noise(const CalibrateRequest& req, const AllanNoise& n,
                                  const std::vector<Recording>& recs, std::string& note) {
  const std::string& path = req.noise_from;
  const Recording& first = recs.front();
  const std::string unchecked = check_allan_sensor(path, n, recs);
  const std::string gu = first.metadata_or("gyro_units", "rad/s"),
                    au = first.metadata_or("accel_units", "m/s2");
  if (gu != "rad/s" || au != "m/s2") {
    throw InputError("calibrate: --noise-from " + path + " holds SI terms (rad/s, m/s^2), but " +
                     first.source + " is held in " + gu + " / " + au +
                     ": give --gyro-counts-per-deg-s / --accel-counts-per-g to read counts as SI");
  }
  CalibrateRequest r = req;
  const bool lsq = req.method == "lsq";
  r.gyro_rate_random_walk = n.gyro.random_walk;
  r.accel_rate_random_walk = n.accel.random_walk;
  if (req.method == "ferraris") {  // the flicker level of its sections, with or without a band end
    r.gyro_flicker_floor = Eigen::Vector3d(n.gyro.fit_floor.data());
    r.gyro_flicker_floor_sigma = Eigen::Vector3d(n.gyro.fit_floor_sigma.data());
    r.accel_flicker_floor = Eigen::Vector3d(n.accel.fit_floor.data());
    r.accel_flicker_floor_sigma = Eigen::Vector3d(n.accel.fit_floor_sigma.data());
  }
  if (lsq) {
    r.gyro_flicker_tau_max_s = n.gyro.band_end_s;
    r.accel_flicker_tau_max_s = n.accel.band_end_s;
    r.gyro_flicker_floor = Eigen::Vector3d(n.gyro.floor.data());
    r.gyro_flicker_floor_sigma = Eigen::Vector3d(n.gyro.floor_sigma.data());
    r.accel_flicker_floor = Eigen::Vector3d(n.accel.floor.data());
    r.accel_flicker_floor_sigma = Eigen::Vector3d(n.accel.floor_sigma.data());
  }
  note = "  noise from " + path +
         (lsq                        ? ""
          : req.method == "ferraris" ? " (ferraris: K and the flicker floors; the band ends are for lsq only)"
                                     : " (the band ends are for lsq only: not used)") +
         ": gyro " + (n.gyro.present ? n.gyro.note : "no fitted axis (not modelled)") + "; accel " +
         (n.accel.present ? n.accel.note : "no fitted axis (not modelled)") + "\n" + unchecked;
  return r;
}

}  // namespace

// The gyro and the accel of one IMU share a right-handed body frame, so det M_g and det M_a have
// the same sign (in counts too, unless one chip's axes are wired reversed). Opposite signs: most
// often a turn recorded the other way round than its label or --rotation-deg says, whose
// corrected rates would come out mirrored. Said on the console and in quality.notes.
void warn_handedness(CalibrateOutcome& out) {
  Calibration& c = out.calibration;
  const double dg = c.gyro.matrix.determinant(), da = c.accel.matrix.determinant();
  if (!(dg * da < 0.0)) return;
  char b[640];
  std::snprintf(b, sizeof b,
                "%sdet M_g = %.4g, det M_a = %.4g: the gyro and accel axes come out of opposite "
                "handedness, where one IMU's share a right-handed frame: most likely the turns went the "
                "other way round than their labels (rot_<axis>_cw / _ccw) or --rotation-deg say "
                "(ferraris: -360 is clockwise, 360 counter-clockwise), and corrected rates would come out "
                "mirrored; if one sensor's axes really are wired reversed, this is expected",
                kHandednessNote, dg, da);
  if (!c.quality.is_object()) c.quality = nlohmann::json::object();
  if (!c.quality.contains("notes")) c.quality["notes"] = nlohmann::json::array();
  c.quality["notes"].push_back(b);
  appendf(out.summary, "  warning: %s\n", b);
}

CalibrateOutcome calibrate_recordings(const CalibrateRequest& req) {
  if (req.format != "imutk" && req.inputs.empty()) {
    throw InputError("calibrate: needs -i FILE (--format " + req.format + ")");
  }
  if ((req.gyro_flicker_tau_max_s > 0.0 || req.accel_flicker_tau_max_s > 0.0) && req.method != "lsq") {
    throw InputError(
        "calibrate: --gyro-flicker-tau-max / --accel-flicker-tau-max need --method lsq (the other "
        "methods' sigmas do not use the flicker band's end)");
  }
  if (!req.noise_from.empty() && req.method != "six-position" && req.method != "rate-test" &&
      req.method != "lsq" && req.method != "ferraris") {
    throw InputError(
        "calibrate: --noise-from applies to --method six-position, rate-test, lsq and ferraris (their "
        "sigmas take the rate random walk; lsq also the flicker band's end, lsq and ferraris the flicker "
        "floors)");
  }
  if ((req.gyro_rate_random_walk > 0.0 || req.accel_rate_random_walk > 0.0) &&
      (req.method == "multi-position" || req.method == "holds")) {
    throw InputError(
        "calibrate: --gyro-/--accel-rate-random-walk apply to --method six-position, rate-test, "
        "lsq and ferraris (the " +
        req.method + " sigmas do not take it)");
  }
  if (req.method == "holds") {
    CalibrateOutcome out = run_holds(req);
    warn_handedness(out);
    return out;
  }
  if (!req.accel_from.empty()) throw InputError("calibrate: --accel-from applies to --method holds only");
  if (req.temp_degree != 0 && req.method != "lsq")
    throw InputError("calibrate: --temp-degree needs --method lsq or holds");
  const std::optional<AllanNoise> allan =
      req.noise_from.empty() ? std::nullopt : std::optional<AllanNoise>(read_noise_from(req));
  const std::vector<Recording> recs = read_inputs(req);
  std::string noise_note;
  const CalibrateRequest r = allan ? with_allan_noise(req, *allan, recs, noise_note) : req;
  CalibrateOutcome out = r.method == "multi-position" ? run_multi_position(r, recs)
                         : r.method == "ferraris"     ? run_ferraris(r, recs)
                                                      : run_classical(r, recs);
  out.summary += noise_note;
  carry_ranges(r, recs.front(), out);
  warn_handedness(out);
  return out;
}

}  // namespace imucal::host::calib
