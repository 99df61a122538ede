// The test protocol of a simulated scenario (`imucal.protocol` v1, docs/protocol.md): what a bench
// operator would write down for the same run, so that `imucal truth` can rebuild the truth of a
// recording written without its true_* columns (`imucal simulate --protocol-out P.json --no-truth`).
//   six-position   static z_up z_down x_up x_down y_up y_down, 120 k s each
//   rate-test      per axis a = x, y, z: static a_up 60 k s; rate holds about +a at -1, +1, -1, +1,
//                  -1 rad/s (45, 90, 90, 90, 45 k s); static a_up 60 k s
//   step-rates     static a_up 10 k s; each level w: a rate hold about +a at w rad/s (static a_up
//                  when w = 0), 120 k s; static a_up 10 k s
//   heading-steps  static z_up, then 36 x (heading step +10 deg, static z_up), 120 k s each
//   static         static z_up (--duration)
// k = --duration-scale. Site: the spec's latitude, gravity and rig heading. `dynamic` has no
// protocol (no steady segment): InputError.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "io/recording.hpp"
#include "sim/imu_spec.hpp"
#include "sim/scenarios.hpp"

namespace imucal::host::sim {

nlohmann::json scenario_protocol(const ImuSpec& spec, const std::string& scenario, const ScenarioOptions& o);

// What `simulate --protocol-out P.json --no-truth` adds, prepared before the recording is
// written (so a scenario without a protocol fails first); simulate_to_files() leaves the true_*
// columns out of the streamed csv and writes the protocol beside it (simulate_to_files.hpp).
struct ExtraOutputs {
  std::string protocol_path;  // "" = none
  nlohmann::json protocol;
  bool no_truth = false;
};
ExtraOutputs extra_outputs(const ImuSpec& spec, const std::string& scenario, const ScenarioOptions& o,
                           const std::string& protocol_path, bool no_truth);

// The recording without its true_* columns (true_gx..true_az, true_heading, true_temp).
Recording without_truth(Recording rec);

}  // namespace imucal::host::sim
