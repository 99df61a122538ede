// The outputs of `imucal allan`:
//  JSON  {"format": "imucal.allan", "version": 1, "source", "data_type", "tau0": s, "rate_hz",
//         "deviations": [...], "taus": "octave|decade|all|list",
//         "axes": {"<axis>": {"tau": [s], "<dev>": [...], "n": [terms of the first deviation],
//                             "n_<dev>": [terms], "unit": rate unit, "tdev_unit": phase unit}},
//         "noise": {"<axis>": {"quantization": T, "white": T, "bias_instability": T,
//                              "random_walk": T, "ramp": T}}        (noise_units.hpp for T)
//         "noise_fit": {"<axis>": {"points", "tau_min", "tau_max", "rms_rel_residual", "fitted_to",
//                                  "weights", "tau_cut", "cut", "cut_note", "points_excluded",
//                                  "pinned_at_zero", "warnings",
//                                  "curve": {"tau", "oadev", "oadev_lo", "oadev_hi", "edf",
//                                            "alpha", "used"}}},
//         "noise_fit_failed": {"<axis>": message},           (axes whose fit could not be made)
//         "slope_readings": {"<axis>": {"white"|"bias_instability"|"random_walk": {"value", "lo",
//                            "hi", "unit", "customary", "customary_lo", "customary_hi",
//                            "customary_unit", "tau", "edf", "slope", "slope_sigma" (1-sigma of
//                            the local slope from the points' edf; null: unknown), "on_slope"
//                            (slope within the line's tolerance and resolved to it), "interval_of":
//                            "term" (on_slope) | "deviation" (lo / hi bound the deviation at tau
//                            only: the reading is an upper bound of the term), "line"}}},
//         "static_check": {"static", "checked", "findings", "motion_allowed"}}
//        A deviation that has no point at a tau of the merged list is null there, n 0.
//  CSV   axis,tau_s,<dev>,n_<dev>,...   one row per axis and tau, empty cells for null.
//  Kalibr imu.yaml: noise densities and random walks (continuous time, SI), the largest of the
//        three axes of each sensor (conservative), and update_rate in Hz. A term the fit pinned at 0
//        is never written as 0 (a filter would treat the bias as constant): the axis contributes
//        its bound instead, for K the +1/2 line through the longest fitted tau,
//        K <= sigma(tau_max) sqrt(3 / tau_max), for N the -1/2 line reading; a comment says so.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "noise/allan_analysis.hpp"
#include "noise/static_check.hpp"

namespace imucal::host::noise {

struct AllanRun {
  std::string source;
  std::string sensor_id;           // the recording's (metadata sensor_id); "" = none stated: not written
  std::string data_type = "rate";  // rate | angle
  std::string taus = "octave";
  double tau0 = 1.0;
  std::vector<Deviation> deviations;
  std::vector<AxisResult> axes;
  StaticCheck static_check;
  bool motion_allowed = false;
  std::vector<std::string> warnings;  // printed after the outputs are written (allan_pipeline.hpp)
};

nlohmann::ordered_json allan_json(const AllanRun& run);
std::string allan_csv(const AllanRun& run);
// Throws InputError when no gyro (gx gy gz) or accel (ax ay az) axis has a noise fit.
std::string kalibr_yaml(const AllanRun& run);

}  // namespace imucal::host::noise
