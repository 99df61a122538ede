// Running one experiment into DIR: every step in order inside DIR.tmp.<pid>/ (each an imucal
// child process, a written file or window means; its console output in logs/NN-NAME.log), then
// the tables and figures from the steps' outputs, then experiment.json (docs/interfaces.md 6.7);
// the folder is renamed to DIR only when all of that succeeded, so DIR is never half-written.
// A failing step is named with its exit status and its log (kept under DIR.failed/ for reading).
#pragma once

#include <string>

#include "experiment/config.hpp"

namespace imucal::host::experiment {

struct RunOptions {
  std::string out_dir;
  double scale = 1.0;   // --scale K: durations and epochs times K on top of the config's size
  int nice = 10;        // niceness added to every step's process
  bool force = false;   // replace an existing DIR (after the new run succeeded)
  bool quiet = false;   // no progress lines on stdout
  std::string command;  // the command line, for experiment.json
  std::string version;  // imucal's version string
};

struct RunResult {
  double seconds = 0;
  std::size_t tables = 0, figures = 0, steps = 0;
};

// Refuses an existing DIR without `force` before anything runs.
RunResult run_experiment(const Config& c, const RunOptions& o);

}  // namespace imucal::host::experiment
