// `imucal simulate` behind its flags: the effective IMU spec (--imu's overrides on --preset, the
// default preset xsens-mti-g-710; imu_spec.hpp) and a simulated recording (simulate.hpp) written
// as csv, with the spec's true calibration as imucal.calibration JSON when asked: both go to
// temporaries first and are renamed together, never one without the other.
#pragma once

#include <cstdint>
#include <string>

#include "sim/imu_spec.hpp"
#include "sim/scenarios.hpp"

namespace imucal::host::sim {

// `imu_path` empty: the preset alone (empty: xsens-mti-g-710); else load_imu_spec(imu_path, preset).
ImuSpec effective_imu_spec(const std::string& imu_path, const std::string& preset);

// `truth_path` empty: the recording only. Throws InputError on a bad scenario or unwritable file.
void simulate_to_files(const ImuSpec& spec, const std::string& scenario, std::uint64_t seed,
                       const ScenarioOptions& opt, const std::string& csv_path,
                       const std::string& truth_path);

}  // namespace imucal::host::sim
