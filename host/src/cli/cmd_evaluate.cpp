// `imucal evaluate`: corrections side by side against a recording's truth columns (docs/evaluation.md).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>

#include "cli/commands.hpp"
#include "eval/evaluation.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "model/blob_file.hpp"

namespace imucal::host {
namespace {

struct EvaluateArgs {
  std::vector<std::string> inputs, models, names;
  std::string json;
  double window_s = 1.0;
  bool no_classical = false, no_oracle = false;
};

void run_evaluate(const EvaluateArgs& a) {
  if (!a.names.empty() && a.names.size() != a.models.size()) {
    throw InputError("--name given " + std::to_string(a.names.size()) + " times for " +
                     std::to_string(a.models.size()) + " --model files: give one name per model or none");
  }
  std::vector<eval::NamedBlob> blobs;
  for (std::size_t i = 0; i < a.models.size(); ++i) {
    blobs.push_back({a.names.empty() ? std::filesystem::path(a.models[i]).stem().string() : a.names[i], read_blob_file(a.models[i]), a.models[i]});
  }
  eval::EvaluateOptions opt;
  opt.window_s = a.window_s;
  opt.classical_part = !a.no_classical;
  opt.oracle = !a.no_oracle;
  CsvReadOptions csv;
  csv.allow_non_finite = true;
  std::vector<eval::TestEvaluation> evs;
  for (const std::string& in : a.inputs) {
    evs.push_back(eval::evaluate_recording(read_csv(in, csv), blobs, opt));
    std::fputs(eval::evaluation_table(evs.back()).c_str(), stdout);
    if (&in != &a.inputs.back()) std::fputs("\n", stdout);
  }
  if (!a.json.empty()) {
    AtomicFile f(a.json);
    f.write(eval::evaluation_to_json(evs, opt).dump(2) + "\n");
    f.commit();
  }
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
      "averaged down), RMS per sample, mean; '/oracle' = the window RMS over the oracle's.");
  cmd->add_option("-i,--input", args->inputs, "csv recording(s) with truth columns")->required()->check(CLI::ExistingFile);
  cmd->add_option("-m,--model", args->models, "blob file(s) (imucal export / imucal train)")->check(CLI::ExistingFile);
  cmd->add_option("--name", args->names, "row name for each --model, in order (default: file stem)");
  cmd->add_option("--window", args->window_s, "averaging window, s (default 1)")->check(CLI::PositiveNumber);
  cmd->add_flag("--no-classical", args->no_classical, "no '<name> classical' rows");
  cmd->add_flag("--no-oracle", args->no_oracle, "no oracle row");
  cmd->add_option("--json", args->json, "also write the figures as imucal.evaluation v1 JSON");
  cmd->callback([args] { run_evaluate(*args); });
}

}  // namespace imucal::host
