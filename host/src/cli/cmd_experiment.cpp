// `imucal experiment --list | NAME -o DIR | --all -o DIR`: the thesis's chapter-5 experiments by
// name (host/src/experiment/, configs in experiments/thesis/, docs/experiments.md). Each runs its
// steps as child processes of this executable and writes DIR/experiment.json (tables with units,
// figure series, the steps and their logs: docs/interfaces.md 6.7) only when every step succeeded.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/commands.hpp"
#include "cli/numeric_checks.hpp"
#include "experiment/config.hpp"
#include "experiment/run_child.hpp"
#include "experiment/runner.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"

#ifndef IMUCAL_EXPERIMENTS_DIR
#define IMUCAL_EXPERIMENTS_DIR ""
#endif

namespace imucal::host {
namespace {
namespace fs = std::filesystem;

struct ExperimentArgs {
  std::string name, out, dir;
  bool list = false, all = false, force = false, quiet = false;
  double scale = 1.0;
  int nice = 10;
};

// --experiments-dir, else $IMUCAL_EXPERIMENTS_DIR, else <exe>/../share/imucal/experiments/thesis
// (an installed tree), else the source tree's experiments/thesis fixed at build time.
std::string experiments_dir(const ExperimentArgs& a) {
  if (!a.dir.empty()) return a.dir;
  if (const char* e = std::getenv("IMUCAL_EXPERIMENTS_DIR"); e && *e) return e;
  std::error_code ec;
  const fs::path installed =
      fs::path(experiment::self_executable()).parent_path() / "../share/imucal/experiments/thesis";
  if (fs::is_directory(installed, ec)) return installed.lexically_normal().string();
  return IMUCAL_EXPERIMENTS_DIR;
}

void list(const std::string& dir) {
  const auto all = experiment::load_all(dir);
  std::printf("%-14s %-8s %-16s %s\n", "name", "section", "reference", "description");
  for (const auto& c : all)
    std::printf("%-14s %-8s %-16s %s\n", c.name.c_str(), c.thesis_section.c_str(),
                c.thesis_reference.empty() ? "-" : c.thesis_reference.c_str(), c.description.c_str());
  std::printf("(%zu experiments in %s; imucal experiment NAME -o DIR runs one)\n", all.size(), dir.c_str());
}

experiment::RunOptions options(const ExperimentArgs& a, const std::string& out, const std::string& command) {
  experiment::RunOptions o;
  o.out_dir = out;
  o.scale = a.scale;
  o.nice = a.nice;
  o.force = a.force;
  o.quiet = a.quiet;
  o.command = command;
  o.version = "0.1.0";  // as `imucal --version` (host/src/cli/main.cpp)
  return o;
}

}  // namespace

void register_experiment(CLI::App& app) {
  auto a = std::make_shared<ExperimentArgs>();
  CLI::App* cmd = app.add_subcommand(
      "experiment",
      "Rerun an experiment of the thesis's chapter 5 by name on the simulated Xsens default (Table\n"
      "5.1; the nonlinear preset where the question needs it), with imucal's own best method and\n"
      "the oracle beside the thesis's. Writes DIR/experiment.json (tables with units, figure\n"
      "series in DIR/series/*.csv, every step's command, outputs and log in DIR/logs/), only when\n"
      "every step succeeded (docs/experiments.md). --list names them with their thesis sections.");
  cmd->add_option("name", a->name, "experiment name (see --list)");
  cmd->add_flag("--list", a->list, "list the experiments: name, thesis section and table, one line each");
  cmd->add_flag("--all", a->all,
                "run every experiment, one subfolder DIR/NAME each, and DIR/experiments.json");
  cmd->add_option("-o,--out-dir", a->out, "output folder DIR (refused if it exists, unless --force)");
  cmd->add_option("--scale", a->scale,
                  "multiply the config's durations and epochs by K (> 0; 1 = the documented size; tests use "
                  "small K). Recorded in experiment.json scale")
      ->capture_default_str()
      ->check(checks::positive());
  cmd->add_option(
      "--experiments-dir", a->dir,
      "folder of the experiment configs (*.json); default $IMUCAL_EXPERIMENTS_DIR, else the installed "
      "share/imucal/experiments/thesis, else " IMUCAL_EXPERIMENTS_DIR);
  cmd->add_option("--nice", a->nice, "niceness added to every step's process (0..19)")
      ->capture_default_str()
      ->check(CLI::Range(0, 19));
  cmd->add_flag("--force", a->force, "replace an existing DIR (only after the new run succeeded)");
  cmd->add_flag("-q,--quiet", a->quiet, "no progress lines");
  cmd->callback([a, cmd] {
    const std::string dir = experiments_dir(*a);
    if (a->list) {
      if (!a->name.empty() || a->all) throw InputError("experiment: --list takes no NAME and no --all");
      list(dir);
      return;
    }
    if (a->all == !a->name.empty())
      throw CLI::ValidationError("experiment",
                                 "give one NAME, or --all, or --list (imucal experiment --list)");
    if (a->out.empty()) throw CLI::RequiredError("-o,--out-dir");
    std::string extra;
    if (a->scale != 1.0) extra += " --scale " + cmd->get_option("--scale")->as<std::string>();
    if (a->all) {
      const auto all = experiment::load_all(dir);
      nlohmann::ordered_json index = nlohmann::ordered_json::array();
      std::error_code ec;
      fs::create_directories(a->out, ec);
      if (ec) throw InputError(a->out + ": cannot create: " + ec.message());
      for (const auto& c : all) {
        if (!a->quiet) std::printf("== %s (%s)\n", c.name.c_str(), c.thesis_section.c_str());
        const auto r =
            experiment::run_experiment(c, options(*a, (fs::path(a->out) / c.name).string(),
                                                  "imucal experiment " + c.name + " -o DIR" + extra));
        if (!a->quiet)
          std::printf("%s: %.1f s -> %s/%s/experiment.json\n", c.name.c_str(), r.seconds, a->out.c_str(),
                      c.name.c_str());
        index.push_back({{"name", c.name},
                         {"dir", c.name},
                         {"thesis_section", c.thesis_section},
                         {"title", c.title},
                         {"seconds", r.seconds}});
      }
      const nlohmann::ordered_json doc{
          {"format", "imucal.experiment-set"}, {"version", 1}, {"experiments", index}};
      write_file_atomic((fs::path(a->out) / "experiments.json").string(), doc.dump(1) + "\n");
      return;
    }
    const auto c = experiment::load_named(dir, a->name);
    const auto r =
        experiment::run_experiment(c, options(*a, a->out, "imucal experiment " + c.name + " -o DIR" + extra));
    std::printf(
        "imucal experiment %s (thesis %s): %zu steps, %zu tables, %zu figures, %.1f s -> "
        "%s/experiment.json\n",
        c.name.c_str(), c.thesis_section.c_str(), r.steps, r.tables, r.figures, r.seconds, a->out.c_str());
  });
}

}  // namespace imucal::host
