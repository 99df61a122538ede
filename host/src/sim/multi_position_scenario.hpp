// A hand-held multi-position session (Tedaldi et al. 2014) for round-trip tests of
// calib/multi_position.hpp: an initial static hold, then `poses` orientations (the six cardinal
// ones and tilted ones spread over the sphere, fixed by the seed), each held `hold_s`, with smooth
// single-axis turns between them (plus `extra_turns` full turns about the same axis). Motion per turn: q(t) =
// q_i (x) exp(axis theta(t) / 2), axis fixed in the body, theta' = (a / T)(1 - cos 2 pi t / T), so the body
// rate is axis theta'(t). True specific force f^b = R(q)^T [0, 0, g]; the Earth's rate is left out (the
// method ignores it). Measured = spec error model (imu_spec.hpp: M w + G f + b, M f + b, plus the quadratic
// and temperature terms at T = spec.temperature.at(t) when non-zero) + the spec's noise, quantised. Columns
// t,gx..az and true_gx..true_az (s, rad/s, m/s^2); metadata init_static_s.
#pragma once

#include <cstdint>

#include "io/recording.hpp"
#include "sim/imu_spec.hpp"

namespace imucal::host::sim {

struct MultiPositionScenario {
  double init_static_s = 30.0;
  int poses = 30;
  double hold_s = 4.0;
  double turn_s = 2.5;
  int extra_turns = 0;  // full turns added to each motion (about its axis): more gyro scale signal
  bool noise = true;
};

Recording simulate_multi_position(const ImuSpec& spec, std::uint64_t seed,
                                  const MultiPositionScenario& opt = {});

}  // namespace imucal::host::sim
