// Stochastic error terms of one sensor axis, per sample k at rate fs (dt = 1/fs), SI units
// (rad/s for the gyro, m/s^2 for the accelerometer). PSDs are two-sided, as in thesis Eq. 2.10 and
// IEEE Std 952:
//   white (ARW / VRW), density N:      S(f) = N^2            per-sample sigma = N sqrt(fs)
//   flicker (bias instability), B:     S(f) = B^2 / (2 pi f)  Allan floor sigma = 0.664 B
//   rate random walk, K:               S(f) = K^2 / (2 pi f)^2, bias_{k+1} = bias_k + K sqrt(dt) w_k
// Flicker is a sum of first-order Gauss-Markov processes with log-spaced correlation times
// tau_i = tau_min * 10^(i / poles_per_decade) <= tau_max, each of equal variance
//   sigma_i^2 = B^2 ln(r) / pi,  r = 10^(1 / poles_per_decade)
// (a Lorentzian 2 sigma^2 tau / (1 + (2 pi f tau)^2) per pole; their sum approximates B^2/(2 pi f)
// for 1/(2 pi tau_max) << f << 1/(2 pi tau_min)). x_{k+1} = phi x_k + sigma_i sqrt(1 - phi^2) w,
// phi = exp(-dt / tau_i), started from the stationary distribution. The random walk starts at 0.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/gaussian_rng.hpp"

namespace imucal::host::sim {

struct FlickerBand {
  // 10^-2.5 s .. 100 s: the flicker reaches 50 Hz, past the mpu6050-class gyro's white/flicker
  // crossing (2 s), so the curve below it holds the 1/f the fit's model assumes; 10 poles.
  double tau_min_s = 0.0031622776601683794;
  double tau_max_s = 100.0;
  double poles_per_decade = 2.0;
};

class FlickerNoise {
 public:
  FlickerNoise(double b, const FlickerBand& band, double rate_hz, GaussianRng rng);
  double next();
  std::size_t poles() const { return phi_.size(); }
  static std::vector<double> correlation_times(const FlickerBand& band);
  // tau_max of the continuum of noise/flicker_band_kernel.hpp with the same zero-frequency level
  // (sum 2 sigma_i^2 tau_i = 2 h tau_max, sigma_i^2 = h ln r): ln(r) sum tau_i, about
  // tau_top ln(r) r / (r - 1) (tau_top the longest pole, r the pole ratio: 1.68 tau_top at 2 per
  // decade); s.
  static double continuum_band_end(const FlickerBand& band);

 private:
  std::vector<double> phi_, drive_, state_;
  GaussianRng rng_;
};

struct AxisNoiseParams {
  double white_density = 0.0;     // N, unit/sqrt(Hz)
  double bias_instability = 0.0;  // B, unit
  FlickerBand band;
  double rate_random_walk = 0.0;  // K, unit/s/sqrt(Hz) = unit/sqrt(s)
};

// white + flicker + random walk of one axis; each term has its own stream.
class AxisNoise {
 public:
  AxisNoise(const AxisNoiseParams& p, double rate_hz, std::uint64_t seed, std::uint64_t stream_base);
  double next();

 private:
  double white_sigma_, walk_step_, walk_ = 0.0;
  GaussianRng white_rng_, walk_rng_;
  FlickerNoise flicker_;
  bool has_flicker_;
};

}  // namespace imucal::host::sim
