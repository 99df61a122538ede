// `imucal apply`: the x86 build of the target runtime over a recording (hardware-in-loop path).
// The work is apply/apply_file.hpp; this file declares the flags and prints the count.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "apply/apply_file.hpp"
#include "cli/commands.hpp"

namespace imucal::host {
namespace {

struct ApplyArgs {
  std::string model, input, output;
};

void run_apply(const ApplyArgs& a) {
  const ApplyStats stats = apply_blob_to_csv(a.model, a.input, a.output);
  std::printf("corrected %zu samples (%zu flagged: see the status column) -> %s\n", stats.samples,
              stats.flagged, a.output.c_str());
}

}  // namespace

void register_apply(CLI::App& app) {
  auto args = std::make_shared<ApplyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "apply",
      "Run the target runtime (x86 build, same source as the firmware) over a csv recording,\n"
      "sample by sample, in float32. Writes t,gx,gy,gz,ax,ay,az corrected (rad/s, m/s^2: the\n"
      "blob's units), every other input column unchanged, and `status` (IMUCAL_SAMPLE_* flags:\n"
      "1 gyro NaN/inf, 2 accel NaN/inf, 4 gyro saturated, 8 accel saturated, 16 temp NaN while\n"
      "the network uses it; 0 = normal). Values beyond float32 are clamped to +-3.4e38.");
  cmd->add_option("--model,-m", args->model, "blob file (from imucal export)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-i,--input", args->input, "csv recording in the blob's units")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->output, "corrected csv to write")->required();
  cmd->callback([args] { run_apply(*args); });
}

}  // namespace imucal::host
