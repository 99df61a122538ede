// `imucal evaluate` in process: corrections side by side on recordings with truth columns
// (docs/evaluation.md). For every test recording the rows are:
//   raw                 the measured samples as they are
//   <model>             the target runtime (x86 build, float32) with that blob: Eq. 2.13/2.14 + its network
//   <model> classical   the same blob's calibration alone (its nn section dropped), when it has a
//                       network and a calibration that is not the identity
//   oracle              the simulator's true deterministic errors removed (eval/oracle.hpp), when the
//                       recording carries imu_spec metadata
// each with correction_error() over the same samples.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/correction_error.hpp"
#include "eval/window_series.hpp"
#include "io/recording.hpp"

namespace imucal::host::eval {

struct NamedBlob {
  std::string name;
  std::vector<std::uint8_t> bytes;
  std::string source;  // file, for messages
};

struct EvaluationRow {
  std::string name;
  CorrectionError error;
  WindowSeries series;  // filled only with EvaluateOptions::series (window_series.hpp)
};

struct TestEvaluation {
  std::string source;
  std::vector<EvaluationRow> rows;
  const EvaluationRow* find(const std::string& name) const;
};

struct EvaluateOptions {
  double window_s = 1.0;
  bool classical_part = true;  // add "<model> classical" rows for blobs with a network
  bool oracle = true;          // add the oracle row when the recording allows it
  bool raw = true;
  bool series = false;  // also each row's window means (evaluate --series)
};

// Throws InputError when a blob is refused by the runtime's loader or the recording lacks columns.
TestEvaluation evaluate_recording(const Recording& test, const std::vector<NamedBlob>& models,
                                  const EvaluateOptions& opt);

// A fixed-width text table (deg/h, ug) and the `imucal.evaluation` v1 JSON.
std::string evaluation_table(const TestEvaluation& ev);
nlohmann::json evaluation_to_json(const std::vector<TestEvaluation>& evs, const EvaluateOptions& opt);

}  // namespace imucal::host::eval
