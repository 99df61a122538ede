// The band-limited flicker's window kernel (noise/flicker_band_kernel.hpp):
//   1. the closed form against a direct double integral of E1(|t - s| / tau_max) (a product grid
//      whose t and s nodes are offset by a quarter cell, so the integrable log singularity at t = s
//      is never sampled);
//   2. for windows short against tau_max it is the 1/f kernel of flicker_kernel.hpp plus
//      ln tau_max - gamma (R = -ln|t| + ln tau_max - gamma + O(t / tau_max));
//   3. its Allan ratio: 1 far inside the band, 0.655 at tau_max, falling beyond;
//   4. the simulator's pole sum (sim/noise.hpp; 2 per decade up to 100 s) with the continuum's
//      equivalent end (FlickerNoise::continuum_band_end): the variance of a mean of 12 windows over
//      720 s (what a bias is) and of one window, from 600 simulated records, within 15 % of h k;
//   5. g(u) without std::expint (noise/flicker_band_structure.hpp): mpmath's values, the std::expint
//      form from 1e-7 to 300 and across the octave ends of its polynomials.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "calib/flicker_kernel.hpp"
#include "noise/flicker_band_kernel.hpp"
#include "noise/flicker_band_structure.hpp"
#include "sim/noise.hpp"

using namespace imucal::host;

namespace {

double e1(double u) { return -std::expint(-u); }

// g(u) = u^2 E1(u) / 2 + ((1 - u) expm1(-u) + u) / 2 by std::expint, the second part by its series
// below 0.5 (it cancels there): 1.8e-15 relative at most against mpmath.
double g_by_expint(double u) {
  double rest = ((1.0 - u) * std::expm1(-u) + u) / 2.0;
  if (u < 0.5) {
    rest = 0.0;
    double term = u * u / 2.0;  // (-1)^n u^n / n! at n = 2
    for (int n = 2; n < 24; ++n) {
      rest += (n + 1) * term / 2.0;
      term *= -u / (n + 1);
    }
  }
  return u * u * e1(u) / 2.0 + rest;
}

// (1 / (T1 T2)) int_a^b int_c^d E1(|t - s| / tau) on an m x m grid: t at the cells' midpoints, s at
// their quarter points.
double e1_integral(double a, double b, double c, double d, double tau, int m) {
  double sum = 0.0;
  for (int i = 0; i < m; ++i) {
    const double t = a + (b - a) * (i + 0.5) / m;
    for (int j = 0; j < m; ++j) {
      const double s = c + (d - c) * (j + 0.25) / m;
      sum += e1(std::abs(t - s) / tau);
    }
  }
  return sum / (double(m) * m);
}

}  // namespace

TEST_CASE("flicker band kernel: the closed form is the double integral of E1", "[sigma][flicker]") {
  const double tau = 50.0;
  struct Case {
    double a, b, c, d;
  };
  // Disjoint, adjacent, nested and long against tau.
  for (const Case& k :
       {Case{0, 10, 30, 50}, Case{0, 20, 20, 40}, Case{200, 260, 0, 30}, Case{0, 400, 100, 700}}) {
    INFO(k.a << ".." << k.b << " and " << k.c << ".." << k.d);
    const double closed = noise::flicker_band_window_kernel(k.a, k.b, k.c, k.d, tau);
    CHECK(closed == Approx(e1_integral(k.a, k.b, k.c, k.d, tau, 1500)).epsilon(2e-3));
    CHECK(closed == Approx(noise::flicker_band_window_kernel(k.c, k.d, k.a, k.b, tau)).epsilon(1e-12));
  }
  // Overlapping windows (the log singularity is integrable; the offset grid never hits it).
  CHECK(noise::flicker_band_window_kernel(0, 20, 10, 30, tau) ==
        Approx(e1_integral(0, 20, 10, 30, tau, 3000)).epsilon(3e-3));
  CHECK(std::isnan(noise::flicker_band_window_kernel(0, 0, 1, 2, tau)));
  CHECK(std::isnan(noise::flicker_band_window_kernel(0, 1, 1, 2, 0.0)));
}

TEST_CASE("flicker band kernel: far inside the band it is the 1/f kernel plus ln tau_max - gamma",
          "[sigma][flicker]") {
  const double gamma = 0.57721566490153286;
  // The O(|t - s| / tau_max) remainder is < 1e-6 here; short windows also test g's series.
  const double tau = 1e8;
  for (const auto& w : std::vector<std::pair<double, double>>{{0, 10}, {30, 70}, {5, 12}}) {
    const double band = noise::flicker_band_window_kernel(0, 10, w.first, w.second, tau);
    const double log = calib::flicker_window_kernel(0, 10, w.first, w.second);
    CHECK(band - log == Approx(std::log(tau) - gamma).margin(2e-6));
  }
}

