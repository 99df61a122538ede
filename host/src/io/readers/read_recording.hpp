// `--format` dispatch: a Recording (io/recording.hpp) from any input format of the interfaces
// spec, t in s, gyro in rad/s or counts, accel in m/s2 or counts (metadata gyro_units /
// accel_units say which; --gyro-units deg/s and --accel-units g are converted to SI on reading).
//   csv (default) | imutk (acc_path + gyro_path) | imucal | cuyo | xsens | euroc
// Errors: InputError "FILE:LINE: column 'NAME' (N): expected ..., got ..." (one line).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/readers/format_readers.hpp"
#include "io/recording.hpp"

namespace imucal::host::readers {

struct ReadOptions {
  Units units;
  std::optional<double> rate_hz;    // formats without time (imucal), or overriding the file's
  std::string acc_path, gyro_path;  // imutk
};

std::vector<std::string> format_names();
// One recording per input path (imutk: one from acc_path + gyro_path, paths ignored).
std::vector<Recording> read_recordings(const std::string& format, const std::vector<std::string>& paths,
                                       const ReadOptions& opt);
Recording read_recording(const std::string& format, const std::string& path, const ReadOptions& opt);

}  // namespace imucal::host::readers
