// `imucal truth -i REC.csv --protocol P.json -o REC_truth.csv [--window S] [--steady-factor K]
//               [--static-rate DEG_S] [--split-fraction F] [--min-segment S] [--guard S]
//               [--replace] [--no-ramps] [input flags: --format F, unit flags, --rate HZ]`
// Truth columns for a bench recording from its test protocol (docs/protocol.md): the protocol is
// matched to the recording by segmentation (protocol/match_protocol.hpp), the truth written on the
// steady segments and on the protocol's ramps between holds (start time fitted), NaN elsewhere
// (protocol/protocol_truth.hpp); prints the segment and ramp tables.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/input_flags.hpp"
#include "cli/numeric_checks.hpp"
#include "cli/std_streams.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"
#include "io/recording.hpp"
#include "io/units.hpp"
#include "protocol/protocol_truth.hpp"

namespace imucal::host {
namespace {

struct TruthArgs {
  std::string input, protocol, output;
  protocol::MatchOptions match;
  double static_rate_deg_s = 0.1 / kDegToRad;
  bool replace = false;
  bool no_ramps = false;
  InputFlags in;
};

// The input through the one reader of every command (any --format, unit flags, t from the file,
// else counter / rate, else row / rate). NaN is let through so that an input that already has
// (masked) truth is named as such below.
Recording read_truth_input(const TruthArgs& a) {
  require_input(a.in, !a.input.empty());
  readers::ReadOptions o = read_options(a.in);
  o.allow_non_finite = true;
  return readers::read_recording(a.in.format, stdin_path(a.input), o);
}

void require_finite_samples(const Recording& rec) {
  for (const char* c : kSensorColumns) {
    const std::vector<double>& x = rec.col(c);
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!std::isfinite(x[i]))
        throw InputError(where(rec.source, rec.line_of(i)) + "column '" + c +
                         "': value is not finite (truth needs "
                         "every sample; cut the recording or fill the gap)");
    }
  }
}

void run_truth(const TruthArgs& a) {
  Recording rec = read_truth_input(a);
  bool had_truth = false;
  for (const char* c : kTruthColumns) had_truth = had_truth || rec.has(c);
  if (had_truth && !a.replace) {
    throw InputError(rec.source +
                     ": already has truth columns (true_gx..true_az): pass --replace to overwrite "
                     "them with the protocol's truth");
  }
  rec.require(time_and_sensor_columns());
  require_finite_samples(rec);
  for (const char* key : {"gyro_units", "accel_units"}) {
    if (rec.metadata_or(key, "") == "counts") {
      throw InputError(rec.source + ": " + key +
                       " counts: the truth is written in rad/s and m/s^2 and the segments are found in "
                       "SI; give the nominal sensitivities (--gyro-counts-per-deg-s N, "
                       "--accel-counts-per-g N)");
    }
  }
  protocol::MatchOptions opt = a.match;
  opt.static_rate = a.static_rate_deg_s * kDegToRad;
  protocol::Protocol p = protocol::read_protocol(a.protocol);
  if (a.no_ramps) {
    for (auto& s : p.segments) s.ramp.reset();
  }
  protocol::TruthResult r = protocol::protocol_truth(rec, p, opt);
  r.recording.metadata["truth_source"] = "protocol " + a.protocol;
  write_csv(a.output, r.recording);
  std::fputs(protocol::truth_table(r).c_str(), stdout);
  std::printf("wrote %s\n", a.output.c_str());
}

}  // namespace

void register_truth(CLI::App& app) {
  auto args = std::make_shared<TruthArgs>();
  CLI::App* cmd = app.add_subcommand(
      "truth",
      "Truth columns for a bench recording from its test protocol (docs/protocol.md): the protocol's\n"
      "static poses and rate holds are matched to the steady segments found in the recording, and\n"
      "true_gx..true_gz (rad/s), true_ax..true_az (m/s^2) and true_heading (rad) written on them: Earth\n"
      "rate and gravity in the pose's attitude; the commanded rate about the table axis plus the Earth\n"
      "rate; on a ramp between holds that the protocol describes (`ramp`), the commanded profile from\n"
      "its fitted start time. Every other row (tips, rotations, heading steps, ramps without a profile)\n"
      "gets NaN, which train and evaluate skip. A protocol that does not match is refused, naming the\n"
      "segment.");
  cmd->add_option("-i,--input", args->input,
                  "recording without truth columns, any --format (not with --format imutk); - reads stdin")
      ->check(existing_path_or_stdin());
  cmd->add_option("--protocol", args->protocol, "test protocol (imucal.protocol JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->output,
                  "output recording (csv) with truth columns, written atomically")
      ->required();
  cmd->add_option("--window", args->match.window_s, "detection window, s (default 1)")
      ->check(checks::positive());
  cmd->add_option("--steady-factor", args->match.steady_factor,
                  "steady: window std below this times the noise floor (default 4)")
      ->check(checks::positive());
  cmd->add_option(
         "--static-rate", args->static_rate_deg_s,
         "a steady segment with |mean gyro| below this is static, deg/s (default 5.73 = 0.1 rad/s);\n"
         "raise it above a large gyro bias")
      ->check(checks::positive());
  cmd->add_option("--split-fraction", args->match.split_fraction,
                  "cut a steady segment where the gyro level changes by more than this fraction of the\n"
                  "smallest step between consecutive protocol holds (default 0.5)")
      ->check(checks::positive());
  cmd->add_option("--min-segment", args->match.min_segment_s,
                  "drop steady segments shorter than this, s (default one window)")
      ->check(checks::non_negative());
  cmd->add_option("--guard", args->match.guard_s,
                  "drop this much at both ends of every steady segment, s (default one window): the tail\n"
                  "of a smooth ramp looks steady before it reaches the level")
      ->check(checks::non_negative());
  cmd->add_flag("--replace", args->replace, "overwrite truth columns the input already has");
  add_input_flags(cmd, args->in, "sample rate, Hz: t = counter / rate or row / rate without a t column");
  cmd->add_flag("--no-ramps", args->no_ramps,
                "ignore the protocol's ramps: mask the rows between holds instead of fitting them");
  cmd->callback([args] { run_truth(*args); });
}

}  // namespace imucal::host
