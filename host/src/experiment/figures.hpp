// Figure data of an experiment: series/<id>.csv (header row, numbers only) and the figure's entry
// in experiment.json. A figure spec ("figures" in the config) is
//   {"id", "title", "quantity": "rate" | "angle" | "signal", "channels": ["gx", ...],
//    "sources": [{"csv": "apply/x.csv", "label": "network"}, ...], "bounds": [...], "max_points": N}
// rate:  y = the block means of (corrected - truth) per channel (rad/s or m/s^2), blocks of
//        ceil(samples / max_points) samples (the thesis's Figs. 5.11, 5.13 "predicted - reference");
// angle: y = e(t) = int (w - w_true) dt per gyro channel in rad, aligned at the first sample
//        (Figs. 5.29-5.32), sampled every block;
// signal: y = the block means of the named columns themselves (gx..az, true_gx..true_az in
//        rad/s or m/s^2, true_heading in rad; one unit per figure): the thesis's plots of the
//        data (Figs. 5.3, 5.4, 5.9, 5.19, 5.24, 5.28, 5.33). x = t (s) at the block's middle.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace imucal::host::experiment {

nlohmann::ordered_json build_figures(const nlohmann::json& specs, const std::string& run_dir,
                                     const std::string& source);

}  // namespace imucal::host::experiment
