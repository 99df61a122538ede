// JSON, CSV and Kalibr YAML of an Allan run; see allan_report.hpp.
#include "noise/allan_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/errors.hpp"
#include "io/recording.hpp"
#include "noise/edf.hpp"
#include "noise/fit_checks.hpp"
#include "noise/noise_units.hpp"

namespace imucal::host::noise {
namespace {

const char* rate_unit(SensorKind k) {
  return k == SensorKind::gyro ? "rad/s" : k == SensorKind::accel ? "m/s^2" : "u";
}
const char* phase_unit(SensorKind k) {
  return k == SensorKind::gyro ? "rad" : k == SensorKind::accel ? "m/s" : "u*s";
}

nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json strings(const std::vector<std::string>& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const auto& s : v) a.push_back(s);
  return a;
}

nlohmann::ordered_json fit_json(const AxisResult& a) {
  const NoiseFit& f = *a.fit;
  nlohmann::ordered_json j = {
      {"points", f.used_points()},
      {"tau_min", f.first_used().tau},
      {"tau_max", f.last_used().tau},
      {"rms_rel_residual", f.rms_rel_residual},
      {"chi2", a.sigmas ? number_or_null(a.sigmas->chi2) : nlohmann::ordered_json()},
      {"dof", a.sigmas ? nlohmann::ordered_json(a.sigmas->dof) : nlohmann::ordered_json()},
      {"sigma_of",
       "noise.<axis>.<term>.sigma: the sandwich over the Allan points' covariance under "
       "the fitted model (their correlation included), delta method; B's adds half the "
       "spread of B over the band ends the curve allows, or where no end was taken at least "
       "B's distance to the highest B they give (sigma_fit, sigma_band); a term "
       "pinned at 0 or within 1 sigma of it has bound_1sigma instead (one-sided); chi2 "
       "of the generalised least squares residuals against that covariance, dof degrees "
       "of freedom"},
      {"fitted_to", "oadev"}};
  j["weights"] = "edf/2: Howe's OADEV edf (NIST SP 1065 Table 5) for the model's dominant noise type";
  j["curve_edf"] = "exact OADEV edf of the fitted model (its mixture of types, a flicker band end included)";
  j["tau_cut"] = f.tau_cut;
  j["cut"] = f.cut_reason.empty() ? "none" : f.cut_reason;
  j["cut_note"] = f.cut_note;
  j["points_excluded"] = f.points.size() - f.used_points();
  j["pinned_at_zero"] = strings(pinned_terms(f.terms));
  // Where the flicker's band ends (the B term's Allan variance falls to 0.655 of its floor at
  // end_s): null when the curve shows none; end_upper_s the longest end it still allows (an end is
  // taken only when one exists within 10x the longest tau). calibrate's --gyro/--accel-flicker-tau-max takes
  // the largest end_s of a sensor's axes (docs/allan.md: end_upper_s makes its sigmas wide).
  const bool banded = f.terms.flicker_band_end > 0.0;
  j["flicker_band"] = {
      {"end_s", banded ? nlohmann::ordered_json(f.terms.flicker_band_end) : nlohmann::ordered_json()},
      {"end_upper_s", banded ? number_or_null(f.flicker_band_end_upper) : nlohmann::ordered_json()},
      {"searched", f.band_searched},
      {"evidence", f.band_evidence},
      {"evidence_needed", kFlickerBandEvidence},
      {"end_sigma_factor", banded && a.sigmas && a.sigmas->band_end_factor > 0.0
                               ? number_or_null(a.sigmas->band_end_factor)
                               : nlohmann::ordered_json()},
      {"note", banded ? "B is the flicker's floor before its band ends (the curve never reaches it)"
               : f.terms.bias_instability == 0.0 ? "B pinned at 0: no flicker to end"
               : f.band_searched                 ? "no band end seen: B is 1/f to the longest tau"
                                 : "not looked for: white noise meets the floor beyond 10x the longest tau"}};
  j["warnings"] = strings(fit_warnings(a));
  nlohmann::ordered_json c;
  for (const char* k : {"tau", "oadev", "oadev_lo", "oadev_hi", "edf", "alpha", "used"})
    c[k] = nlohmann::ordered_json::array();
  for (const AllanCurvePoint& p : f.points) {
    const double s = std::sqrt(p.avar);
    const Interval ci = deviation_interval(s, p.edf);
    c["tau"].push_back(p.tau);
    c["oadev"].push_back(s);
    c["oadev_lo"].push_back(ci.lo);
    c["oadev_hi"].push_back(ci.hi);
    c["edf"].push_back(p.edf);
    c["alpha"].push_back(p.alpha);
    c["used"].push_back(p.used);
  }
  j["curve"] = c;
  return j;
}

nlohmann::ordered_json reading_json(const SlopeReading& r, NoiseTerm term, SensorKind kind,
                                    const char* line) {
  const TermUnits u = term_units(term, kind);
  nlohmann::ordered_json j = {{"value", r.value}, {"lo", r.lo}, {"hi", r.hi}, {"unit", u.si}};
  if (kind != SensorKind::generic) {
    j["customary"] = r.value * u.customary_factor;
    j["customary_lo"] = r.lo * u.customary_factor;
    j["customary_hi"] = r.hi * u.customary_factor;
    j["customary_unit"] = u.customary;
  }
  j["tau"] = r.tau;
  j["edf"] = r.edf;
  j["slope"] = r.slope;
  // null where no edf is known (json has no infinity)
  j["slope_sigma"] =
      std::isfinite(r.slope_sigma) ? nlohmann::ordered_json(r.slope_sigma) : nlohmann::ordered_json();
  j["on_slope"] = r.on_slope;
  // What lo / hi are the 68.3 % interval of: the term where the curve has the line's slope, else
  // only the measured deviation at tau, scaled (an upper bound of the term, not its interval).
  j["interval_of"] = r.on_slope ? "term" : "deviation";
  j["line"] = line;
  return j;
}

nlohmann::ordered_json readings_json(const SlopeReadings& r, SensorKind kind) {
  nlohmann::ordered_json j;
  j["confidence"] = kOneSigmaConfidence;
  if (r.white) j["white"] = reading_json(*r.white, NoiseTerm::white, kind, "-1/2 slope line at tau = 1 s");
  if (r.bias_instability) {
    j["bias_instability"] =
        reading_json(*r.bias_instability, NoiseTerm::bias_instability, kind, "flat minimum / 0.664");
  }
  if (r.random_walk) {
    j["random_walk"] =
        reading_json(*r.random_walk, NoiseTerm::random_walk, kind, "+1/2 slope line at tau = 3 s");
  }
  return j;
}

// Each term's 1-sigma beside its value (term_sigma.hpp): "sigma" (SI) and "customary_sigma" for a
// fitted term, "bound_1sigma" for a pinned one; null where the linearised fit is singular.
void add_sigmas(nlohmann::ordered_json& noise, const std::optional<NoiseTermSigmas>& s, SensorKind kind) {
  const std::pair<const char*, NoiseTerm> terms[] = {{"quantization", NoiseTerm::quantization},
                                                     {"white", NoiseTerm::white},
                                                     {"bias_instability", NoiseTerm::bias_instability},
                                                     {"random_walk", NoiseTerm::random_walk},
                                                     {"ramp", NoiseTerm::ramp}};
  for (const auto& [key, term] : terms) {
    nlohmann::ordered_json& j = noise[key];
    if (!s) {
      j["sigma"] = nullptr;
      continue;
    }
    const TermSigma& ts = term == NoiseTerm::quantization       ? s->quantization
                          : term == NoiseTerm::white            ? s->white
                          : term == NoiseTerm::bias_instability ? s->bias_instability
                          : term == NoiseTerm::random_walk      ? s->random_walk
                                                                : s->ramp;
    const double f = term_units(term, kind).customary_factor;
    if (ts.sigma > 0.0) {
      j["sigma"] = number_or_null(ts.sigma);
      if (kind != SensorKind::generic) j["customary_sigma"] = number_or_null(ts.sigma * f);
      if (term == NoiseTerm::bias_instability) {
        j["sigma_fit"] = number_or_null(ts.sigma_fit);
        j["sigma_band"] = number_or_null(ts.sigma_band);
      }
    } else {
      j["sigma"] = nullptr;
      j["bound_1sigma"] = ts.bound > 0.0 ? number_or_null(ts.bound) : nlohmann::ordered_json();
      if (kind != SensorKind::generic)
        j["customary_bound_1sigma"] =
            ts.bound > 0.0 ? number_or_null(ts.bound * f) : nlohmann::ordered_json();
    }
  }
}

}  // namespace

