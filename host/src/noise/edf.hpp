// Equivalent degrees of freedom (edf) of the overlapping Allan variance and its confidence
// interval. Howe, Allan & Barnes (1981) empirical formulas, as tabulated in NIST SP 1065
// (Riley), Table 5, for N phase points and averaging factor m, by power-law noise type alpha
// (S_y(f) ~ f^alpha):
//   alpha  2 white PM   (quantisation Q): edf = (N+1)(N-2m) / (2(N-m))
//   alpha  1 flicker PM:                  edf = exp(sqrt(ln((N-1)/(2m)) ln((2m+1)(N-1)/4)))
//   alpha  0 white FM   (white N):        edf = (3(N-1)/(2m) - 2(N-2)/N) 4m^2 / (4m^2 + 5)
//   alpha -1 flicker FM (bias inst. B):   edf = 2(N-2)^2 / (2.3N - 4.9) for m = 1,
//                                               5N^2 / (4m(N+3m)) otherwise
//   alpha -2 random-walk FM (K, and the ramp R): edf = (N-2)/m ((N-1)^2 - 3m(N-1) + 4m^2) / (N-3)^2
// An Allan variance estimate s^2 with edf nu has nu s^2 / sigma^2 ~ chi^2(nu), so its relative
// error has variance 2 / nu (the weight of a point in the noise fit is nu / 2) and the interval of
// the deviation at confidence c is
//   [s sqrt(nu / chi2_q((1+c)/2, nu)), s sqrt(nu / chi2_q((1-c)/2, nu))]   (SP 1065 Eq. 45).
// The noise type at a tau is the dominant term of the five-term model there (noise_fit.hpp).
#pragma once

#include <cstddef>

#include "noise/noise_fit.hpp"

namespace imucal::host::noise {

constexpr double kOneSigmaConfidence = 0.682689492137085897;  // erf(1/sqrt 2)

// Howe's edf of OADEV; alpha in {2, 1, 0, -1, -2} (others are treated as 0). Never below 1.
double oadev_edf(std::size_t n_phase, std::size_t m, int alpha);

// The alpha of the term of `t` that contributes most to the Allan variance at tau
// (Q -> 2, N -> 0, B -> -1, K and R -> -2); 0 when every term is zero.
int dominant_alpha(const NoiseTerms& t, double tau);

struct Interval {
  double lo = 0.0, hi = 0.0;
};

// Interval of a deviation s (not variance) with edf nu at confidence c (default 68.3 %).
Interval deviation_interval(double s, double nu, double confidence = kOneSigmaConfidence);

}  // namespace imucal::host::noise
