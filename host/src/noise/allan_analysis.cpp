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
  for (std::size_t k = 0; k < opt.deviations.size(); ++k) {
    DeviationSeries s{opt.deviations[k], {}};
    s.points.assign(r.factors.size(), DevPoint{std::numeric_limits<double>::quiet_NaN(), 0});
    for (std::size_t m : grids[k]) {
      const auto at = std::lower_bound(r.factors.begin(), r.factors.end(), m) - r.factors.begin();
      s.points[static_cast<std::size_t>(at)] = compute(opt.deviations[k], phase, opt.tau0, m);
    }
    r.series.push_back(std::move(s));
  }
  if (opt.fit) {
    try {
      r.fit = fit_noise(phase, opt.tau0, opt.fit_range);
      r.readings = slope_readings(*r.fit);
    } catch (const InputError& e) {
      r.fit_error = e.what();
    }
  }
  return r;
}

}  // namespace imucal::host::noise
