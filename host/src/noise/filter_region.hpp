// The short taus a noise fit must leave out because the sensor's low-pass filter (anti-aliasing,
// a MEMS part's digital low-pass) acts there. White rate noise of density N through a low-pass of
// bandwidth F has, for tau >> 1/F,
//   sigma^2(tau) = N^2 / tau - c N^2 / (F tau^2),   c = (3 / (2 pi^2)) F int_0^inf (1 - |H(f)|^2) / f^2 df
// (sin^4 averaged to 3/8 above the filter; c = 3 / (4 sqrt(2) pi) = 0.169 for a 2nd-order
// Butterworth, |H|^2 = 1 / (1 + (f/F)^4)), i.e. a NEGATIVE 1/tau^2 term
// that the five-term model (quantisation is +3 Q^2 / tau^2) cannot represent: the fit would pull N
// down. With h(tau) = sigma^2 tau (N^2 on the white-noise line) the deficit is 1 - h / N^2 =
// c / (F tau), about 1.7 % at tau = 10/F (0.85 % in the deviation) and falling as 1/tau.
// The cut, first match wins:
//   --fit-tau-min S     taus below S are left out (0: none)
//   --filter-hz F       taus below kFilterTauFactor / F = 10 / F are left out
//   detected            g = d ln h / d ln tau over an octave, from the shortest tau. Every term of
//                       the model makes g grow with tau (Q: from below 0 towards 0; B, K, R:
//                       towards 1, 2, 3); a low-pass makes it FALL (from ~3 deep inside the band,
//                       as c / (F tau) beyond it). When g starts above 0.1 and falls by more than
//                       0.1 to its first minimum at tau_q (each step down by more than 0.02),
//                       taus below 4 tau_q are left out (the deficit at tau_q is a few %, at
//                       4 tau_q about a quarter of that). A curve with no falling start (white,
//                       quantisation, bias instability from the first tau) is fitted whole.
// A cut that would leave fewer than 8 points is not applied (the fit then takes every tau, and
// `FitCut::note` says why).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "noise/noise_fit.hpp"

namespace imucal::host::noise {

constexpr double kFilterTauFactor = 10.0;

struct FitCut {
  double tau_cut = 0.0;  // s; points with tau < tau_cut are not fitted (0: none)
  std::string reason;    // "" | "--fit-tau-min" | "--filter-hz" | "detected"
  std::string note;      // why a cut was not applied, or what was detected ("" if nothing)
};

// points: ascending tau, avar > 0.
FitCut fit_cut(const std::vector<AllanCurvePoint>& points, const FitRange& range);

}  // namespace imucal::host::noise
