// Loading the series for `imucal allan`: a `csv` recording (axes gx gy gz ax ay az that are
// present, or the named --columns; gyro in rad/s or deg/s, accel in m/s^2 or g, converted to SI)
// or a `column` file (one axis, `value`). Every value becomes (v - offset) * scale. The sample
// interval tau0 (s) comes from --tau0, else 1 / --rate, else the csv's `t` column (mean step;
// then a step outside 0.5..1.5 times the mean, a gap, is an error naming its line).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace imucal::host::noise {

struct AllanInputOptions {
  std::string format = "csv";     // csv | column
  std::optional<double> rate_hz;  // Hz
  std::optional<double> tau0_s;   // s
  double scale = 1.0;
  double offset = 0.0;
  std::vector<std::string> columns;  // csv only; empty = the IMU axes present
  std::string gyro_units = "rad/s";  // rad/s | deg/s
  std::string accel_units = "m/s2";  // m/s2 | g
};

struct AllanInput {
  std::string source;
  double tau0 = 0.0;
  std::vector<std::pair<std::string, std::vector<double>>> axes;
};

// Throws InputError naming the file (and line) on any defect.
AllanInput load_allan_input(const std::string& path, const AllanInputOptions& opt);

}  // namespace imucal::host::noise
