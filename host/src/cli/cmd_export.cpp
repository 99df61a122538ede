// `imucal export`: calibration or model JSON -> versioned binary blob (and optionally a C array).
// The work is model/blob_export.hpp; this file declares the flags and prints what was written.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/numeric_checks.hpp"
#include "model/blob_export.hpp"

namespace imucal::host {
namespace {

void run_export(const BlobExportOptions& a) {
  const BlobExportResult r = export_blob(a);
  std::printf("wrote %zu-byte blob (format %u, sensor '%s', %.6g Hz)", r.blob_bytes, r.format_version,
              r.sensor_id.c_str(), r.rate_hz);
  for (const std::string& path : r.written) std::printf(" %s", path.c_str());
  std::printf("\n");
}

}  // namespace

void register_export(CLI::App& app) {
  auto args = std::make_shared<BlobExportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Encode a calibration (imucal.calibration) or model (imucal.model) JSON as the versioned\n"
      "binary blob the target runtime loads; optionally also as a C array for firmware.");
  cmd->add_option("-i,--input", args->input, "calibration or model JSON")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->output, "blob file to write (.bin)");
  cmd->add_option("--c-array", args->c_array,
                  "also write NAME.c and NAME.h: `const unsigned char NAME[]` (4-byte aligned) "
                  "and `NAME_size`");
  cmd->add_option("--c-dir", args->c_dir, "folder for the C files (default: the folder of -o, else .)");
  cmd->add_option("--sensor-id", args->sensor_id, "override the sensor id (<= 31 ASCII characters)");
  cmd->add_option("--rate", args->rate_hz, "override the sample rate, Hz")->check(checks::positive());
  cmd->add_option("--gyro-range", args->gyro_range,
                  "|gyro| at which samples are flagged saturated, in the gyro's units (0: none)")
      ->check(checks::non_negative());
  cmd->add_option("--accel-range", args->accel_range,
                  "|accel| at which samples are flagged saturated, in the accel's units (0: none)")
      ->check(checks::non_negative());
  cmd->callback([args] { run_export(*args); });
}

}  // namespace imucal::host
