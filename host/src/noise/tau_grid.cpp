// Tau grids; see tau_grid.hpp.
#include "noise/tau_grid.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/errors.hpp"

namespace imucal::host::noise {

TauSpec parse_tau_spec(const std::string& s) {
  TauSpec spec;
  if (s == "octave") return spec;
  if (s == "decade") {
    spec.kind = TauSpec::Kind::decade;
    return spec;
  }
  if (s == "all") {
    spec.kind = TauSpec::Kind::all;
    return spec;
  }
  spec.kind = TauSpec::Kind::list;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && item[used] == ' ') ++used;
    if (used == 0 || used != item.size() || !(v > 0.0) || !std::isfinite(v)) {
      throw InputError("--taus: expected octave, decade, all or a comma list of taus in seconds, got '" +
                       item + "'");
    }
    spec.taus_s.push_back(v);
  }
  if (spec.taus_s.empty()) throw InputError("--taus: empty list");
  return spec;
}

std::size_t max_factor_bound(Deviation d, std::size_t n_phase) {
  const std::size_t span = n_phase > 0 ? n_phase - 1 : 0;
  switch (d) {
    case Deviation::adev:
    case Deviation::hdev: return (span + 4) / 5;  // m < span / 5  <=>  m < ceil(span / 5)
    case Deviation::totdev: return (span + 1) / 2;
    default: return (span + 3) / 4;
  }
}

std::vector<std::size_t> averaging_factors(const TauSpec& spec, Deviation d, std::size_t n_phase,
                                           double tau0) {
  std::vector<std::size_t> ms;
  const std::size_t bound = max_factor_bound(d, n_phase);
  switch (spec.kind) {
    case TauSpec::Kind::octave:
      for (std::size_t m = 1; m < bound; m *= 2) ms.push_back(m);
      break;
    case TauSpec::Kind::decade:
      for (std::size_t dec = 1; dec < bound; dec *= 10) {
        for (std::size_t k : {1, 2, 4}) {
          if (dec * k < bound) ms.push_back(dec * k);
        }
      }
      break;
    case TauSpec::Kind::all:
      for (std::size_t m = 1; m < bound; m += 1 + m / 71) ms.push_back(m);
      break;
    case TauSpec::Kind::list:
      for (double t : spec.taus_s) {
        const double r = t / tau0;
        const double m = std::round(r);
        if (m < 1.0 || std::abs(r - m) > 1e-6 * m) {
          std::ostringstream msg;
          msg << "--taus: " << t << " s is not a whole multiple of tau0 = " << tau0 << " s";
          throw InputError(msg.str());
        }
        const auto mi = static_cast<std::size_t>(m);
        if (term_count(d, n_phase, mi) > 0) ms.push_back(mi);
      }
      std::sort(ms.begin(), ms.end());
      ms.erase(std::unique(ms.begin(), ms.end()), ms.end());
      break;
  }
  return ms;
}

}  // namespace imucal::host::noise
