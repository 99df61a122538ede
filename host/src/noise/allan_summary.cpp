// Console summary of an Allan run; see allan_summary.hpp.
#include "noise/allan_summary.hpp"

#include <cstdio>
#include <sstream>

#include "io/recording.hpp"
#include "noise/fit_checks.hpp"
#include "noise/noise_units.hpp"

namespace imucal::host::noise {
namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// A term's value with its 1-sigma (term_sigma.hpp) in customary units f and unit u:
//   "v +- s u" | "v u (within 1 sigma of 0; 1-sigma bound b)" | "0 u (pinned at 0; 1-sigma bound b)".
std::string value_text(double fit, const TermSigma* s, double f, const char* unit) {
  std::string t = num(fit * f);
  if (s && fit > 0.0 && s->sigma > 0.0) return t + " +- " + num(s->sigma * f) + " " + unit;
  t += std::string(" ") + unit;
  const std::string bound = s && s->bound > 0.0 ? "; 1-sigma bound " + num(s->bound * f) : "";
  if (fit == 0.0) return t + " (pinned at 0" + bound + ")";
  return bound.empty() ? t : t + " (within 1 sigma of 0" + bound + ")";
}

void term_line(std::ostringstream& o, const char* label, double fit, const TermSigma* sigma,
               const std::optional<SlopeReading>& r, NoiseTerm term, SensorKind kind, const char* line) {
  const TermUnits u = term_units(term, kind);
  const double f = u.customary_factor;
  o << "    " << label << " fit " << value_text(fit, sigma, f, u.customary);
  if (r) {
    o << "; IEEE 952 " << line << ": " << (r->on_slope ? "" : "<= ") << num(r->value * f) << " ["
      << num(r->lo * f) << ", " << num(r->hi * f) << "] " << u.customary << " at tau " << num(r->tau)
      << " s (edf " << num(r->edf);
    if (!r->on_slope) {
      o << ", slope " << num(r->slope);
      if (r->slope_resolved)
        o << ": not the line's";
      else
        o << " +- " << num(r->slope_sigma) << ": too few clusters to resolve it";
      o << "; a bound, the interval is the deviation's";
    }
    o << ")";
  }
  o << "\n";
}

}  // namespace

std::string allan_summary(const AllanRun& run) {
  std::ostringstream o;
  std::string checked;
  for (const auto& c : run.static_check.checked) checked += (checked.empty() ? "" : ", ") + c;
  o << "imucal allan: " << run.source << ", tau0 " << num(run.tau0) << " s; static check ("
    << (checked.empty() ? "nothing to check" : checked)
    << "): " << (run.static_check.moving ? "MOTION (allowed by --allow-motion)" : "static") << "\n";
  for (const AxisResult& a : run.axes) {
    if (!a.fit) {
      if (!a.fit_error.empty()) o << a.axis << ": no noise fit: " << a.fit_error << "\n";
      continue;
    }
    const NoiseFit& f = *a.fit;
    const SensorKind kind = kind_of_axis(a.axis);
    o << a.axis << ": fit over tau " << num(f.first_used().tau) << " .. " << num(f.last_used().tau) << " s ("
      << f.used_points() << " points, edf-weighted";
    if (f.tau_cut > 0.0) o << "; taus below " << num(f.tau_cut) << " s left out: " << f.cut_reason;
    o << "), rms relative residual " << num(100.0 * f.rms_rel_residual) << " %";
    if (a.sigmas && a.sigmas->dof > 0)
      o << ", chi2/dof " << num(a.sigmas->chi2 / static_cast<double>(a.sigmas->dof))
        << " (correlated points)";
    o << "\n";
    const NoiseTermSigmas* s = a.sigmas ? &*a.sigmas : nullptr;
    term_line(o, "N", f.terms.white, s ? &s->white : nullptr, a.readings.white, NoiseTerm::white, kind,
              "-1/2 line at 1 s");
    term_line(o, "B", f.terms.bias_instability, s ? &s->bias_instability : nullptr,
              a.readings.bias_instability, NoiseTerm::bias_instability, kind, "flat minimum / 0.664");
    if (f.terms.flicker_band_end > 0.0) {
      o << "    flicker band ends near " << num(f.terms.flicker_band_end) << " s"
        << (s && s->band_end_factor > 0.0
                ? " (1-sigma " + num(f.terms.flicker_band_end / s->band_end_factor) + " .. " +
                      num(f.terms.flicker_band_end * s->band_end_factor) + " s;"
                : " (")
        << " the longest end the curve allows: " << num(f.flicker_band_end_upper)
        << " s; B is the floor before it)";
      if (kind != SensorKind::generic) {
        o << "; for calibrate --method lsq: --noise-from this JSON, or --"
          << (kind == SensorKind::gyro ? "gyro" : "accel")
          << "-flicker-tau-max the largest of the axes' ends (this one " << num(f.terms.flicker_band_end)
          << ")";
      }
      o << "\n";
    } else if (f.band_searched) {
      o << "    flicker band end: none seen up to tau " << num(f.last_used().tau)
        << " s (a longer record shows where it ends)\n";
    }
    term_line(o, "K", f.terms.random_walk, s ? &s->random_walk : nullptr, a.readings.random_walk,
              NoiseTerm::random_walk, kind, "+1/2 line at 3 s");
    const TermUnits q = term_units(NoiseTerm::quantization, kind), r = term_units(NoiseTerm::ramp, kind);
    o << "    Q fit "
      << value_text(f.terms.quantization, s ? &s->quantization : nullptr, q.customary_factor, q.customary)
      << ", R fit " << value_text(f.terms.ramp, s ? &s->ramp : nullptr, r.customary_factor, r.customary)
      << "\n";
    if (s == nullptr)
      o << "    (no 1-sigma for the terms: the linearised fit is singular, or the model has no variance at a "
           "tau)\n";
  }
  return o.str();
}

}  // namespace imucal::host::noise
