#include "cli/input_flags.hpp"

#include "cli/numeric_checks.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>

#include "io/readers/recording_builder.hpp"

namespace imucal::host {

bool InputFlags::format_given() const { return format_opt && format_opt->count() > 0; }
bool InputFlags::units_given() const {
  for (const CLI::Option* o : {gyro_units_opt, accel_units_opt, gyro_scale_opt, accel_scale_opt})
    if (o && o->count() > 0) return true;
  return false;
}
bool InputFlags::rate_given() const { return rate_opt && rate_opt->count() > 0; }
bool InputFlags::imutk_files_given() const {
  return (acc_opt && acc_opt->count() > 0) || (gyro_opt && gyro_opt->count() > 0);
}

void add_input_flags(CLI::App* cmd, InputFlags& f, const std::string& rate_help) {
  f.command = cmd->get_name();
  f.format_opt =
      cmd->add_option("--format", f.format,
                      "input format: csv (default) | imutk | imucal | cuyo | xsens | euroc | column | npy\n"
                      "(docs/interfaces.md 2.3)")
          ->check(CLI::IsMember(readers::format_names()));
  f.acc_opt = cmd->add_option("--acc", f.acc, "imutk: accelerometer file (t x y z), instead of -i");
  f.gyro_opt = cmd->add_option("--gyro", f.gyro, "imutk: gyroscope file (t x y z), instead of -i");
  f.rate_opt = cmd->add_option("--rate", f.rate, rate_help)->check(checks::positive());
  f.gyro_units_opt =
      cmd->add_option("--gyro-units", f.gyro_units,
                      "units of the file's gyro: rad/s | deg/s (converted to rad/s) | counts (kept)\n"
                      "(default: the format's; csv: its # gyro_units= metadata, else rad/s)")
          ->check(CLI::IsMember({"rad/s", "deg/s", "counts"}));
  f.accel_units_opt =
      cmd->add_option("--accel-units", f.accel_units,
                      "units of the file's accel: m/s2 | g (converted to m/s2) | counts (kept)\n"
                      "(default: the format's; csv: its # accel_units= metadata, else m/s2)")
          ->check(CLI::IsMember({"m/s2", "g", "counts"}));
  f.gyro_scale_opt = cmd->add_option("--gyro-counts-per-deg-s", f.gyro_counts_per_deg_s,
                                     "gyro in counts, converted to rad/s with this nominal sensitivity,\n"
                                     "counts per deg/s (datasheet; e.g. MPU-6050 +-250 deg/s: 131)")
                         ->check(checks::positive());
  f.accel_scale_opt = cmd->add_option("--accel-counts-per-g", f.accel_counts_per_g,
                                      "accel in counts, converted to m/s2 with this nominal sensitivity,\n"
                                      "counts per g = 9.80665 m/s2 (e.g. MPU-6050 +-2 g: 16384)")
                          ->check(checks::positive());
  f.column_names_opt =
      cmd->add_option("--column-names", f.column_names,
                      "column / npy formats: names of the fields of a line (the array's\n"
                      "columns), comma separated, '-' skips one (default by count: 1 value,\n"
                      "6 gx..az, 7 t,gx..az; a structured .npy: its field names)")
          ->delimiter(',');
  f.time_unit_opt =
      cmd->add_option("--time-unit", f.time_unit,
                      "unit of the file's t column: s (default) | ms | us | ns (converted to s;\n"
                      "a t stepping by 0.5 or more is refused as likely ms unless this is given)")
          ->check(CLI::IsMember({"s", "ms", "us", "ns"}));
}

readers::ReadOptions read_options(const InputFlags& f) {
  readers::ReadOptions o;
  if (!f.gyro_units.empty()) o.units.gyro = readers::parse_gyro_unit(f.gyro_units);
  if (!f.accel_units.empty()) o.units.accel = readers::parse_accel_unit(f.accel_units);
  if (f.gyro_counts_per_deg_s > 0.0) o.units.gyro_counts_per_deg_s = f.gyro_counts_per_deg_s;
  if (f.accel_counts_per_g > 0.0) o.units.accel_counts_per_g = f.accel_counts_per_g;
  if (f.rate > 0.0) o.rate_hz = f.rate;
  o.acc_path = f.acc;
  o.gyro_path = f.gyro;
  o.column_names = f.column_names;
  o.time_scale = f.time_unit == "ms" ? 1e-3 : f.time_unit == "us" ? 1e-6 : f.time_unit == "ns" ? 1e-9 : 1.0;
  o.time_unit_given = f.time_unit_opt && f.time_unit_opt->count() > 0;
  const std::string cmd = f.command;
  o.warn = [cmd](const std::string& m) { print_read_warning(cmd, m); };
  return o;
}

void require_input(const InputFlags& f, bool has_input) {
  if (!has_input && f.format != "imutk") throw CLI::RequiredError("-i,--input (--format " + f.format + ")");
}

void print_read_warning(const std::string& command, const std::string& message) {
  std::fprintf(stderr, "imucal %s: warning: %s\n", command.c_str(), message.c_str());
}

}  // namespace imucal::host
