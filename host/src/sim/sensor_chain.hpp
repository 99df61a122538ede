// The simulated IMU's per-sample path (simulate.hpp), one sample at a time in order k = 0, 1, ...:
//   t_k = k / rate_hz, T_k = spec.temperature.at(t_k)
//   gyro  = clip(round_lsb(L_g(D_g(w, f, T_k) + n_g(k))))
//   accel = clip(round_lsb(L_a(D_a(f, T_k) + n_a(k))))     (rad/s, m/s^2)
// D = deterministic_errors.hpp, n = noise.hpp (white + flicker + random walk, one stream per axis,
// seeded by noise_seed()), L = the sensor's low-pass (sensor_filter.hpp) when
// ScenarioOptions::sensor_filter_hz > 0, round_lsb / clip = the spec's LSB and range (no noise:
// neither noise nor rounding). Its state (noise streams, filters) advances one sample per call, so
// the same sequence of calls gives the same outputs whether the samples are kept or streamed.
// SampleDrops below: which samples a logger with the drop defects loses.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/deterministic_errors.hpp"
#include "sim/gaussian_rng.hpp"
#include "sim/imu_spec.hpp"
#include "sim/noise.hpp"
#include "sim/scenarios.hpp"
#include "sim/sensor_filter.hpp"

namespace imucal::host::sim {

// seed ^ FNV-1a 64 of the scenario's name: recordings of different scenarios never share a noise
// realisation, even with the same --seed.
std::uint64_t noise_seed(std::uint64_t seed, const std::string& scenario);

class SensorChain {
 public:
  SensorChain(const ImuSpec& spec, const std::string& scenario, std::uint64_t seed,
              const ScenarioOptions& opt);
  // Sample k (the next one): true rate w (rad/s) and specific force f (m/s^2) in; t_k (s), T_k (deg C)
  // and the six outputs gx gy gz (rad/s) ax ay az (m/s^2) out.
  void next(const double w[3], const double f[3], double& t, double& temp, double out[6]);

 private:
  const ImuSpec& spec_;
  DeterministicErrors model_;
  bool noise_;
  std::vector<AxisNoise> gyro_noise_, accel_noise_;
  std::vector<SensorFilter> filters_;  // gx gy gz ax ay az
  double lsb_g_, lsb_a_;
  std::size_t k_ = 0;
};

// The recording defects' drop rule (ScenarioOptions::drop_fraction, drop_gaps), sample by sample in
// order k = 0, 1, ...: sample k is dropped with probability drop_fraction (its own stream, seeded by
// drop_seed, or by the noise seed when that is 0) or when t_k lies in a gap [start, start + length).
class SampleDrops {
 public:
  SampleDrops(const ScenarioOptions& opt, std::uint64_t noise_seed);
  bool keep(double t);  // the next sample's fate, t = t_k in s

 private:
  const ScenarioOptions& opt_;
  GaussianRng rng_;
};

}  // namespace imucal::host::sim
