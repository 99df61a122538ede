// The oracle correction of a simulated recording (docs/evaluation.md): the correction that knows the
// simulator's true deterministic errors, taken from the recording's `imu_spec` metadata
// (docs/imu-spec.md). With D the simulator's deterministic model (sim::deterministic_output: M, b,
// G, the quadratic scale terms and the temperature terms at the sample's `temp`),
//   gyro_oracle  = true_w + M_g^-1 (y_g - D_g(true_w, true_f, temp))      rad/s
//   accel_oracle = true_f + M_a^-1 (y_a - D_a(true_f, temp))              m/s^2
// so what is left is exactly the noise the simulator added (white, flicker, random walk,
// quantisation), mapped back through M^-1 the way an exact inverse of D would map it (to first
// order; the quadratic terms change that gain by < 0.3 % at the rates simulated). No correction
// can do better on average: this is the floor the networks are judged against. A sample the
// simulator clipped at its range keeps the clipping in its oracle error (no correction can undo it).
#pragma once

#include "io/recording.hpp"

namespace imucal::host::eval {

// A copy of `simulated` with gx..az replaced by the oracle's values. Throws InputError naming the
// recording when it has no imu_spec metadata, lacks the truth or temp columns, or was corrected
// already (metadata corrected=true, apply/provenance.hpp).
Recording oracle_correction(const Recording& simulated);

}  // namespace imucal::host::eval
