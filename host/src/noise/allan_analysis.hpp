// One axis through the Allan analysis: the requested deviations on their tau grids (merged into
// one ascending tau list; a deviation is null where its own grid has no point) and, optionally,
// the five-term noise fit on the overlapping Allan variance with the IEEE 952 slope readings beside
// it. Input is phase (see phase.hpp). A fit that cannot be made on this axis (a constant channel,
// too short a record) leaves `fit` empty and says why in `fit_error`; the deviations stand.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "noise/deviation.hpp"
#include "noise/noise_fit.hpp"
#include "noise/slope_readings.hpp"
#include "noise/tau_grid.hpp"
#include "noise/term_sigma.hpp"

namespace imucal::host::noise {

struct AllanOptions {
  std::vector<Deviation> deviations{Deviation::oadev};
  TauSpec taus;
  double tau0 = 1.0;  // s
  bool fit = true;
  FitRange fit_range;  // taus left out of the fit (filter_region.hpp)
};

struct DeviationSeries {
  Deviation deviation;
  std::vector<DevPoint> points;  // one per AxisResult::factors entry; n = 0 and NaN off its grid
};

struct AxisResult {
  std::string axis;
  std::size_t n_phase = 0;
  std::vector<std::size_t> factors;  // averaging factors m, ascending
  std::vector<DeviationSeries> series;
  std::optional<NoiseFit> fit;
  std::optional<NoiseTermSigmas> sigmas;  // the fitted terms' 1-sigma (term_sigma.hpp), with the fit
  std::string fit_error;                  // why there is no fit (opt.fit true), else ""
  SlopeReadings readings;
};

AxisResult analyze_axis(const std::string& axis, const std::vector<double>& phase, const AllanOptions& opt);

}  // namespace imucal::host::noise
