// `imucal simulate`'s recording written as it is made, in memory bounded whatever the duration:
// the scenario's truth samples (scenario_stream(), scenarios.hpp) go one by one through the
// sensor (SensorChain) and the drop rule (SampleDrops, sensor_chain.hpp), each kept sample becomes
// a csv row, and every `chunk_rows` rows the text is handed to `write` (then reused). The bytes are
// those of to_csv(simulate(...)) (io/recording.hpp), or of to_csv(without_truth(simulate(...)))
// with truth_columns = false: metadata lines, the header, then the rows, numbers as format_number()
// (shortest round trip), the counter as an integer. Held at any time: one chunk of text (about
// 300 bytes a row) and the per-sample state (noise streams, filters, the motion's attitude).
// Throws InputError as simulate() does (a bad scenario or option: before any row; every sample
// dropped: after the last one, so the caller's AtomicFile is discarded).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "sim/imu_spec.hpp"
#include "sim/scenarios.hpp"

namespace imucal::host::sim {

inline constexpr std::size_t kStreamChunkRows = 2000;  // 10 s at 200 Hz

// Returns the number of rows written (the samples kept).
std::size_t simulate_csv_stream(const ImuSpec& spec, const std::string& scenario, std::uint64_t seed,
                                const ScenarioOptions& opt, bool truth_columns, std::size_t chunk_rows,
                                const std::function<void(std::string_view)>& write);

// Mean bytes of a csv row of that recording, measured on its first `rows` rows (all when fewer):
// what simulate_csv_stream() writes per row, for a disk budget before the run.
double csv_row_bytes(const ImuSpec& spec, const std::string& scenario, std::uint64_t seed,
                     const ScenarioOptions& opt, bool truth_columns, std::size_t rows = 200);

}  // namespace imucal::host::sim
