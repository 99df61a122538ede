// Confidence of Allan estimates (noise/chi_squared.hpp, noise/edf.hpp): the chi-squared CDF and
// quantile against closed forms and table values, Howe's OADEV edf against the scatter of
// OADEV over many white-FM and random-walk-FM records (var(s^2 / sigma^2) = 2 / edf), and the
// 68.3 % interval's coverage of the true deviation.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "noise/chi_squared.hpp"
#include "noise/deviation.hpp"
#include "noise/edf.hpp"

using namespace imucal::host::noise;

TEST_CASE("chi-squared CDF and quantile", "[allan][edf]") {
  // nu = 2: CDF = 1 - exp(-x/2), quantile = -2 ln(1 - p).
  for (double p : {0.025, 0.1587, 0.5, 0.8413, 0.975}) {
    CHECK(chi2_quantile(p, 2.0) == Approx(-2.0 * std::log(1.0 - p)).epsilon(1e-9));
  }
  CHECK(chi2_cdf(3.0, 2.0) == Approx(1.0 - std::exp(-1.5)).epsilon(1e-12));
  // Table values (Abramowitz & Stegun 26.8).
  CHECK(chi2_quantile(0.975, 10.0) == Approx(20.4832).epsilon(1e-5));
  CHECK(chi2_quantile(0.025, 10.0) == Approx(3.24697).epsilon(1e-5));
  CHECK(chi2_quantile(0.95, 100.0) == Approx(124.342).epsilon(1e-5));
  CHECK(chi2_quantile(0.05, 100.0) == Approx(77.9295).epsilon(1e-5));
  CHECK(chi2_quantile(0.5, 1.0) == Approx(0.454936).epsilon(1e-5));
  // Large nu: Wilson-Hilferty is accurate to ~1e-5 there.
  const double nu = 5000.0, z = 1.0;
  const double wh = nu * std::pow(1.0 - 2.0 / (9.0 * nu) + z * std::sqrt(2.0 / (9.0 * nu)), 3.0);
  CHECK(chi2_quantile(0.841344746, nu) == Approx(wh).epsilon(1e-5));
}

TEST_CASE("Howe's edf: closed-form values", "[allan][edf]") {
  // White FM, N = 1001, m = 128: (3000/256 - 2*999/1001) * 4 m^2 / (4 m^2 + 5) = 9.7222
  CHECK(oadev_edf(1001, 128, 0) == Approx(9.7222).epsilon(1e-4));
  CHECK(oadev_edf(1001, 1, -1) ==
        Approx(2.0 * 999.0 * 999.0 / (2.3 * 1001.0 - 4.9)).epsilon(1e-12));  // 868.8
  CHECK(oadev_edf(1001, 10, -1) == Approx(5.0 * 1001.0 * 1001.0 / (40.0 * 1031.0)).epsilon(1e-12));
  CHECK(oadev_edf(1001, 100, 2) == Approx(1002.0 * 801.0 / (2.0 * 901.0)).epsilon(1e-12));
  CHECK(oadev_edf(1001, 400, -2) >= 1.0);
  NoiseTerms t;
  t.quantization = 1e-3;
  t.white = 1e-3;
  t.bias_instability = 1e-4;
  CHECK(dominant_alpha(t, 1e-3) == 2);
  CHECK(dominant_alpha(t, 10.0) == 0);
  CHECK(dominant_alpha(t, 1e4) == -1);
}

namespace {

// OADEV^2 at factor m over `reps` records of n rate samples: the relative variance of the
// estimate and the fraction of 68.3 % intervals (Howe's edf, alpha) covering the true sigma.
struct Scatter {
  double rel_var = 0.0, coverage = 0.0, edf = 0.0;
};

Scatter scatter(int alpha, std::size_t n, std::size_t m, int reps) {
  std::mt19937_64 rng(42 + m);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> est;
  for (int r = 0; r < reps; ++r) {
    std::vector<double> x(n + 1, 0.0);
    double y = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      y = alpha == 0 ? g(rng) : y + g(rng);
      x[k + 1] = x[k] + y;
    }
    est.push_back(std::pow(compute(Deviation::oadev, x, 1.0, m).value, 2));
  }
  // The true Allan variance: white FM sigma^2 = 1/tau; RW FM (unit steps) sigma^2 = (2 m^2 + 1) / (6 m).
  const double md = static_cast<double>(m);
  const double truth = alpha == 0 ? 1.0 / md : (2.0 * md * md + 1.0) / (6.0 * md);
  double s = 0.0, s2 = 0.0;
  int covered = 0;
  const double edf = oadev_edf(n + 1, m, alpha);
  for (double e : est) {
    s += e / truth;
    s2 += (e / truth) * (e / truth);
    const Interval ci = deviation_interval(std::sqrt(e), edf);
    covered += ci.lo <= std::sqrt(truth) && std::sqrt(truth) <= ci.hi ? 1 : 0;
  }
  const double mean = s / reps;
  return {s2 / reps - mean * mean, static_cast<double>(covered) / reps, edf};
}

}  // namespace

TEST_CASE("Howe's edf matches the scatter of OADEV, and its intervals cover the truth", "[allan][edf]") {
  for (const auto& [alpha, m] : {std::pair<int, std::size_t>{0, 1}, {0, 16}, {0, 128}, {-2, 8}, {-2, 64}}) {
    const Scatter s = scatter(alpha, 1000, m, 600);
    INFO("alpha " << alpha << " m " << m << ": edf " << s.edf << ", 2/edf " << 2.0 / s.edf << ", observed "
                  << s.rel_var << ", coverage " << s.coverage);
    CHECK(s.rel_var == Approx(2.0 / s.edf).epsilon(0.2));
    CHECK(s.coverage > 0.62);
    CHECK(s.coverage < 0.75);
  }
}
