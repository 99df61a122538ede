// An experiment of the thesis's chapter 5 as data: experiments/thesis/<name>.json names the
// experiment, its thesis section, its steps (imucal command lines run in the output folder, files
// it writes, window means of a recording) and the tables and figures made from the steps' outputs.
// Format: docs/experiments.md ("Config files"). Every key is checked; an unknown one is refused
// with the nearest valid key.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace imucal::host::experiment {

struct Step {
  enum class Kind { kRun, kWrite, kWindowMeans };
  std::string name;
  Kind kind = Kind::kRun;
  std::string run;                   // kRun: imucal arguments (no leading "imucal"), ${...} expanded
  std::string write_path;            // kWrite: file written from `json`
  nlohmann::json json;               // kWrite: the document (strings "${...}" expanded)
  std::string means_input;           // kWindowMeans: recording in
  std::string means_output;          // kWindowMeans: recording out
  double means_samples = 200;        // kWindowMeans: samples per window (scaled like a count: no)
  std::vector<std::string> outputs;  // files the step must leave, relative to the run folder
};

struct Config {
  std::string source;  // the config file
  std::string name, title, thesis_section, thesis_reference, description;
  double scale_factor = 1.0;  // of this config against the thesis's size
  std::string scale_note;
  std::vector<Step> steps;
  nlohmann::json tables = nlohmann::json::array();   // summary specs (summary.hpp)
  nlohmann::json figures = nlohmann::json::array();  // figure specs (figures.hpp)
};

Config load_config(const std::string& path);

// The configs of a folder (*.json), ordered by thesis section then name.
std::vector<Config> load_all(const std::string& dir);

// DIR/NAME.json, or an InputError naming the nearest known name and `imucal experiment --list`.
Config load_named(const std::string& dir, const std::string& name);

}  // namespace imucal::host::experiment
