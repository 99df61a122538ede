// The five-term noise model of IEEE Std 952-1997 (Annex C) on the Allan VARIANCE of rate data
// (u = the rate unit: rad/s for a gyro, m/s^2 for an accelerometer), tau in s:
//   sigma^2(tau) = 3 Q^2 / tau^2           quantisation, Q in u*s (rad, m/s)
//                + N^2 / tau               white rate noise (ARW / VRW), N in u/sqrt(Hz)
//                + (2 ln2 / pi) B^2        bias instability, B in u; the Allan deviation floor is
//                                          sqrt(2 ln2 / pi) B = 0.664 B
//                + K^2 tau / 3             rate random walk, K in u/s/sqrt(Hz) = u/sqrt(s)
//                + R^2 tau^2 / 2           rate ramp, R in u/s
// The coefficients c = (3Q^2, N^2, 0.4413 B^2, K^2/3, R^2/2) >= 0 are fitted to the overlapping
// Allan variance at ~10 factors per decade by non-negative least squares on the RELATIVE
// residual, each point weighted by its confidence: 1 / var(relative error of the variance
// estimate) = edf / 2, with edf Howe's equivalent degrees of freedom of OADEV for N phase points
// at factor m (edf.hpp) for the noise type that dominates the model at that tau (white FM in the
// first pass; a bias-instability floor resting on few clusters gets the small weight it
// deserves). The relative residual is taken against the observed variance in a first pass, then
// against the previous pass's model (3 more passes, iteratively reweighted, the edf re-chosen
// from each model), which avoids the low bias of dividing by the skewed chi-square observations.
// Terms that the data does not support come out exactly 0 ("pinned" at the bound).
// Where the flicker's band ends (FitRange::band_end): the B term becomes (2 ln2 / pi) B^2
// flicker_band_allan_ratio(tau, tau_max) (flicker_band_kernel.hpp) for tau_max on a grid of 10 per
// decade from max(4 x the shortest fitted tau, N^2 / (0.4413 B^2), where white noise meets the
// floor) to 10 x the longest, each a full fit scored by the chi-square deviance
// sum edf_i / 2 (s_i^2 / m_i + ln m_i) (edf of the fit without an end), refined by a golden-section search in
// ln tau_max; taken when it lowers the deviance by more than kFlickerBandEvidence and the deviance
// rises by kFlickerBandProfile again within the grid (an upper end exists). After the fit
// every point carries the exact edf of the fitted model (model_edf.hpp).
// Taus inside the sensor's filter bandwidth (filter_region.hpp: --filter-hz, --fit-tau-min, or
// detected from the short-tau points below the white-noise line) are kept in `points` but not
// fitted (used = false): a low-pass filter lowers the deviation there, which no term can model.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "noise/deviation.hpp"

