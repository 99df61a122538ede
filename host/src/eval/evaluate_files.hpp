// `imucal evaluate` behind its flags: the blob files (named by --name, else their file stem),
// each recording read in any format (read_evaluation_recording; NaN/inf samples kept) and evaluated in turn
// (evaluation.hpp; a recording without truth columns, or any with --protocol: the truth-less checks,
// truthless_checks.hpp), its table handed to the caller as soon as it is ready (a blank line between
// tables), and the `imucal.evaluation` v1 JSON written atomically at the end, only when every recording
// succeeded.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "eval/evaluation.hpp"
#include "io/readers/read_recording.hpp"
#include "protocol/match_protocol.hpp"

namespace imucal::host::eval {

struct EvaluateFilesOptions {
  std::vector<std::string> inputs;  // recordings with truth columns (imutk: none, read.acc_path/gyro_path)
  std::string format = "csv";       // any of readers::format_names()
  readers::ReadOptions read;        // units, rate, imutk files, warnings
  std::vector<std::string> models;  // blob files
  std::vector<std::string> names;   // one per model, or none (file stems)
  std::string json;                 // "": no JSON
  std::string series;               // "": no --series CSV (window_series.hpp), else written with the JSON
  EvaluateOptions eval;
  std::string protocol;          // --protocol: also the truth-less checks (eval/truthless_checks.hpp)
  protocol::MatchOptions match;  // its segmentation
  bool force = false;            // evaluate despite pairing faults (apply/blob_pairing.hpp)
  std::function<void(const std::string&)> warn;  // where the faults let through by force go
};

// One recording for evaluation through the one reader (NaN/inf samples kept, the runtime flags
// them): any --format, t from the file, else counter / rate, else row / rate.
Recording read_evaluation_recording(const std::string& format, const std::string& path,
                                    const readers::ReadOptions& opt);

// Throws InputError on a recording not held in a blob's units (apply/recording_units.hpp), a --name count
// that does not match the models, a refused blob or a bad recording; the tables of the recordings before it
// have been handed to `print` by then.
void evaluate_files(const EvaluateFilesOptions& opt, const std::function<void(const std::string&)>& print);

}  // namespace imucal::host::eval