nlohmann::ordered_json allan_json(const AllanRun& run) {
  nlohmann::ordered_json j;
  j["format"] = "imucal.allan";
  j["version"] = 1;
  j["source"] = run.source;
  if (!run.sensor_id.empty()) j["sensor_id"] = run.sensor_id;
  j["data_type"] = run.data_type;
  j["tau0"] = run.tau0;
  j["rate_hz"] = 1.0 / run.tau0;
  j["taus"] = run.taus;
  j["deviations"] = nlohmann::ordered_json::array();
  for (Deviation d : run.deviations) j["deviations"].push_back(name(d));
  j["axes"] = nlohmann::ordered_json::object();
  for (const AxisResult& a : run.axes) {
    nlohmann::ordered_json ax;
    const SensorKind kind = kind_of_axis(a.axis);
    ax["unit"] = rate_unit(kind);
    ax["tdev_unit"] = phase_unit(kind);
    ax["tau"] = nlohmann::ordered_json::array();
    for (std::size_t m : a.factors) ax["tau"].push_back(run.tau0 * static_cast<double>(m));
    for (std::size_t s = 0; s < a.series.size(); ++s) {
      const DeviationSeries& ser = a.series[s];
      nlohmann::ordered_json vals = nlohmann::ordered_json::array(), ns = nlohmann::ordered_json::array();
      for (const DevPoint& p : ser.points) {
        vals.push_back(number_or_null(p.value));
        ns.push_back(p.n);
      }
      ax[name(ser.deviation)] = vals;
      if (s == 0) ax["n"] = ns;
      ax[std::string("n_") + name(ser.deviation)] = ns;
    }
    j["axes"][a.axis] = ax;
    if (a.fit) {
      j["noise"][a.axis] = noise_json(a.fit->terms, kind, 1.0 / run.tau0);
      add_sigmas(j["noise"][a.axis], a.sigmas, kind);
      j["noise_fit"][a.axis] = fit_json(a);
      j["slope_readings"][a.axis] = readings_json(a.readings, kind);
    } else if (!a.fit_error.empty()) {
      j["noise_fit_failed"][a.axis] = a.fit_error;
    }
  }
  j["static_check"] = {{"static", !run.static_check.moving},
                       {"checked", strings(run.static_check.checked)},
                       {"findings", strings(run.static_check.findings)},
                       {"motion_allowed", run.motion_allowed}};
  return j;
}

