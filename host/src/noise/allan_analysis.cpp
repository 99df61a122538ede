// Runs the deviations and the fit on one axis; see allan_analysis.hpp.
#include "noise/allan_analysis.hpp"

#include <algorithm>
#include <limits>

#include "io/errors.hpp"

namespace imucal::host::noise {

AxisResult analyze_axis(const std::string& axis, const std::vector<double>& phase, const AllanOptions& opt) {
  AxisResult r;
  r.axis = axis;
  r.n_phase = phase.size();
  std::vector<std::vector<std::size_t>> grids;
  for (Deviation d : opt.deviations) {
    grids.push_back(averaging_factors(opt.taus, d, phase.size(), opt.tau0));
    r.factors.insert(r.factors.end(), grids.back().begin(), grids.back().end());
  }
  std::sort(r.factors.begin(), r.factors.end());
  r.factors.erase(std::unique(r.factors.begin(), r.factors.end()), r.factors.end());
  // The fit's OADEV factors ride along with the first OADEV grid: one sweep over the phase for both.
  const std::vector<std::size_t> fit_ms = opt.fit ? fit_factors(phase.size()) : std::vector<std::size_t>{};
  std::vector<DevPoint> fit_oadev;
  bool fit_done = !opt.fit;
  for (std::size_t k = 0; k < opt.deviations.size(); ++k) {
    DeviationSeries s{opt.deviations[k], {}};
    s.points.assign(r.factors.size(), DevPoint{std::numeric_limits<double>::quiet_NaN(), 0});
    std::vector<std::size_t> ms = grids[k];
    const bool with_fit = !fit_done && opt.deviations[k] == Deviation::oadev;
    if (with_fit) ms.insert(ms.end(), fit_ms.begin(), fit_ms.end());
    const std::vector<DevPoint> values = compute_at(opt.deviations[k], phase, opt.tau0, ms);
    for (std::size_t j = 0; j < grids[k].size(); ++j) {
      const auto at = std::lower_bound(r.factors.begin(), r.factors.end(), grids[k][j]) - r.factors.begin();
      s.points[static_cast<std::size_t>(at)] = values[j];
    }
    if (with_fit) {
      fit_oadev.assign(values.begin() + static_cast<std::ptrdiff_t>(grids[k].size()), values.end());
      fit_done = true;
    }
    r.series.push_back(std::move(s));
  }
  if (opt.fit) {
    try {
      r.fit = fit_oadev.size() == fit_ms.size() && !fit_ms.empty()
                  ? fit_noise_oadev(fit_oadev, phase.size(), opt.tau0, opt.fit_range)
                  : fit_noise(phase, opt.tau0, opt.fit_range);
      r.readings = slope_readings(*r.fit);
      r.sigmas = noise_term_sigmas(*r.fit);
    } catch (const InputError& e) {
      r.fit_error = e.what();
    }
  }
  return r;
}

}  // namespace imucal::host::noise
