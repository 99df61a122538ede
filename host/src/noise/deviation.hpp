// The Allan family of deviations, computed from PHASE data x[0..N-1] (for a gyro: angle, rad; for
// an accelerometer: velocity, m/s; for a clock: time error, s) sampled every tau0 seconds, at the
// averaging factor m (tau = m * tau0). Rate data y (rad/s, m/s^2, fractional frequency) becomes
// phase by x[0] = 0, x[k+1] = x[k] + y[k] * tau0 (see phase.hpp). Formulas of NIST SP 1065
// (Riley, "Handbook of Frequency Stability Analysis"), the ones Stable32 implements:
//   OADEV^2 = sum_{i=0}^{N-2m-1} (x[i+2m] - 2 x[i+m] + x[i])^2 / (2 tau^2 (N-2m))   [thesis Eq.
//             2.7-2.9 in the corrected form of the errata], n = N - 2m terms
//   ADEV:   the same on x decimated by m (non-overlapping), n = floor((N-1)/m) - 1
//   MDEV^2 = sum_{j=0}^{N-3m} (sum_{i=j}^{j+m-1} (x[i+2m] - 2 x[i+m] + x[i]))^2
//             / (2 m^2 tau^2 (N-3m+1)),                                      n = N - 3m + 1
//   TDEV   = tau / sqrt(3) * MDEV (units of x),                              n = N - 3m + 1
//   OHDEV^2 = sum_{i=0}^{N-3m-1} (x[i+3m] - 3 x[i+2m] + 3 x[i+m] - x[i])^2 / (6 tau^2 (N-3m)),
//             n = N - 3m
//   HDEV:   the same on x decimated by m (non-overlapping), n = floor((N-1)/m) - 2
//   TOTDEV^2 = sum_{i=1}^{N-2} (x*[i-m] - 2 x*[i] + x*[i+m])^2 / (2 tau^2 (N-2)), n = N - 2, with
//             x* the sequence extended by reflection about both end points:
//             x*[-j] = 2 x[0] - x[j], x*[N-1+j] = 2 x[N-1] - x[N-1-j].
// Each evaluation is O(N) (MDEV keeps a running window sum in long double; sums of squares are
// blocked, see deviation.cpp) and allocates nothing.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace imucal::host::noise {

enum class Deviation { oadev, adev, mdev, hdev, ohdev, tdev, totdev };

const char* name(Deviation d);
std::optional<Deviation> parse_deviation(const std::string& s);
const std::vector<Deviation>& all_deviations();

struct DevPoint {
  double value = 0.0;  // the deviation (units of rate; TDEV: units of phase)
  std::size_t n = 0;   // number of terms in the sum; 0 when not computable
};

// Number of terms of deviation d at averaging factor m for N phase points (0 if none).
std::size_t term_count(Deviation d, std::size_t n_phase, std::size_t m);

// The deviation at tau = m * tau0 from phase x (N points). n = 0 and value NaN if no terms.
DevPoint compute(Deviation d, const std::vector<double>& x, double tau0, std::size_t m);

// compute(d, x, tau0, m) for every m of ms (any order, repeats allowed), bit for bit the same
// values. OADEV runs all factors in one cache-blocked sweep over x (deviation.cpp), several times
// faster than one compute() per factor on records larger than the cache; the others call compute().
std::vector<DevPoint> compute_at(Deviation d, const std::vector<double>& x, double tau0,
                                 const std::vector<std::size_t>& ms);

}  // namespace imucal::host::noise
