// `imucal report -i DIR -o OUT`: a self-contained HTML report of a run directory (an experiment's,
// or a user's own calibrate / allan / train / evaluate outputs): report/write_report.hpp does the
// work; this file declares the flags and prints the summary (docs/reports.md).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "report/write_report.hpp"

namespace imucal::host {
namespace {

struct ReportArgs {
  std::string input, output, title = "imucal report";
};

void run_report(const ReportArgs& a) {
  const report::ReportSummary s = report::write_report(a.input, a.output, a.title);
  std::string out = a.output;
  while (out.size() > 1 && out.back() == '/') out.pop_back();
  std::printf(
      "imucal report: %s -> %s/index.html: %zu calibration, %zu noise, %zu training, %zu evaluation (%zu "
      "over "
      "time), %zu experiment section(s), %zu image(s)\n",
      a.input.c_str(), out.c_str(), s.calibrations, s.allans, s.trainings, s.evaluations, s.series,
      s.experiments, s.images);
  for (const std::string& n : s.notes) std::fprintf(stderr, "imucal report: note: %s\n", n.c_str());
}

}  // namespace

void register_report(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "A self-contained HTML report (OUT/index.html, PNG figures beside it; views offline) of a run\n"
      "directory: every imucal.calibration, imucal.allan, imucal.evaluation, imucal.model (+ its\n"
      "MODEL.train.csv log), imucal.experiment JSON and evaluate --series CSV found in DIR (up to 4\n"
      "folders deep), recognised by content. Calibration: parameters with 1-sigma (deg/h, ug, ppm,\n"
      "mrad), residual per pose, pose geometry; noise: Allan deviation per axis with confidence bars,\n"
      "fit and slope readings; training: RMSE per epoch per output (deg/h, ug); evaluation: the table\n"
      "against the oracle, predicted vs reference over time with the thesis's bias bounds. Figures\n"
      "need gnuplot. OUT is replaced only when it is an earlier report (or empty).");
  cmd->add_option("-i,--input", args->input, "run directory to report on")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("-o,--output", args->output, "report folder to write (OUT/index.html)")->required();
  cmd->add_option("--title", args->title, "the page's title")->capture_default_str();
  cmd->callback([args] { run_report(*args); });
}

}  // namespace imucal::host
