// `imucal convert -i IN --format F [unit flags] -o OUT.csv`: any input format to the project's
// csv (io/convert_recording.hpp), through the one reader and its flags (cli/input_flags.hpp).
// Prints one line: what was read (samples, rate, units held, dropped samples, time source).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/input_flags.hpp"
#include "cli/std_streams.hpp"
#include "io/convert_recording.hpp"

namespace imucal::host {
namespace {

struct ConvertArgs {
  std::string input, output;
  InputFlags in;
};

void run_convert(const ConvertArgs& a) {
  require_input(a.in, !a.input.empty());
  const ConvertResult r = convert_recording(a.in.format, stdin_path(a.input), read_options(a.in), a.output);
  std::fprintf(a.output == "-" ? stderr : stdout, "%s\n", r.summary.c_str());  // -o -: the csv is stdout
}

}  // namespace

void register_convert(CLI::App& app) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* cmd = app.add_subcommand(
      "convert",
      "Convert a recording of any --format to imucal's csv: t (s), counter (when present), gx gy gz\n"
      "(rad/s, or counts kept as counts), ax ay az (m/s2, or counts), temp (deg C), label, then the\n"
      "other columns of a csv input; '# key=value' metadata with the units held (gyro_units,\n"
      "accel_units), the file's (source_gyro_units, ...), source_format, rate_hz and the dropped\n"
      "samples found. Without a t column, t = counter / --rate or row / --rate. Written atomically.");
  cmd->add_option("-i,--input", args->input, "recording to convert (not with --format imutk); - reads stdin")
      ->check(existing_path_or_stdin());
  cmd->add_option("-o,--output", args->output, "csv to write; - writes stdout")->required();
  add_input_flags(cmd, args->in,
                  "sample rate, Hz: formats without time, or overriding the file's stated rate\n"
                  "(cuyo's Fs, xsens' Update Rate); beside a t column it must agree with t");
  cmd->callback([args] { run_convert(*args); });
}

}  // namespace imucal::host
