#include "sim/sensor_chain.hpp"

#include <algorithm>
#include <cmath>

namespace imucal::host::sim {
namespace {

double quantise_and_clip(double v, double lsb, double range) {
  if (lsb > 0.0) v = std::nearbyint(v / lsb) * lsb;
  if (range > 0.0) v = std::clamp(v, -range, range);
  return v;
}

}  // namespace

std::uint64_t noise_seed(std::uint64_t seed, const std::string& scenario) {
  std::uint64_t name_hash = 0xcbf29ce484222325ULL;
  for (unsigned char c : scenario) name_hash = (name_hash ^ c) * 0x100000001b3ULL;
  return seed ^ name_hash;
}

SensorChain::SensorChain(const ImuSpec& spec, const std::string& scenario, std::uint64_t seed,
                         const ScenarioOptions& opt)
    : spec_(spec),
      model_(spec),
      noise_(opt.noise),
      lsb_g_(opt.noise ? spec.gyro.lsb() : 0.0),
      lsb_a_(opt.noise ? spec.accel.lsb() : 0.0) {
  const std::uint64_t ns = noise_seed(seed, scenario);
  for (int i = 0; i < 3; ++i) {
    gyro_noise_.emplace_back(spec.gyro.noise(), spec.rate_hz, ns, 100 + 10 * i);
    accel_noise_.emplace_back(spec.accel.noise(), spec.rate_hz, ns, 200 + 10 * i);
  }
  if (opt.sensor_filter_hz != 0.0) filters_.assign(6, SensorFilter(opt.sensor_filter_hz, spec.rate_hz));
}

void SensorChain::next(const double w[3], const double f[3], double& t, double& temp, double out[6]) {
  t = static_cast<double>(k_++) / spec_.rate_hz;
  temp = spec_.temperature.at(t);
  double yg[3], ya[3];
  model_.output(w, f, temp, yg, ya);
  for (int i = 0; i < 3; ++i) {
    if (noise_) {
      yg[i] += gyro_noise_[i].next();
      ya[i] += accel_noise_[i].next();
    }
    if (!filters_.empty()) {
      yg[i] = filters_[i].next(yg[i]);
      ya[i] = filters_[3 + i].next(ya[i]);
    }
    out[i] = quantise_and_clip(yg[i], lsb_g_, spec_.gyro.range);
    out[3 + i] = quantise_and_clip(ya[i], lsb_a_, spec_.accel.range);
  }
}

SampleDrops::SampleDrops(const ScenarioOptions& opt, std::uint64_t noise_seed)
    : opt_(opt), rng_(opt.drop_seed != 0 ? opt.drop_seed : noise_seed, 0xD209ULL) {}

bool SampleDrops::keep(double t) {
  bool keep = true;
  if (opt_.drop_fraction > 0.0 && rng_.uniform_open() < opt_.drop_fraction) keep = false;
  for (const auto& [start, length] : opt_.drop_gaps) {
    if (t >= start && t < start + length) keep = false;
  }
  return keep;
}

}  // namespace imucal::host::sim
