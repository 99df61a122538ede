// `imucal demo`: the main job, on the built-in simulated Xsens default (see demo/demo.hpp).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>

#include "cli/commands.hpp"
#include "cli/numeric_checks.hpp"
#include "demo/demo.hpp"
#include "io/errors.hpp"

namespace imucal::host {

void register_demo(CLI::App& app) {
  auto opt = std::make_shared<demo::DemoOptions>();
  opt->out_dir = "imucal-demo";
  CLI::App* cmd = app.add_subcommand(
      "demo",
      "Simulate the default Xsens MTi-G-710 (thesis Table 5.1) through a six-position and a\n"
      "rate-table test, calibrate it (Eq. 3.1-3.3 and least squares, with the Earth's rate and\n"
      "local gravity), export the blob, run the target runtime over an unseen dynamic trajectory\n"
      "and print true vs estimated parameters and the error raw / corrected / noise floor.\n"
      "Takes a few seconds; writes the blob, CAL.json and the C array to --out-dir.");
  cmd->add_option("--seed", opt->seed, "simulation seed (the committed models/ blob uses 1)")
      ->capture_default_str();
  cmd->add_option("--imu", opt->imu_spec, "SPEC.json overriding the default IMU (docs/imu-spec.md)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out-dir", opt->out_dir, "folder for the outputs (created if missing)")
      ->capture_default_str();
  cmd->add_option("--duration-scale", opt->duration_scale,
                  "scale the simulated hold times (< 1: faster, less accurate)")
      ->capture_default_str()
      ->check(checks::positive());
  cmd->callback([opt] {
    if (!opt->out_dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(opt->out_dir, ec);
      if (ec) throw InputError(opt->out_dir + ": cannot create: " + ec.message());
    }
    const demo::DemoResult r = demo::run_demo(*opt);
    const std::string report = demo::format_report(r);
    std::fwrite(report.data(), 1, report.size(), stdout);
  });
}

}  // namespace imucal::host
