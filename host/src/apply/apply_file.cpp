#include "apply/apply_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>

#include "apply/blob_pairing.hpp"
#include "apply/load_runtime.hpp"
#include "apply/provenance.hpp"
#include "io/recording.hpp"
#include "io/units.hpp"
#include "model/blob_file.hpp"

namespace imucal::host {
namespace {

// Signs of an input in other units than the blob's (apply_file.hpp): most samples at the range or
// not finite (the advisory temperature clipping is warned apart), or a
// corrected accel whose median |a| is far from 1 g (an IMU on Earth reads ~9.8 m/s2 on average
// whatever it does, short of free fall or a centrifuge).
std::vector<std::string> unit_warnings(const Recording& out, const ApplyStats& st) {
  std::vector<std::string> w;
  char b[400];
  if (st.samples > 0 && 2 * st.out_of_range > st.samples) {
    std::snprintf(
        b, sizeof b,
        "warning: %zu of %zu samples (%.0f %%) flagged at the blob's range or not finite (the status "
        "column): is the input in the blob's units? (a gyro in deg/s read as rad/s is 57x too "
        "large: --gyro-units deg/s; an accel in g: --accel-units g)",
        st.out_of_range, st.samples, 100.0 * double(st.out_of_range) / double(st.samples));
    w.push_back(b);
  }
  if (st.samples > 0 && 2 * st.temp_clipped > st.samples) {
    std::snprintf(b, sizeof b,
                  "warning: %zu of %zu samples (%.0f %%) outside the calibration's temperature range (status "
                  "TEMP_CLIPPED: its temperature terms held at the range's end): calibrate over the "
                  "temperatures the sensor sees, or check the temp column's units (deg C)",
                  st.temp_clipped, st.samples, 100.0 * double(st.temp_clipped) / double(st.samples));
    w.push_back(b);
  }
  std::vector<double> mag;
  const auto &ax = out.col("ax"), &ay = out.col("ay"), &az = out.col("az");
  for (std::size_t k = 0; k < ax.size(); ++k) {
    const double m = std::sqrt(ax[k] * ax[k] + ay[k] * ay[k] + az[k] * az[k]);
    if (std::isfinite(m)) mag.push_back(m);
  }
  if (mag.size() >= 10) {
    std::nth_element(mag.begin(), mag.begin() + std::ptrdiff_t(mag.size() / 2), mag.end());
    const double med = mag[mag.size() / 2];
    if (!(med > 0.5 * kStandardGravity && med < 2.0 * kStandardGravity)) {
      std::snprintf(
          b, sizeof b,
          "warning: the corrected accel's median |a| is %.4g m/s2, where an IMU on Earth reads ~9.8 "
          "on average: is the input in the blob's units? (an accel in g: --accel-units g)",
          med);
      w.push_back(b);
    }
  }
  return w;
}

}  // namespace

ApplyFileResult apply_blob_to_file(const std::string& blob_path, const std::string& format,
                                   const std::string& input, const readers::ReadOptions& opt_in,
                                   const std::string& output_csv, bool force) {
  const std::vector<std::uint8_t> bytes = read_blob_file(blob_path);
  const std::unique_ptr<HostRuntime> rt = load_runtime(bytes, blob_path);
  readers::ReadOptions opt = opt_in;
  opt.allow_non_finite = true;  // the runtime flags NaN/inf samples itself
  Recording in = readers::read_recording(format, input, opt);
  const std::unique_ptr<Model> model = decode_blob(bytes, blob_path);
  ApplyFileResult res;
  res.forced = enforce_pairing(in, *model, blob_path, force);
  res.notes = pairing_notes(in, *model, blob_path);
  for (const char* k : {"format", "gyro_units_in_file", "accel_units_in_file"}) in.metadata.erase(k);
  res.input_summary = readers::describe_recording(in);
  Recording out = apply_runtime(*rt, in, &res.stats);
  res.notes_after = unit_warnings(out, res.stats);
  out.metadata["gyro_units"] = "rad/s";  // the runtime's output is SI whatever its input
  out.metadata["accel_units"] = "m/s2";
  mark_corrected(out, bytes, *model, blob_path);
  write_csv(output_csv, out);
  return res;
}

ApplyStats apply_blob_to_csv(const std::string& blob_path, const std::string& input_csv,
                             const std::string& output_csv) {
  return apply_blob_to_file(blob_path, "csv", input_csv, {}, output_csv, false).stats;
}

}  // namespace imucal::host