std::string allan_csv(const AllanRun& run) {
  std::ostringstream out;
  out << "# imucal allan: " << run.source << ", data_type=" << run.data_type
      << ", tau0=" << format_number(run.tau0) << " s; deviations in the axis' rate unit "
      << "(rad/s, m/s^2), tdev in its phase unit (rad, m/s)\n";
  out << "axis,tau_s";
  for (Deviation d : run.deviations) out << ',' << name(d) << ",n_" << name(d);
  out << '\n';
  for (const AxisResult& a : run.axes) {
    for (std::size_t i = 0; i < a.factors.size(); ++i) {
      out << a.axis << ',' << format_number(run.tau0 * static_cast<double>(a.factors[i]));
      for (const DeviationSeries& s : a.series) {
        const DevPoint& p = s.points[i];
        out << ',';
        if (p.n > 0 && std::isfinite(p.value)) out << format_number(p.value);
        out << ',' << p.n;
      }
      out << '\n';
    }
  }
  return out.str();
}

namespace {

// One sensor's Kalibr pair: the largest over its fitted axes, a pinned term replaced by its bound.
struct KalibrPair {
  double white = -1.0, walk = -1.0;
  std::vector<std::string> white_bounds, walk_bounds;  // axes that gave a bound
  bool walk_is_bound = false;                          // the written random walk is a bound
};

void add_axis(KalibrPair& k, const AxisResult& a) {
  const NoiseFit& f = *a.fit;
  double n = f.terms.white;
  if (n == 0.0 && a.readings.white) {
    n = a.readings.white->value;
    k.white_bounds.push_back(a.axis);
  }
  double rw = f.terms.random_walk;
  const bool bound = rw == 0.0;
  if (bound) {
    const AllanCurvePoint& last = f.last_used();
    rw = std::sqrt(last.avar * 3.0 / last.tau);
    k.walk_bounds.push_back(a.axis + " (tau " + format_number(last.tau) + " s)");
  }
  k.white = std::max(k.white, n);
  if (rw > k.walk) {
    k.walk = rw;
    k.walk_is_bound = bound;
  }
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

void bound_comments(std::ostringstream& y, const char* sensor, const KalibrPair& k) {
  if (!k.walk_bounds.empty()) {
    y << "# " << sensor << "_random_walk: the fit pinned K at 0 on " << joined(k.walk_bounds)
      << "; never 0 here (a filter would\n# treat the bias as constant): the bound from the longest tau,"
      << " K <= sigma(tau) sqrt(3 / tau), is used there.\n";
  }
  if (!k.white_bounds.empty()) {
    y << "# " << sensor << "_noise_density: the fit pinned N at 0 on " << joined(k.white_bounds)
      << "; the IEEE 952 -1/2 line reading (a bound) is used there.\n";
  }
}

}  // namespace

std::string kalibr_yaml(const AllanRun& run) {
  KalibrPair gyro, accel;
  for (const AxisResult& a : run.axes) {
    if (!a.fit) continue;
    const SensorKind k = kind_of_axis(a.axis);
    if (k == SensorKind::gyro) add_axis(gyro, a);
    if (k == SensorKind::accel) add_axis(accel, a);
  }
  if (gyro.white < 0 && accel.white < 0) {
    throw InputError("--kalibr: needs a noise fit of gyro (gx gy gz) or accel (ax ay az) axes");
  }
  std::ostringstream y;
  y << "# Kalibr IMU noise model (continuous time), from imucal allan on " << run.source << "\n"
    << "# Each value is the largest of the sensor's axes, fitted by the IEEE Std 952 five-term\n"
    << "# model (weighted non-negative least squares on the overlapping Allan variance).\n";
  if (accel.white >= 0) bound_comments(y, "accelerometer", accel);
  if (gyro.white >= 0) bound_comments(y, "gyroscope", gyro);
  y << "rostopic: /imu0\n";
  if (accel.white >= 0) {
    y << "accelerometer_noise_density: " << format_number(accel.white) << "  # m/s^2/sqrt(Hz) (VRW)\n"
      << "accelerometer_random_walk: " << format_number(accel.walk) << "  # m/s^3/sqrt(Hz)"
      << (accel.walk_is_bound ? " (bound from the longest tau)" : "") << "\n";
  }
  if (gyro.white >= 0) {
    y << "gyroscope_noise_density: " << format_number(gyro.white) << "  # rad/s/sqrt(Hz) (ARW)\n"
      << "gyroscope_random_walk: " << format_number(gyro.walk) << "  # rad/s^2/sqrt(Hz)"
      << (gyro.walk_is_bound ? " (bound from the longest tau)" : "") << "\n";
  }
  y << "update_rate: " << format_number(1.0 / run.tau0) << "  # Hz\n";
  return y.str();
}

}  // namespace imucal::host::noise
