// `imucal evaluate`: corrections side by side against a recording's truth columns (docs/evaluation.md).
// The work is eval/evaluate_files.hpp; this file declares the flags and prints the tables.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/input_flags.hpp"
#include "cli/numeric_checks.hpp"
#include "cli/std_streams.hpp"
#include "eval/evaluate_files.hpp"
#include "io/units.hpp"
#include "protocol/match_protocol.hpp"

namespace imucal::host {
namespace {

struct EvaluateArgs {
  std::vector<std::string> inputs, models, names;
  std::string json, series;
  double window_s = 1.0;
  bool no_classical = false, no_oracle = false;
  InputFlags in;
  std::string protocol;  // truth-less checks (eval/truthless_checks.hpp)
  bool force = false;
  protocol::MatchOptions match;  // --protocol's segmentation (as imucal truth's)
  double static_rate_deg_s = 0.1 / kDegToRad;
};

void run_evaluate(const EvaluateArgs& a) {
  eval::EvaluateFilesOptions opt;
  require_input(a.in, !a.inputs.empty());
  for (const std::string& in : a.inputs) opt.inputs.push_back(stdin_path(in));
  opt.format = a.in.format;
  opt.read = read_options(a.in);
  opt.models = a.models;
  opt.names = a.names;
  opt.json = a.json;
  opt.series = a.series;
  opt.eval.window_s = a.window_s;
  opt.eval.classical_part = !a.no_classical;
  opt.eval.oracle = !a.no_oracle;
  opt.protocol = a.protocol;
  opt.match = a.match;
  opt.match.static_rate = a.static_rate_deg_s * kDegToRad;
  opt.force = a.force;
  opt.warn = [](const std::string& m) { std::fprintf(stderr, "imucal evaluate: %s\n", m.c_str()); };
  eval::evaluate_files(opt, [](const std::string& text) { std::fputs(text.c_str(), stdout); });
}

}  // namespace

void register_evaluate(CLI::App& app) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "Compare corrections on recordings with truth columns (true_gx..true_az, e.g. from imucal\n"
      "simulate). Rows: raw; each --model blob run by the target runtime (x86, float32); its\n"
      "calibration alone when it has a network ('<name> classical'); and 'oracle' (the simulator's\n"
      "true deterministic errors removed, from the imu_spec metadata: only the noise is left).\n"
      "Figures per axis: RMS of the error's means over --window seconds (deg/h, ug; the white noise\n"
      "averaged down), RMS per sample, mean; '/oracle' = the window RMS over the oracle's.\n"
      "The recording is read by the one reader (--format, unit flags) and must be held in each\n"
      "blob's units, by its sensor, at its rate, not corrected already (--force overrides, printed as\n"
      "such); a corrected file (imucal apply) gets no oracle row. A recording without truth columns\n"
      "gets the checks that need none (with --protocol: commanded rates and known angles too).");
  cmd->add_option(
         "-i,--input", args->inputs,
         "recording(s), with truth columns or not (then --protocol), any --format (not with imutk);\n"
         "- reads stdin")
      ->check(existing_path_or_stdin());
  cmd->add_option("-m,--model", args->models, "blob file(s) (imucal export / imucal train)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--name", args->names, "row name for each --model, in order (default: file stem)");
  cmd->add_option("--window", args->window_s, "averaging window, s (default 1)")->check(checks::positive());
  cmd->add_flag("--no-classical", args->no_classical, "no '<name> classical' rows");
  cmd->add_flag("--no-oracle", args->no_oracle, "no oracle row");
  add_input_flags(cmd, args->in, "sample rate, Hz: t = counter / rate or row / rate without a t column");
  cmd->add_option(
         "--protocol", args->protocol,
         "test protocol (imucal.protocol JSON, docs/protocol.md): also the checks that need no truth\n"
         "(|a| = g, |w| = Earth rate on statics, commanded rates, known angles); a recording without\n"
         "truth columns gets those checks only (statics only without --protocol)")
      ->check(CLI::ExistingFile);
  // --protocol's matching, as imucal truth's (its messages name these flags; --window is ours).
  cmd->add_option(
         "--steady-factor", args->match.steady_factor,
         "--protocol: steady where the 1 s window std is below this times the noise floor (default 4)")
      ->check(checks::positive());
  cmd->add_option("--static-rate", args->static_rate_deg_s,
                  "--protocol: a steady segment with |mean gyro| below this is static, deg/s (default 5.73)")
      ->check(checks::positive());
  cmd->add_option("--split-fraction", args->match.split_fraction,
                  "--protocol: cut a steady segment where the gyro level changes by more than this fraction\n"
                  "of the smallest step between consecutive holds (default 0.5)")
      ->check(checks::positive());
  cmd->add_option("--guard", args->match.guard_s,
                  "--protocol: left out at each end of a steady segment, s (default one window, 1 s)")
      ->check(checks::non_negative());
  cmd->add_option("--min-segment", args->match.min_segment_s,
                  "--protocol: drop steady segments shorter than this, s (default 1)")
      ->check(checks::non_negative());
  cmd->add_option("--json", args->json, "also write the figures as imucal.evaluation v1 JSON");
  cmd->add_option("--series", args->series,
                  "also write every row's corrected and true samples averaged over --window (t_s in s,\n"
                  "gyro rad/s, accel m/s^2) as CSV, for plots over time (imucal report)");
  cmd->add_flag("--force", args->force,
                "evaluate a blob even when sensor id, units, rate, temperature or an earlier correction do\n"
                "not match the recording (each mismatch is printed on stderr)");
  cmd->callback([args] { run_evaluate(*args); });
}

}  // namespace imucal::host
