// experiments/thesis/<name>.json -> Config (config.hpp).
#include "experiment/config.hpp"

#include <algorithm>
#include <filesystem>

#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/json_read.hpp"
#include "io/nearest_name.hpp"

namespace imucal::host::experiment {
namespace fs = std::filesystem;

namespace {

Step parse_step(const JsonReader& r, const nlohmann::json& j, const std::string& key) {
  r.known_keys(j, key, {"name", "run", "write", "json", "window_means", "outputs"});
  Step s;
  s.name = r.string(j.at("name"), key + ".name");
  if (s.name.empty() || s.name.find_first_of("/ \t") != std::string::npos)
    r.fail(key + ".name", "must be a non-empty word without '/' or blanks (it names the step's log)");
  const int kinds = int(j.contains("run")) + int(j.contains("write")) + int(j.contains("window_means"));
  if (kinds != 1) r.fail(key, "needs exactly one of 'run', 'write', 'window_means'");
  if (j.contains("run")) {
    s.kind = Step::Kind::kRun;
    s.run = r.string(j.at("run"), key + ".run");
  } else if (j.contains("write")) {
    s.kind = Step::Kind::kWrite;
    s.write_path = r.string(j.at("write"), key + ".write");
    if (!j.contains("json")) r.fail(key + ".json", "is required with 'write' (the document to write)");
    s.json = j.at("json");
    s.outputs.push_back(s.write_path);
  } else {
    const auto& w = j.at("window_means");
    r.known_keys(w, key + ".window_means", {"input", "output", "samples"});
    s.kind = Step::Kind::kWindowMeans;
    s.means_input = r.string(w.at("input"), key + ".window_means.input");
    s.means_output = r.string(w.at("output"), key + ".window_means.output");
    if (w.contains("samples")) s.means_samples = r.positive(w.at("samples"), key + ".window_means.samples");
    s.outputs.push_back(s.means_output);
  }
  if (j.contains("outputs")) {
    for (const auto& o : r.strings(j.at("outputs"), key + ".outputs"))
      if (std::find(s.outputs.begin(), s.outputs.end(), o) == s.outputs.end()) s.outputs.push_back(o);
  }
  for (const auto& o : s.outputs)
    if (o.empty() || fs::path(o).is_absolute() || o.find("..") != std::string::npos)
      r.fail(key + ".outputs", "'" + o + "' must be a path inside the run folder (relative, no '..')");
  return s;
}

}  // namespace

Config load_config(const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  JsonReader r(path);
  r.known_keys(j, "",
               {"format", "version", "name", "title", "thesis_section", "thesis_reference", "description",
                "scale", "steps", "tables", "figures"});
  for (const char* k : {"format", "version", "name", "title", "thesis_section", "description", "steps"})
    if (!j.contains(k)) r.fail(k, "is required");
  if (r.string(j.at("format"), "format") != "imucal.experiment-config")
    r.fail("format", "must be \"imucal.experiment-config\"");
  r.integer_in(j.at("version"), "version", 1, 1);
  Config c;
  c.source = path;
  c.name = r.string(j.at("name"), "name");
  const std::string stem = fs::path(path).stem().string();
  if (c.name != stem)
    r.fail("name", "is '" + c.name + "' but the file is " + stem + ".json: make them agree");
  c.title = r.string(j.at("title"), "title");
  c.thesis_section = r.string(j.at("thesis_section"), "thesis_section");
  if (j.contains("thesis_reference"))
    c.thesis_reference = r.string(j.at("thesis_reference"), "thesis_reference");
  c.description = r.string(j.at("description"), "description");
  if (j.contains("scale")) {
    const auto& s = j.at("scale");
    r.known_keys(s, "scale", {"factor", "note"});
    c.scale_factor = r.positive(s.at("factor"), "scale.factor");
    c.scale_note = s.contains("note") ? r.string(s.at("note"), "scale.note") : "";
  } else {
    c.scale_note = "full size";
  }
  const auto& steps = j.at("steps");
  if (!steps.is_array() || steps.empty()) r.fail("steps", "must be a non-empty array");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    c.steps.push_back(parse_step(r, steps[i], "steps[" + std::to_string(i) + "]"));
    for (std::size_t k = 0; k + 1 < c.steps.size(); ++k)
      if (c.steps[k].name == c.steps.back().name)
        r.fail("steps[" + std::to_string(i) + "].name", "'" + c.steps.back().name + "' is used twice");
  }
  if (j.contains("tables")) {
    if (!j.at("tables").is_array()) r.fail("tables", "must be an array");
    c.tables = j.at("tables");
  }
  if (j.contains("figures")) {
    if (!j.at("figures").is_array()) r.fail("figures", "must be an array");
    c.figures = j.at("figures");
  }
  return c;
}

std::vector<Config> load_all(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(dir +
                     ": no experiments folder here (expected experiments/thesis/*.json): give "
                     "--experiments-dir DIR");
  std::vector<Config> all;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".json") all.push_back(load_config(e.path().string()));
  if (all.empty()) throw InputError(dir + ": no *.json experiment configs in this folder");
  // Sections compare as number lists: 5.3.4 after 5.3.1, 5.10 after 5.9.
  auto parts = [](const std::string& s) {
    std::vector<int> v;
    std::size_t p = 0;
    while (p < s.size()) {
      v.push_back(std::atoi(s.c_str() + p));
      p = s.find('.', p);
      if (p == std::string::npos) break;
      ++p;
    }
    return v;
  };
  std::stable_sort(all.begin(), all.end(), [&](const Config& a, const Config& b) {
    const auto pa = parts(a.thesis_section), pb = parts(b.thesis_section);
    return pa != pb ? pa < pb : a.name < b.name;
  });
  return all;
}

Config load_named(const std::string& dir, const std::string& name) {
  const fs::path p = fs::path(dir) / (name + ".json");
  std::error_code ec;
  if (name.find('/') == std::string::npos && fs::is_regular_file(p, ec)) return load_config(p.string());
  std::vector<std::string> names;
  if (fs::is_directory(dir, ec))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown experiment '" + name + "'" + did_you_mean(name, names) + " in " + dir +
                   ": `imucal experiment --list` names them (" + known + ")");
}

}  // namespace imucal::host::experiment
