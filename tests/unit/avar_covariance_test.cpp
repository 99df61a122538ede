// The covariance of two Allan variance estimates (noise/avar_covariance.hpp) against a direct sum
// over every pair of second differences, on the model's own phase covariance (model_edf.hpp); its
// diagonal against the exact edf; and against the scatter of OADEV over simulated records.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "noise/avar_covariance.hpp"
#include "noise/deviation.hpp"
#include "noise/model_edf.hpp"
#include "noise/noise_fit.hpp"
#include "noise/phase.hpp"
#include "sim/gaussian_rng.hpp"

using namespace imucal::host;
using noise::NoiseTerms;

namespace {

// R_12(k) from the phase covariance, taps written out.
double r12(const noise::PhaseCovariance& c, long k, long m1, long m2, double tau0) {
  const long a[3] = {0, m1, 2 * m1}, b[3] = {0, m2, 2 * m2};
  const double w[3] = {1.0, -2.0, 1.0};
  double r = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const long lag = k + b[j] - a[i];
      r += w[i] * w[j] * (c.continuous(static_cast<double>(lag) * tau0) + (lag == 0 ? c.white_phase : 0.0));
    }
  return r;
}

// Every pair (n, p), n < M1, p < M2: the definition, O(M1 M2).
double direct(const NoiseTerms& t, long n_phase, long m1, long m2, double tau0) {
  const noise::PhaseCovariance c = noise::phase_covariance(t);
  const long M1 = n_phase - 2 * m1, M2 = n_phase - 2 * m2;
  const double tau1 = m1 * tau0, tau2 = m2 * tau0, d1 = t.ramp * tau1 * tau1, d2 = t.ramp * tau2 * tau2;
  std::vector<double> r(static_cast<std::size_t>(M1 + M2));
  for (long k = -(M1 - 1); k < M2; ++k) r[static_cast<std::size_t>(k + M1 - 1)] = r12(c, k, m1, m2, tau0);
  double s = 0.0;
  for (long n = 0; n < M1; ++n)
    for (long p = 0; p < M2; ++p) {
      const double v = r[static_cast<std::size_t>(p - n + M1 - 1)];
      s += 2.0 * v * v + 4.0 * d1 * d2 * v;
    }
  return s / (4.0 * tau1 * tau1 * tau2 * tau2 * M1 * M2);
}

NoiseTerms mixture(int which, double band) {
  NoiseTerms t;
  t.flicker_band_end = band;
  switch (which) {
    case 0: t.white = 3e-3; break;
    case 1: t.bias_instability = 4e-4; break;
    case 2: t.random_walk = 2e-4; break;
    default:
      t.quantization = 1e-4;
      t.white = 3e-3;
      t.bias_instability = 4e-4;
      t.random_walk = 5e-5;
      t.ramp = 2e-6;
  }
  return t;
}

}  // namespace

TEST_CASE("the covariance of two Allan variances is the sum over every pair of differences", "[allan][edf]") {
  const long n = 1601;
  const double tau0 = 0.05;
  struct Pair {
    long m1, m2;
  };
  for (double band : {0.0, 3.0}) {
    for (int which = 0; which < 4; ++which) {
      const NoiseTerms t = mixture(which, band);
      if (band > 0.0 && t.bias_instability == 0.0) continue;
      for (const Pair& pr : {Pair{1, 1}, Pair{1, 3}, Pair{4, 40}, Pair{40, 4}, Pair{25, 32}, Pair{13, 100},
                             Pair{100, 100}, Pair{2, 300}, Pair{250, 300}}) {
        const double got = noise::avar_covariance(t, n, pr.m1, pr.m2, tau0);
        const double want = direct(t, n, pr.m1, pr.m2, tau0);
        INFO("mixture " << which << " band " << band << " m " << pr.m1 << ", " << pr.m2 << ": " << got
                        << " vs " << want);
        CHECK(got == Approx(want).epsilon(2e-3));
      }
    }
  }
}

TEST_CASE("its diagonal is the variance the exact edf gives", "[allan][edf]") {
  const std::size_t n = 720001;  // 1 h at 200 Hz
  const double tau0 = 0.005;
  for (double band : {0.0, 168.0}) {
    const NoiseTerms t = mixture(3, band);
    for (std::size_t m : {1, 10, 64, 65, 1000, 20000, 70000}) {
      const double mean = noise::model_avar(t, static_cast<double>(m) * tau0);
      const double var = 2.0 * mean * mean / noise::oadev_edf_model(t, n, m, tau0);
      INFO("band " << band << " m " << m);
      CHECK(noise::avar_covariance(t, n, m, m, tau0) == Approx(var).epsilon(1e-2));
    }
  }
}

TEST_CASE("it matches the scatter of OADEV over simulated records", "[allan][edf]") {
  // White rate noise plus a random walk: 400 records of 4000 samples, OADEV at m = 10, 20, 100.
  NoiseTerms t;
  t.white = 1.0;
  t.random_walk = 0.05;
  const double tau0 = 1.0;
  const std::size_t n = 4000;
  const std::size_t ms[3] = {10, 20, 100};
  std::vector<std::vector<double>> a(3);
  sim::GaussianRng rng(77, 1);
  for (int rec = 0; rec < 400; ++rec) {
    std::vector<double> y(n);
    double walk = 0.0;
    for (double& v : y) {
      walk += t.random_walk * std::sqrt(tau0) * rng.normal();
      v = t.white / std::sqrt(tau0) * rng.normal() + walk;
    }
    const std::vector<double> x = noise::rate_to_phase(y, tau0);
    const std::vector<noise::DevPoint> d =
        noise::compute_at(noise::Deviation::oadev, x, tau0, std::vector<std::size_t>(ms, ms + 3));
    for (int i = 0; i < 3; ++i)
      a[static_cast<std::size_t>(i)].push_back(d[static_cast<std::size_t>(i)].value *
                                               d[static_cast<std::size_t>(i)].value);
  }
  const auto mean = [](const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  const auto cov = [&](const std::vector<double>& u, const std::vector<double>& v) {
    const double mu = mean(u), mv = mean(v);
    double s = 0.0;
    for (std::size_t i = 0; i < u.size(); ++i) s += (u[i] - mu) * (v[i] - mv);
    return s / static_cast<double>(u.size() - 1);
  };
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      const auto& u = a[static_cast<std::size_t>(i)];
      const auto& v = a[static_cast<std::size_t>(j)];
      const double model = noise::avar_covariance(t, n + 1, ms[i], ms[j], tau0);
      const double model_corr = model / std::sqrt(noise::avar_covariance(t, n + 1, ms[i], ms[i], tau0) *
                                                  noise::avar_covariance(t, n + 1, ms[j], ms[j], tau0));
      const double seen_corr = cov(u, v) / std::sqrt(cov(u, u) * cov(v, v));
      INFO("m " << ms[i] << ", " << ms[j] << ": covariance " << cov(u, v) << " vs " << model
                << ", correlation " << seen_corr << " vs " << model_corr);
      // 400 records: a variance is known to ~7 %, a correlation to ~0.05 (a small covariance only
      // by its correlation)
      if (model_corr > 0.3) CHECK(cov(u, v) == Approx(model).epsilon(0.2));
      CHECK(std::abs(seen_corr - model_corr) < 0.1);
    }
}
