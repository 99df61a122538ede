#include "apply/apply_file.hpp"

#include "apply/blob_pairing.hpp"
#include "apply/load_runtime.hpp"
#include "apply/provenance.hpp"
#include "io/recording.hpp"
#include "model/blob_file.hpp"

namespace imucal::host {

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
