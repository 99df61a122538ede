// `imucal`: the command-line front of the host tools. Exceptions stop here and become a
// one-line message on stderr and a non-zero exit status.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>

#include "cli/commands.hpp"
#include "cli/usage_hints.hpp"
#include "imucal/blob_layout.hpp"
#include "io/worker_threads.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "imucal: calibrate MEMS IMUs (bias, scale factor, non-orthogonality) and correct their\n"
      "samples with an allocation-free runtime. Units are SI unless a flag says otherwise."};
  app.require_subcommand(1);
  // The blob formats this build reads and writes (common/include/imucal/blob_layout.hpp).
  app.set_version_flag("--version", "imucal 0.1.0 (blob formats 1 to " +
                                        std::to_string(imucal::kFormatVersion) + ": writes 1, or " +
                                        std::to_string(imucal::kFormatVersionTemperature) +
                                        " for a calibration with temperature terms)");
  app.footer("imucal help [COMMAND]: this text, or the command's (also COMMAND --help).");
  imucal::host::register_simulate(app);
  imucal::host::register_calibrate(app);
  imucal::host::register_export(app);
  imucal::host::register_inspect(app);
  imucal::host::register_apply(app);
  imucal::host::register_demo(app);
  imucal::host::register_allan(app);
  imucal::host::register_train(app);
  imucal::host::register_evaluate(app);
  imucal::host::register_convert(app);
  imucal::host::register_truth(app);
  imucal::host::register_align(app);
  imucal::host::register_experiment(app);
  imucal::host::register_report(app);
  const int usage = imucal::host::check_usage(app, argc, argv);  // help CMD, misspelt commands and flags
  if (usage >= 0) return usage;
  try {
    imucal::host::worker_threads();  // a bad IMUCAL_THREADS is refused before any work, by name
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::fprintf(stderr, "imucal: %s (see --help)\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "imucal: %s\n", e.what());
    return 1;
  }
  return 0;
}
