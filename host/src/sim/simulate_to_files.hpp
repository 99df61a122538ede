// `imucal simulate` behind its flags: the effective IMU spec (--imu's overrides on --preset, the
// default preset xsens-mti-g-710; imu_spec.hpp) and a simulated recording streamed to csv as it
// is made (simulate_stream.hpp: memory bounded whatever the duration), with the spec's true
// calibration as imucal.calibration JSON and the scenario's protocol when asked: every output goes
// to a temporary first (io/atomic_file.hpp) and they are renamed together once the last row is
// written, never one without the others; a failure or SIGINT/SIGTERM leaves none of them.
#pragma once

#include <cstdint>
#include <string>

#include "sim/imu_spec.hpp"
#include "sim/scenario_protocol.hpp"
#include "sim/scenarios.hpp"

namespace imucal::host::sim {

// `imu_path` empty: the preset alone (empty: xsens-mti-g-710); else load_imu_spec(imu_path, preset).
ImuSpec effective_imu_spec(const std::string& imu_path, const std::string& preset);

// `truth_path` empty: no calibration file; `extra`: the protocol file and --no-truth (the csv then
// has no true_* columns). Throws InputError on a bad scenario or unwritable file.
void simulate_to_files(const ImuSpec& spec, const std::string& scenario, std::uint64_t seed,
                       const ScenarioOptions& opt, const std::string& csv_path, const std::string& truth_path,
                       const ExtraOutputs& extra = {});

}  // namespace imucal::host::sim
