#include "sim/noise.hpp"

#include <cmath>

namespace imucal::host::sim {

std::vector<double> FlickerNoise::correlation_times(const FlickerBand& band) {
  std::vector<double> taus;
  for (int i = 0;; ++i) {
    const double tau = band.tau_min_s * std::pow(10.0, i / band.poles_per_decade);
    if (tau > band.tau_max_s * (1.0 + 1e-9)) break;
    taus.push_back(tau);
  }
  return taus;
}

double FlickerNoise::continuum_band_end(const FlickerBand& band) {
  const std::vector<double> taus = correlation_times(band);
  if (taus.empty()) return 0.0;
  const double r = std::pow(10.0, 1.0 / band.poles_per_decade);
  // sum_i tau_i ln r over the poles (a geometric series; exact for the finite list).
  double sum = 0.0;
  for (double tau : taus) sum += tau;
  return sum * std::log(r);
}

FlickerNoise::FlickerNoise(double b, const FlickerBand& band, double rate_hz, GaussianRng rng) : rng_(rng) {
  if (!(b > 0.0)) return;
  const double sigma =
      b * std::sqrt(std::log(std::pow(10.0, 1.0 / band.poles_per_decade)) / 3.14159265358979323846);
  const double dt = 1.0 / rate_hz;
  for (double tau : correlation_times(band)) {
    const double phi = std::exp(-dt / tau);
    phi_.push_back(phi);
    drive_.push_back(sigma * std::sqrt(1.0 - phi * phi));
    state_.push_back(sigma * rng_.normal());  // stationary start
  }
}

double FlickerNoise::next() {
  double sum = 0.0;
  for (std::size_t i = 0; i < phi_.size(); ++i) {
    sum += state_[i];
    state_[i] = phi_[i] * state_[i] + drive_[i] * rng_.normal();
  }
  return sum;
}

AxisNoise::AxisNoise(const AxisNoiseParams& p, double rate_hz, std::uint64_t seed, std::uint64_t stream_base)
    : white_sigma_(p.white_density * std::sqrt(rate_hz)),
      walk_step_(p.rate_random_walk * std::sqrt(1.0 / rate_hz)),
      white_rng_(seed, stream_base + 0),
      walk_rng_(seed, stream_base + 2),
      flicker_(p.bias_instability, p.band, rate_hz, GaussianRng(seed, stream_base + 1)),
      has_flicker_(p.bias_instability > 0.0) {}

double AxisNoise::next() {
  double v = walk_;
  if (walk_step_ > 0.0) walk_ += walk_step_ * walk_rng_.normal();
  if (white_sigma_ > 0.0) v += white_sigma_ * white_rng_.normal();
  if (has_flicker_) v += flicker_.next();
  return v;
}

}  // namespace imucal::host::sim