TEST_CASE("flicker band kernel: its Allan variance is the floor inside the band and falls beyond",
          "[sigma][flicker]") {
  CHECK(noise::flicker_band_allan_ratio(0.01, 100.0) == Approx(1.0).margin(1e-3));
  CHECK(noise::flicker_band_allan_ratio(10.0, 100.0) == Approx(0.954).margin(2e-3));
  CHECK(noise::flicker_band_allan_ratio(100.0, 100.0) == Approx(0.655).margin(2e-3));
  CHECK(noise::flicker_band_allan_ratio(500.0, 100.0) < 0.25);
  // Scale-free: the ratio depends on tau / tau_max only.
  CHECK(noise::flicker_band_allan_ratio(3.0, 30.0) ==
        Approx(noise::flicker_band_allan_ratio(10.0, 100.0)).epsilon(1e-9));
}

TEST_CASE("flicker band kernel: the simulator's pole sum has the continuum's window variances",
          "[sigma][flicker]") {
  const sim::FlickerBand band;  // 10^-2.5 .. 100 s, 2 poles per decade (168.38 s as the continuum's)
  const double tau_max = sim::FlickerNoise::continuum_band_end(band);
  REQUIRE(tau_max == Approx(168.3).margin(0.5));
  const double b = 1.0, rate = 10.0, h = b * b / M_PI;  // sim: one-sided PSD B^2 / (pi f)
  std::vector<std::pair<double, double>> win;
  for (int i = 0; i < 12; ++i) win.push_back({i * 60.0 + 10.0, i * 60.0 + 50.0});
  double predicted_mean = 0.0;
  for (const auto& x : win)
    for (const auto& y : win)
      predicted_mean +=
          h * noise::flicker_band_window_kernel(x.first, x.second, y.first, y.second, tau_max) / 144.0;
  const double predicted_one = h * noise::flicker_band_window_kernel(win[3].first, win[3].second,
                                                                     win[3].first, win[3].second, tau_max);
  const int records = 600;
  double mean2 = 0.0, one2 = 0.0;
  for (int r = 0; r < records; ++r) {
    sim::FlickerNoise f(b, band, rate, sim::GaussianRng(std::uint64_t(r) + 1, 7));
    std::vector<double> sum(win.size(), 0.0), n(win.size(), 0.0);
    for (int k = 0; k < int(720.0 * rate); ++k) {
      const double t = k / rate, v = f.next();
      const std::size_t j = std::size_t(t / 60.0);
      if (j < win.size() && t >= win[j].first && t < win[j].second) {
        sum[j] += v;
        n[j] += 1.0;
      }
    }
    double mean = 0.0;
    for (std::size_t j = 0; j < win.size(); ++j) mean += sum[j] / n[j] / double(win.size());
    mean2 += mean * mean;
    one2 += (sum[3] / n[3]) * (sum[3] / n[3]);
  }
  INFO("mean of 12 windows: " << mean2 / records << " predicted " << predicted_mean);
  CHECK(mean2 / records / predicted_mean == Approx(1.0).margin(0.15));
  INFO("one window: " << one2 / records << " predicted " << predicted_one);
  CHECK(one2 / records / predicted_one == Approx(1.0).margin(0.15));
}

TEST_CASE("flicker band kernel: g without std::expint", "[sigma][flicker]") {
  using noise::flicker_band_structure;
  // mpmath, 30 digits
  CHECK(flicker_band_structure(1e-5) == Approx(6.2178565666989311e-10).epsilon(1e-15));
  CHECK(flicker_band_structure(0.5) == Approx(0.22160436427517846).epsilon(1e-15));
  CHECK(flicker_band_structure(1.0) == Approx(0.60969196719776014).epsilon(1e-15));
  CHECK(flicker_band_structure(3.0) == Approx(2.5089306465560227).epsilon(1e-15));
  CHECK(flicker_band_structure(20.0) == Approx(19.500000000090091).epsilon(1e-15));
  CHECK(flicker_band_structure(50.0) == 49.5);
  CHECK(flicker_band_structure(0.0) == 0.0);
  CHECK(flicker_band_structure(-3.0) == flicker_band_structure(3.0));
  double worst = 0.0;
  for (double lg = -7.0; lg < std::log10(300.0); lg += 0.001) {
    const double u = std::pow(10.0, lg);
    worst = std::max(worst, std::abs(flicker_band_structure(u) / g_by_expint(u) - 1.0));
  }
  for (double end : {1.0, 2.0, 4.0, 8.0, 16.0, 32.0})
    for (double u : {std::nextafter(end, 0.0), end, std::nextafter(end, 64.0)})
      worst = std::max(worst, std::abs(flicker_band_structure(u) / g_by_expint(u) - 1.0));
  CHECK(worst < 5e-15);
}
