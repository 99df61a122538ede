// Finding what a run directory holds: see inputs.hpp.
#include "report/inputs.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "io/errors.hpp"

namespace imucal::host::report {
namespace {

namespace fs = std::filesystem;

std::string first_line(const fs::path& p) {
  std::ifstream f(p);
  std::string line;
  std::getline(f, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

void walk(const fs::path& dir, const fs::path& root, const fs::path& exclude, int depth, Inputs& in) {
  std::vector<fs::directory_entry> entries;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) entries.push_back(*it);
  std::sort(entries.begin(), entries.end(),
            [](const fs::directory_entry& a, const fs::directory_entry& b) { return a.path() < b.path(); });
  for (const fs::directory_entry& e : entries) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    if (name.find(".tmp.") != std::string::npos) continue;  // a temporary being written
    std::error_code e2;
    if (!exclude.empty() && fs::equivalent(e.path(), exclude, e2)) continue;
    const std::string rel = fs::relative(e.path(), root, e2).string();
    if (e.is_symlink(e2) && e.is_directory(e2)) continue;
    if (e.is_directory(e2)) {
      if (depth < kMaxDepth) walk(e.path(), root, exclude, depth + 1, in);
      continue;
    }
    if (!e.is_regular_file(e2)) continue;
    const std::string ext = e.path().extension().string();
    if (ext != ".json" && ext != ".csv") continue;
    ++in.files_seen;
    if (e.file_size(e2) > kMaxBytes) {
      in.skipped.push_back(rel + ": larger than 256 MB");
      continue;
    }
    if (ext == ".csv") {
      const std::string head = first_line(e.path());
      if (head.rfind("epoch,learn_rate,train_loss", 0) == 0) in.training_logs.push_back({e.path(), rel});
      if (head.rfind("# imucal evaluate --series", 0) == 0) in.series.push_back({e.path(), rel});
      continue;
    }
    std::ifstream f(e.path());
    nlohmann::json doc = nlohmann::json::parse(f, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) continue;  // not JSON, or not an imucal document
    const auto fmt = doc.find("format");
    if (fmt == doc.end() || !fmt->is_string()) continue;
    const std::string format = *fmt;
    JsonInput j{e.path(), rel, std::move(doc)};
    if (format == "imucal.calibration")
      in.calibrations.push_back(std::move(j));
    else if (format == "imucal.allan")
      in.allans.push_back(std::move(j));
    else if (format == "imucal.evaluation")
      in.evaluations.push_back(std::move(j));
    else if (format == "imucal.model")
      in.models.push_back(std::move(j));
    else if (format == "imucal.experiment")
      in.experiments.push_back(std::move(j));
    else if (format == "imucal.experiment-set")
      in.experiment_sets.push_back(std::move(j));
  }
}

}  // namespace

bool Inputs::empty() const {
  return calibrations.empty() && allans.empty() && evaluations.empty() && models.empty() &&
         experiments.empty() && experiment_sets.empty() && training_logs.empty() && series.empty();
}

Inputs find_inputs(const fs::path& dir, const fs::path& exclude) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(dir.string() + ": not a directory (report -i takes a run directory: an experiment's " +
                     "-o DIR, or a folder with calibrate / allan / train / evaluate outputs)");
  Inputs in;
  in.dir = dir;
  walk(dir, dir, exclude, 0, in);
  return in;
}

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

CsvTable read_csv_table(const fs::path& path) {
  std::ifstream f(path);
  if (!f) throw InputError(path.string() + ": cannot read");
  CsvTable t;
  std::string line;
  bool header = false;
  while (std::getline(f, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells = split(line);
    for (std::string& c : cells) {
      const auto a = c.find_first_not_of(" \t"), b = c.find_last_not_of(" \t");
      c = a == std::string::npos ? std::string() : c.substr(a, b - a + 1);
    }
    if (!header) {
      t.columns = cells;
      header = true;
      continue;
    }
    std::vector<double> v(t.columns.size(), NAN);
    for (std::size_t i = 0; i < cells.size() && i < v.size(); ++i) {
      if (cells[i].empty()) continue;
      char* end = nullptr;
      const double x = std::strtod(cells[i].c_str(), &end);
      if (end != nullptr && *end == '\0') v[i] = x;
    }
    cells.resize(t.columns.size());
    t.values.push_back(std::move(v));
    t.text.push_back(std::move(cells));
  }
  if (!header) throw InputError(path.string() + ": no header row");
  return t;
}

}  // namespace imucal::host::report
