// Builds a Recording (io/recording.hpp) row by row for the format readers, keeping only the
// columns imucal uses: t (s), gx gy gz, ax ay az, optionally temp (deg C) and label (text), and
// the source line of each row. Memory is ~8 bytes per kept number, whatever the file holds.
// Units: the readers hand over the file's values; finish() converts them to the units the
// recording declares (metadata gyro_units / accel_units): SI, or counts kept as counts
// (io/units.hpp holds the names and the factors).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "io/recording.hpp"
#include "io/units.hpp"

namespace imucal::host::readers {

using host::AccelUnit;
using host::GyroUnit;
using host::unit_name;

// The --gyro-units / --accel-units flags: a name of io/units.hpp, else InputError naming the flag.
GyroUnit parse_gyro_unit(const std::string& s);
AccelUnit parse_accel_unit(const std::string& s);

// Multiplies the gyro and accel columns read in `gyro` / `accel` by their SI factors and records
// the units they are then held in (metadata gyro_units, accel_units: rad/s | counts, m/s2 | counts).
void convert_to_held_units(Recording& rec, GyroUnit gyro, AccelUnit accel);

class RecordingBuilder {
 public:
  RecordingBuilder(const std::string& source, bool with_temp, bool with_label);
  // Appends one row; `here` ("FILE:LINE: ") prefixes the error when t does not increase.
  void add(double t, const double gyro[3], const double accel[3], std::size_t line, const std::string& here,
           double temp = 0.0, std::string_view label = {});
  std::size_t rows() const { return rec_.line.size(); }
  // A `counter` column (time_base.hpp) beside the others: call keep_counter() before the first
  // add() and counter() once after each add().
  void keep_counter();
  void counter(double value) { counter_->push_back(value); }
  // Converts to rad/s | counts and m/s2 | counts, records the units in the metadata and returns.
  Recording finish(GyroUnit gyro, AccelUnit accel);

 private:
  Recording rec_;
  std::vector<double>*t_, *g_[3], *a_[3], *temp_ = nullptr, *counter_ = nullptr;
  std::vector<std::string>* label_ = nullptr;
  double last_t_;
};

}  // namespace imucal::host::readers
