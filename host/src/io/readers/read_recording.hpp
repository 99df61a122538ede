// The one recording reader of every command (`--format`): a Recording (io/recording.hpp) from any
// input format of docs/interfaces.md section 2, t in s, gyro in rad/s or counts, accel in m/s2 or
// counts (metadata gyro_units / accel_units say which).
//   csv (default) | imutk (acc_path + gyro_path) | imucal | cuyo | xsens | euroc | column
// Units: --gyro-units deg/s and --accel-units g are converted to SI on reading; counts are kept as
// counts, unless a nominal sensitivity is given (gyro_counts_per_deg_s, e.g. 131 for an MPU-6050
// at +-250 deg/s; accel_counts_per_g, e.g. 16384 at +-2 g), which converts them to SI:
//   rad/s = counts / gyro_counts_per_deg_s * pi / 180,   m/s^2 = counts / accel_counts_per_g * 9.80665
// A csv without unit flags is in the units its `# gyro_units=` / `# accel_units=` metadata names,
// else rad/s and m/s2.
// Time base (io/readers/time_base.hpp): t from the file, else counter / rate, else row / rate;
// dropped samples (counter gaps) and gaps in t are found, recorded in the metadata and reported
// through `warn`.
// Errors: InputError "FILE:LINE: column 'NAME' (N): expected ..., got ..." (one line).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "io/readers/format_readers.hpp"
#include "io/recording.hpp"

namespace imucal::host::readers {

struct ReadOptions {
  Units units;
  std::optional<double> rate_hz;    // Hz: formats without time, or overriding the file's rate
  std::string acc_path, gyro_path;  // imutk
  // column: the name of each field of a line, in order ("-" skips one); empty = by field count
  // (1: value, 6: gx gy gz ax ay az, 7: t gx gy gz ax ay az).
  std::vector<std::string> column_names;
  long double column_offset = 0.0L, column_scale = 1.0L;  // column: (v - offset) * scale
  bool allow_non_finite = false;  // csv: NaN / inf accepted in the sensor columns (apply, evaluate)
  bool need_sensors = true;       // false: any named columns will do (allan of a `value` column)
  // false: a file with neither t nor a counter gets no t column made from the rate (only the
  // rate_hz metadata): for commands that need the sample interval alone (allan).
  bool make_time = true;
  // The file's t column in s per unit (--time-unit: ms 1e-3, us 1e-6, ns 1e-9; formats whose t is the
  // file's own numbers only: csv, column, npy, imutk; refused with the others), applied before the
  // time base is checked. Not given (time_unit_given false), a recording with gyro or accel columns
  // whose t has a median step
  // is 0.5 or more (an IMU at 2 Hz or less: most likely t in ms) is refused, naming --time-unit.
  double time_scale = 1.0;
  bool time_unit_given = false;
  // true: rate_hz is for recordings without a t column only (train's data.rate_hz /
  // training.rate_hz); a file with its own t keeps it, unchecked against the rate.
  bool rate_for_untimed_only = false;
  // Warnings (dropped samples, gaps in t, t and counter disagreeing): one line each, no prefix.
  // Unset: they are dropped (the metadata keeps the counts).
  std::function<void(const std::string&)> warn;
};

std::vector<std::string> format_names();
// "csv, imutk, imucal, cuyo, xsens, euroc or column", for messages.
std::string format_names_text();
// One recording per input path (imutk: one from acc_path + gyro_path, paths ignored).
std::vector<Recording> read_recordings(const std::string& format, const std::vector<std::string>& paths,
                                       const ReadOptions& opt);
Recording read_recording(const std::string& format, const std::string& path, const ReadOptions& opt);

// One line for a command's summary: "N samples, R Hz, gyro U, accel U[, K dropped samples in G gaps
// (longest L)][, G gaps in t]" from the metadata read_recording leaves.
std::string describe_recording(const Recording& rec);

}  // namespace imucal::host::readers
