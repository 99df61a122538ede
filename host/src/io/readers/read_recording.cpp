#include "io/readers/read_recording.hpp"

#include "io/channels.hpp"
#include "io/errors.hpp"

namespace imucal::host::readers {
namespace {

// The csv format (io/recording.hpp) with the units flags applied: SI unless told otherwise.
Recording read_csv_with_units(const std::string& path, const Units& u) {
  Recording r = read_csv(path);
  r.require(time_and_sensor_columns());
  convert_to_held_units(r, u.gyro.value_or(GyroUnit::kRadPerS), u.accel.value_or(AccelUnit::kMPerS2));
  r.metadata["format"] = "csv";
  return r;
}

}  // namespace

std::vector<std::string> format_names() { return {"csv", "imutk", "imucal", "cuyo", "xsens", "euroc"}; }

Recording read_recording(const std::string& format, const std::string& path, const ReadOptions& opt) {
  if (format == "csv") return read_csv_with_units(path, opt.units);
  if (format == "imucal") return read_imucal(path, opt.rate_hz, opt.units);
  if (format == "cuyo") return read_cuyo(path, opt.rate_hz, opt.units);
  if (format == "xsens") return read_xsens(path, opt.rate_hz, opt.units);
  if (format == "euroc") return read_euroc(path, opt.units);
  if (format == "imutk") return read_imutk(opt.acc_path, opt.gyro_path, opt.units);
  throw InputError("unknown --format '" + format + "' (expected csv, imutk, imucal, cuyo, xsens or euroc)");
}

std::vector<Recording> read_recordings(const std::string& format, const std::vector<std::string>& paths,
                                       const ReadOptions& opt) {
  std::vector<Recording> out;
  if (format == "imutk") {
    out.push_back(read_recording(format, "", opt));
    return out;
  }
  if (paths.empty()) throw InputError("--format " + format + " needs -i FILE");
  for (const auto& p : paths) out.push_back(read_recording(format, p, opt));
  return out;
}

}  // namespace imucal::host::readers
