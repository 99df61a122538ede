// `imucal apply`: the x86 build of the target runtime over a recording (hardware-in-loop path),
// read in any format by the one reader (cli/input_flags.hpp). The work is apply/apply_file.hpp;
// this file declares the flags and prints the count.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "apply/apply_file.hpp"
#include "cli/commands.hpp"
#include "cli/input_flags.hpp"
#include "cli/std_streams.hpp"

namespace imucal::host {
namespace {

struct ApplyArgs {
  std::string model, input, output;
  InputFlags in;
  bool force = false;
};

void run_apply(const ApplyArgs& a) {
  require_input(a.in, !a.input.empty());
  const ApplyFileResult r =
      apply_blob_to_file(a.model, a.in.format, stdin_path(a.input), read_options(a.in), a.output, a.force);
  for (const std::string& m : r.forced)
    std::fprintf(stderr, "imucal apply: --force: applied despite: %s\n", m.c_str());
  for (const std::string& m : r.notes) std::fprintf(stderr, "imucal apply: %s\n", m.c_str());
  for (const std::string& m : r.notes_after) std::fprintf(stderr, "imucal apply: %s\n", m.c_str());
  // With -o - the corrected csv is stdout: the count goes to stderr.
  std::fprintf(a.output == "-" ? stderr : stdout,
               "corrected %zu samples (%zu flagged: see the status column) -> %s\n", r.stats.samples,
               r.stats.flagged, a.output.c_str());
}

}  // namespace

void register_apply(CLI::App& app) {
  auto args = std::make_shared<ApplyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "apply",
      "Run the target runtime (x86 build, same source as the firmware) over a recording of any\n"
      "--format, sample by sample, in float32. The recording must be held in the blob's units\n"
      "(rad/s or counts, m/s2 or counts; else an error says which flag fixes it), by the blob's sensor\n"
      "(metadata sensor_id) at the blob's rate, not already corrected, with a temp column when the\n"
      "blob uses temperature; a mismatch is refused naming both (--force applies anyway). Writes\n"
      "t,gx,gy,gz,ax,ay,az corrected (rad/s, m/s^2), every other input column unchanged, and\n"
      "`status` (IMUCAL_SAMPLE_* flags: 1 gyro NaN/inf, 2 accel NaN/inf, 4 gyro saturated, 8 accel\n"
      "saturated, 16 temp NaN while the network uses it; 0 = normal). Values beyond float32 are\n"
      "clamped to +-3.4e38. Without a t column, t = counter / --rate or row / --rate (s). The output's\n"
      "metadata says corrected=true, by which blob (corrected_by, blob_payload_crc32, blob_sensor_id);\n"
      "the simulator's imu_spec and truth_calibration keys are dropped.");
  cmd->add_option("--model,-m", args->model, "blob file (from imucal export)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-i,--input", args->input,
                  "recording in the blob's units (not with --format imutk); - reads stdin")
      ->check(existing_path_or_stdin());
  cmd->add_option("-o,--output", args->output, "corrected csv to write; - writes stdout")->required();
  cmd->add_flag("--force", args->force,
                "apply even when sensor id, units, rate, temperature or an earlier correction do not match\n"
                "(each mismatch is printed on stderr)");
  add_input_flags(cmd, args->in, "sample rate, Hz: t = counter / rate or row / rate without a t column");
  cmd->callback([args] { run_apply(*args); });
}

}  // namespace imucal::host
