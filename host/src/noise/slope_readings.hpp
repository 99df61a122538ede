// The IEEE Std 952-1997 (Annex C) graphical readings of an overlapping Allan deviation curve,
// reported beside the five-term fit as a check that needs no model:
//   N  the -1/2 line tangent to the curve from below, read at tau = 1 s:
//      N = sigma_i sqrt(tau_i) at the tangent point    (u/sqrt(Hz); sigma^2 tau >= N^2 everywhere)
//   B  the flat minimum: B = sigma_i / sqrt(2 ln2 / pi) = sigma_min / 0.664 at the minimum    (u)
//   K  the +1/2 line tangent to the curve from below at and beyond the minimum, read at tau = 3 s:
//      K = sigma_i sqrt(3 / tau_i) at that tangent point   (u/s/sqrt(Hz))
// The tangent points and the minimum are located on the fitted model (argmin of model sigma^2 tau,
// sigma^2, sigma^2 / tau over the fitted taus; of those within 2 % of the optimum, the shortest
// tau, i.e. the most clusters): a minimum over the noisy estimates themselves would pick the
// luckiest low one (a bias where the floor rests on few clusters). The value read there is the
// measured deviation, not the model.
// Every term of the model only adds variance, so each reading is an upper bound of its term; it
// is close to the term where the curve really has that slope. `on_slope` says whether it does:
// the local log-log slope at the reading's tau (least squares over the points within a factor 2)
// is within 0.1 of -1/2 (N), 0 (B) or +1/2 (K, 0.15), and the slope's own 1-sigma (from the
// points' edf) is within that tolerance too: a slope the few clusters of a long tau cannot resolve
// does not make a reading the term. Otherwise the reading is only a bound (for
// B: the curve still falls at the longest tau; for K: no +1/2 rise, the line through the longest
// tau point bounds K).
// Confidence interval at 68.3 %: chi-squared with the point's edf, the exact edf of the fitted
// model at that tau (model_edf.hpp; the line's type - white FM for N, flicker FM for B,
// random-walk FM for K, edf.hpp - only when the point carries none), scaled like the reading.
// With a flicker band that ends (noise_fit.hpp) the minimum lies past the end and the B reading is
// below B: it bounds the flicker's Allan level there, not B. Where the curve is not on the line's slope the
// interval is the deviation's, not the term's (allan_report.hpp: interval_of). Only the fitted points
// (`used`: outside the filter region) are read.
#pragma once

#include <optional>
#include <string>

#include "noise/noise_fit.hpp"

namespace imucal::host::noise {

struct SlopeReading {
  double value = 0.0;  // the term, SI (see above)
  double lo = 0.0;     // 68.3 % interval
  double hi = 0.0;
  double tau = 0.0;             // s, the point it was read at
  double edf = 0.0;             // of that point
  double slope = 0.0;           // local d ln sigma / d ln tau there
  double slope_sigma = 0.0;     // its 1-sigma from the points' edf (+inf: not known)
  bool slope_resolved = false;  // slope_sigma is within the line's tolerance
  bool on_slope = false;        // the curve has the line's slope there (else: an upper bound only)
};

struct SlopeReadings {
  std::optional<SlopeReading> white, bias_instability, random_walk;
};

// Throws nothing; an empty reading when fewer than 3 fitted points exist.
SlopeReadings slope_readings(const NoiseFit& fit);

}  // namespace imucal::host::noise
