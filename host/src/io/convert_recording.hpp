// `imucal convert`: any input format (io/readers/read_recording.hpp) to the project's csv
// (docs/interfaces.md 2.1): columns t (s), counter (when the input has one), gx gy gz, ax ay az
// in the units the reader holds them in (rad/s | counts, m/s2 | counts; metadata gyro_units,
// accel_units), temp (deg C) and label when present, then every other column of a csv input in
// its order. Metadata: the input's, plus source_format, source_gyro_units, source_accel_units
// (the file's units before conversion), rate_hz when known and the time-base counts
// (time_source, dropped_samples, ...). Written atomically.
#pragma once

#include <string>

#include "io/readers/read_recording.hpp"

namespace imucal::host {

struct ConvertResult {
  Recording recording;  // as written
  std::string summary;  // "imucal convert: FORMAT IN -> OUT: N samples, ..." (one line, no newline)
};

// Throws InputError (one line naming the file) on unreadable input; nothing is written then.
ConvertResult convert_recording(const std::string& format, const std::string& input,
                                const readers::ReadOptions& opt, const std::string& output);

// The columns of `rec` in the csv order above (what convert writes).
std::vector<std::string> canonical_column_order(const Recording& rec);

}  // namespace imucal::host
