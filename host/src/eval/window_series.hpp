// `imucal evaluate --series OUT.csv` (docs/evaluation.md): the corrected and the true samples of
// every row averaged over the evaluation's windows, for plots of predicted vs reference and of
// predicted minus reference over time (thesis Figs. 5.11, 5.13). Window k holds the k-th run of
// `window_s * rate` consecutive finite samples (the windows of correction_error.hpp's rms_window):
//   t_k = mean t of its samples (s),  y_k = mean corrected (rad/s, m/s^2),  r_k = mean truth
// so y_k - r_k is the window's mean error, whose RMS over k is rms_window.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "io/recording.hpp"

namespace imucal::host::eval {

struct WindowSeries {
  std::vector<double> t;                        // s
  std::array<std::vector<double>, 6> y, truth;  // gx gy gz (rad/s), ax ay az (m/s^2)
};

// Throws InputError like correction_error (columns, window length).
WindowSeries window_series(const Recording& corrected, double window_s);

// The CSV of every (test, row, series): a `#` line with the window and the units, then
// `test,row,t_s,gx,gy,gz,ax,ay,az,true_gx,true_gy,true_gz,true_ax,true_ay,true_az`, %.9g numbers.
// Commas in a test or row name are written as ';'.
struct NamedSeries {
  std::string test, row;
  WindowSeries series;
};
std::string window_series_csv(const std::vector<NamedSeries>& all, double window_s);

}  // namespace imucal::host::eval
