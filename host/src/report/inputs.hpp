// What `imucal report -i DIR` renders, found by content (never by file name alone): DIR is walked
// to kMaxDepth levels (hidden entries, symlinked directories and the report's own output skipped),
// and each *.json is parsed for its "format" key, each *.csv's first line read:
//   imucal.calibration            CAL.json (calibrate, simulate --truth, demo)
//   imucal.allan                  imucal allan -o OUT.json
//   imucal.evaluation             imucal evaluate --json
//   imucal.model                  imucal train (its MODEL.train.csv log: a CSV whose header starts
//                                 "epoch,learn_rate,train_loss"; paired by the stem MODEL)
//   imucal.experiment(-set)       imucal experiment
//   "# imucal evaluate --series"  imucal evaluate --series (the CSV's first line)
// Files above kMaxBytes and JSON that does not parse are skipped (listed in `skipped`).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace imucal::host::report {

inline constexpr int kMaxDepth = 4;
inline constexpr std::uintmax_t kMaxBytes = 256u << 20;

struct JsonInput {
  std::filesystem::path path;
  std::string rel;  // path relative to DIR, for the page
  nlohmann::json doc;
};

struct CsvInput {
  std::filesystem::path path;
  std::string rel;
};

struct Inputs {
  std::filesystem::path dir;
  std::vector<JsonInput> calibrations, allans, evaluations, models, experiments, experiment_sets;
  std::vector<CsvInput> training_logs, series;
  std::vector<std::string> skipped;  // "rel: why"
  std::size_t files_seen = 0;
  bool empty() const;
};

// Throws InputError when DIR is not a readable directory.
Inputs find_inputs(const std::filesystem::path& dir, const std::filesystem::path& exclude);

// A CSV with a header row ('#' lines before it skipped): the column names and the cells, numbers
// where they parse (NaN for empty or text cells), text kept beside them.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;     // [row][column]
  std::vector<std::vector<std::string>> text;  // [row][column]
  int column(const std::string& name) const;   // -1 when absent
};
CsvTable read_csv_table(const std::filesystem::path& path);

}  // namespace imucal::host::report
