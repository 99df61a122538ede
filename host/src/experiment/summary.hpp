// The tables of an experiment, made from its steps' ordinary outputs (paths relative to the run
// folder). Each spec in the config's "tables" has a "kind":
//   calibration  CAL.json against the simulator's truth CAL.json: bias (deg/h, ug) and scale factor
//                (%, M_ii - 1) per axis: truth, estimate, error, 1-sigma (quality.<s>.sigma),
//                |error| / sigma, the thesis's value; three tables (gyro bias, accel bias, scale)
//   evaluation   imucal.evaluation JSONs: a row per test, a column per model row (or the best of
//                several, with its name), the metric gyro deg/h or accel ug
//   angle        `apply` outputs: the integrated rate error e(t) = int (w - w_true) dt on one axis,
//                coarsely aligned at the first sample (e(0) = 0), RMS or final |e| in deg
//   training     MODEL.json training blocks: epochs, stop reason, RMSE per part
//   options      a training config against the thesis's training options (Tables 5.3-5.8)
// Every spec key is checked (unknown keys refused by name).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace imucal::host::experiment {

// The "tables" array of experiment.json (docs/interfaces.md 6.7).
nlohmann::ordered_json build_tables(const nlohmann::json& specs, const std::string& run_dir,
                                    const std::string& source);

}  // namespace imucal::host::experiment
