// Loading the series for `imucal allan`: a recording of any --format through the one reader
// (io/readers/read_recording.hpp: units converted to SI there, counts refused unless a nominal
// sensitivity converts them), the axes gx gy gz ax ay az that are present (a column file: its
// `value` series), or the named --columns. Every value becomes (v - offset) * scale, in SI after
// the unit flags (the column format: on the file's numbers, in extended precision). The sample
// interval tau0 (s) comes from --tau0, else 1 / --rate, else the recording's t (mean step; then a
// step outside 0.5..1.5 times the mean, a gap, is an error naming its line).
// Gaps are refused, never filled: Allan analysis needs uniform samples. A sample counter with gaps
// (dropped samples) is an error whatever the flags; cut the recording at the gap.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/readers/read_recording.hpp"

namespace imucal::host::noise {

struct AllanInputOptions {
  std::string format = "csv";     // any of readers::format_names()
  std::optional<double> rate_hz;  // Hz
  std::optional<double> tau0_s;   // s
  double scale = 1.0;
  double offset = 0.0;
  std::vector<std::string> columns;  // empty = the IMU axes present (a column file: value)
  readers::ReadOptions read;         // units, imutk files, column names, warnings
};

struct AllanInput {
  std::string source;
  std::string sensor_id;  // the recording's metadata sensor_id ("" when it states none or "unknown")
  double tau0 = 0.0;
  std::vector<std::pair<std::string, std::vector<double>>> axes;
  std::map<std::string, std::size_t> label_counts;  // the `label` column's labels (none: empty)
};

// Throws InputError naming the file (and line) on any defect.
AllanInput load_allan_input(const std::string& path, const AllanInputOptions& opt);

}  // namespace imucal::host::noise
