// The input flags every command that reads a recording shares (calibrate, apply, allan, train, truth,
// evaluate, convert), declared once and turned into the one reader's options
// (io/readers/read_recording.hpp):
//   --format csv|imutk|imucal|cuyo|xsens|euroc|column|npy   --acc FILE --gyro FILE (imutk)
//   --rate HZ   --gyro-units rad/s|deg/s|counts   --accel-units m/s2|g|counts
//   --gyro-counts-per-deg-s N   --accel-counts-per-g N   (nominal sensitivity: counts -> SI)
//   --column-names a,b,...      (column / npy formats: the fields' names, '-' skips one)
//   --time-unit s|ms|us|ns      (the file's t column; given, the slow-rate check below is off)
// Reader warnings (dropped samples, gaps in t) go to stderr as "imucal CMD: warning: ...".
#pragma once

#include <string>
#include <vector>

#include "io/readers/read_recording.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace imucal::host {

struct InputFlags {
  std::string command;  // for warnings
  std::string format = "csv";
  std::string acc, gyro;
  double rate = 0.0;
  std::string gyro_units, accel_units;  // "": the format's default
  double gyro_counts_per_deg_s = 0.0, accel_counts_per_g = 0.0;
  std::vector<std::string> column_names;
  std::string time_unit = "s";
  CLI::Option *format_opt = nullptr, *rate_opt = nullptr, *gyro_units_opt = nullptr,
              *accel_units_opt = nullptr, *gyro_scale_opt = nullptr, *accel_scale_opt = nullptr,
              *acc_opt = nullptr, *gyro_opt = nullptr, *column_names_opt = nullptr, *time_unit_opt = nullptr;

  // Whether any of the flags was given (train: they override the config's data keys).
  bool format_given() const;
  bool units_given() const;
  bool rate_given() const;
  bool imutk_files_given() const;
};

// Adds the flags to `cmd`; `rate_help` says what --rate means for this command.
void add_input_flags(CLI::App* cmd, InputFlags& f, const std::string& rate_help);
// The reader's options from the flags (units parsed, warnings to stderr).
readers::ReadOptions read_options(const InputFlags& f);
// -i is required unless --format imutk (--acc/--gyro): a usage error (exit 2) like a missing flag.
void require_input(const InputFlags& f, bool has_input);
// Prints a reader warning on stderr.
void print_read_warning(const std::string& command, const std::string& message);

}  // namespace imucal::host
