// A simulated alignment case shared by align_clock_test and bench/align_bench: the `dynamic`
// scenario (random motion per seed) through the IMU error model at 200 Hz, and a reference on its
// own clock (align/simulated_reference.hpp) drawn per seed: offset U(-10, 10) s, skew
// U(-200, 200) ppm, rate U(50, 400) Hz, sampling jitter U(0, 0.2) periods, gyro noise
// U(0.002, 0.01) rad/s, starting U(2, 20) s after the IMU and ending U(1, 10) s before it.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "align/align_recording.hpp"
#include "align/reference_series.hpp"
#include "align/simulated_reference.hpp"
#include "sim/imu_spec.hpp"
#include "sim/simulate.hpp"

namespace align_sim {

struct Case {
  imucal::host::Recording imu;  // with the simulator's truth
  imucal::host::align::SimulatedClock clock;
  std::string reference_path;
};

// duration_scale: the dynamic scenario's (1 = 440 s; 4.09 = 30 min).
inline Case make_case(std::uint64_t seed, double duration_scale, const std::string& dir,
                      bool with_accel = false) {
  using namespace imucal::host;
  sim::ScenarioOptions so;
  so.duration_scale = duration_scale;
  so.motion_seed = seed;
  Case c;
  c.imu = sim::simulate(sim::xsens_mti_g710(), "dynamic", seed, so);
  std::mt19937_64 g(seed * 7919 + 17);
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); };
  c.clock.offset_s = u(-10.0, 10.0);
  c.clock.skew = u(-200.0, 200.0) * 1e-6;
  c.clock.rate_hz = u(50.0, 400.0);
  c.clock.jitter_s = u(0.0, 0.2) / c.clock.rate_hz;
  c.clock.noise = u(0.002, 0.01);
  c.clock.accel_noise = 0.01;
  c.clock.start_trim = u(2.0, 20.0);
  c.clock.end_trim = u(1.0, 10.0);
  c.clock.with_accel = with_accel;
  c.clock.seed = seed + 1000;
  c.reference_path = dir + "/reference_" + std::to_string(seed) + ".csv";
  write_csv(c.reference_path, align::simulated_reference(c.imu, c.clock));
  return c;
}

struct Errors {
  double offset_s, offset_mid_s, skew_ppm, offset_sigma_s, skew_sigma_ppm;
};

inline Errors errors(const imucal::host::align::AlignResult& r, const Case& c) {
  const double t_mid = static_cast<double>(r.t_mid_s);
  const double true_mid = c.clock.offset_s + c.clock.skew * t_mid;
  return {static_cast<double>(r.offset_s) - c.clock.offset_s, static_cast<double>(r.offset_mid_s) - true_mid,
          r.skew_ppm - c.clock.skew * 1e6, r.offset_sigma_s, r.skew_sigma_ppm};
}

// The IMU as a user would give it: the recording without its truth columns.
inline imucal::host::Recording without_truth(const imucal::host::Recording& rec) {
  imucal::host::Recording r = rec;
  for (const char* n : {"true_gx", "true_gy", "true_gz", "true_ax", "true_ay", "true_az", "true_heading"}) {
    r.numeric.erase(n);
    r.column_order.erase(std::remove(r.column_order.begin(), r.column_order.end(), n), r.column_order.end());
  }
  return r;
}

}  // namespace align_sim