namespace imucal::host::noise {

// 2 ln2 / pi: the B term's Allan variance is kBiasInstabilityFactor B^2 (its floor; the deviation's
// is sqrt of it, 0.664 B).
constexpr double kBiasInstabilityFactor = 2.0 * 0.69314718055994530942 / 3.14159265358979323846;

struct NoiseTerms {
  double quantization = 0.0;      // Q, u*s
  double white = 0.0;             // N, u/sqrt(Hz)
  double bias_instability = 0.0;  // B, u
  double random_walk = 0.0;       // K, u/s/sqrt(Hz)
  double ramp = 0.0;              // R, u/s
  // s: where the flicker's band ends (noise/flicker_band_kernel.hpp: a continuum of Gauss-Markov
  // processes up to this correlation time; its Allan variance is 0.655 of the floor at tau_max);
  // the B term is (2 ln2 / pi) B^2 flicker_band_allan_ratio(tau, tau_max). 0: no end seen, 1/f at
  // every tau.
  double flicker_band_end = 0.0;
};

struct AllanCurvePoint {
  double tau = 0.0;     // s
  double avar = 0.0;    // Allan variance, u^2
  std::size_t m = 0;    // averaging factor
  double weight = 0.0;  // 1 / var(relative error) = edf / 2
  double edf = 0.0;     // equivalent degrees of freedom (edf.hpp); 0 when not computed
  int alpha = 0;        // noise type the edf was taken for (edf.hpp)
  bool used = true;     // false: inside the filter region, not fitted
};

// Which short taus the fit leaves out (filter_region.hpp).
struct FitRange {
  double filter_hz = 0.0;   // the sensor's low-pass bandwidth, Hz (0: unknown)
  double tau_min_s = -1.0;  // explicit lower tau bound, s (< 0: none given; 0: fit every tau)
  bool detect = true;       // detect the filter region when neither is given
  bool band_end = true;     // look for where the flicker's band ends (false: the plain five terms)
};

// The deviance drop (chi-square, noise_fit.cpp) a band end must give over none to be taken, and the
// rise that bounds it from above. Overlapping points are correlated, so a drop is larger than an
// independent-points chi-square: on the simulator's 1/f flicker with no end inside 1 h and 4 h
// records, 90 % of the drops were below 4-11 and 0-8 % exceeded 15; with the band ending at 168 s,
// 4 h records took an end in 42-98 % and the upper end (+8) held the truth in all of them
// (bench/sigma_coverage --allan-only, docs/allan.md).
constexpr double kFlickerBandEvidence = 15.0;
constexpr double kFlickerBandProfile = 8.0;

struct NoiseFit {
  NoiseTerms terms;
  std::vector<AllanCurvePoint> points;  // every point of the grid; `used` ones were fitted
  double rms_rel_residual = 0.0;        // sqrt(sum w r^2 / sum w), r = model / avar - 1 (final, used points)
  std::size_t n_phase = 0;              // phase points of the record (0: fit_noise_points with given weights)
  double tau_cut = 0.0;                 // s: points below were not fitted (0: none left out)
  std::string cut_reason;               // "" | "--filter-hz" | "--fit-tau-min" | "detected"
  std::string cut_note;                 // what was detected, or why a cut was not applied ("")
  bool band_searched = false;           // a band end was looked for (band_end, B > 0)
  std::vector<double> band_grid, band_deviance;  // the searched ends (s) and each one's deviance minus
                                                 // the smallest (empty: not searched)
  std::vector<double> band_b;                    // B of the fit at each searched end (u)
  double unbanded_b = 0.0;                       // B of the fit with no end (u; set when searched)
  double unbanded_deviance = 0.0;                // its deviance minus the grid's smallest
  double band_evidence = 0.0;           // deviance drop of the best band end over none (0: not searched)
  double flicker_band_end_upper = 0.0;  // s: the longest band end within kFlickerBandProfile of the
                                        // best deviance (0: no band end taken)
  std::size_t used_points() const;
  const AllanCurvePoint& first_used() const;
  const AllanCurvePoint& last_used() const;
};

// Allan variance of the model at tau.
double model_avar(const NoiseTerms& t, double tau);

// Factors ~10 per decade below the OADEV bound (tau_grid.hpp), for a fit.
std::vector<std::size_t> fit_factors(std::size_t n_phase);

// Fits the five terms to OADEV of phase x (N points, tau0 s) over `range`. Throws InputError
// when fewer than 5 points are available (record too short, or a constant channel).
NoiseFit fit_noise(const std::vector<double>& x, double tau0, const FitRange& range = {});

// The same fit from OADEV already computed at fit_factors(n_phase) (oadev[k] at factor k of that
// list, as compute_at gives it), so a caller that needs OADEV at other factors too sweeps x once.
NoiseFit fit_noise_oadev(const std::vector<DevPoint>& oadev, std::size_t n_phase, double tau0,
                         const FitRange& range = {});

// Fits the `used` points. n_phase > 0: each pass weights a point by edf / 2 of the previous pass's
// dominant noise type (white FM first), and the fitted points then carry the model's exact edf
// (model_edf.hpp); n_phase = 0: the points' own weights throughout. band_search: also the band end.
NoiseFit fit_noise_points(std::vector<AllanCurvePoint> points, std::size_t n_phase = 0,
                          bool band_search = true);

}  // namespace imucal::host::noise
