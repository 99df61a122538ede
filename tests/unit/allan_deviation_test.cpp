// The Allan family (noise/deviation.hpp): term counts, the O(N) forms against textbook loops
// (MDEV's running window sum, TOTDEV's index reflection), rate -> phase precision under a large
// constant rate, and the expected slopes on white rate noise.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <numeric>
#include <random>
#include <vector>

#include "noise/deviation.hpp"
#include "noise/phase.hpp"

using namespace imucal::host::noise;

namespace {

std::vector<double> white(std::size_t n, double sigma, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, sigma);
  std::vector<double> v(n);
  for (double& x : v) x = g(rng);
  return v;
}

// MDEV straight from its definition (NIST SP 1065 Eq. 14), O(N m).
double mdev_naive(const std::vector<double>& x, double tau0, std::size_t m) {
  const std::size_t N = x.size();
  long double acc = 0;
  for (std::size_t j = 0; j + 3 * m <= N; ++j) {
    long double s = 0;
    for (std::size_t i = j; i < j + m; ++i) s += x[i + 2 * m] - 2.0L * x[i + m] + x[i];
    acc += s * s;
  }
  const long double tau = tau0 * m;
  return static_cast<double>(std::sqrt(acc / (2.0L * m * m * tau * tau * (N - 3 * m + 1))));
}

// TOTDEV with the reflected sequence built explicitly.
double totdev_naive(const std::vector<double>& x, double tau0, std::size_t m) {
  const std::size_t N = x.size();
  std::vector<long double> ext;
  for (std::size_t j = N - 2; j >= 1; --j) ext.push_back(2.0L * x[0] - x[j]);
  for (double v : x) ext.push_back(v);
  for (std::size_t j = 1; j <= N - 2; ++j) ext.push_back(2.0L * x[N - 1] - x[N - 1 - j]);
  const std::size_t off = N - 2;
  long double acc = 0;
  for (std::size_t i = 1; i <= N - 2; ++i) {
    const long double d = ext[off + i - m] - 2.0L * ext[off + i] + ext[off + i + m];
    acc += d * d;
  }
  const long double tau = tau0 * m;
  return static_cast<double>(std::sqrt(acc / (2.0L * tau * tau * (N - 2))));
}

}  // namespace

TEST_CASE("term counts follow Stable32 for N = 1001 phase points", "[allan]") {
  CHECK(term_count(Deviation::oadev, 1001, 1) == 999);
  CHECK(term_count(Deviation::oadev, 1001, 128) == 745);
  CHECK(term_count(Deviation::adev, 1001, 3) == 332);
  CHECK(term_count(Deviation::adev, 1001, 197) == 4);
  CHECK(term_count(Deviation::mdev, 1001, 2) == 996);
  CHECK(term_count(Deviation::tdev, 1001, 128) == 618);
  CHECK(term_count(Deviation::hdev, 1001, 1) == 998);
  CHECK(term_count(Deviation::hdev, 1001, 197) == 3);
  CHECK(term_count(Deviation::ohdev, 1001, 128) == 617);
  CHECK(term_count(Deviation::totdev, 1001, 499) == 999);
  CHECK(term_count(Deviation::oadev, 1001, 501) == 0);
  CHECK(term_count(Deviation::hdev, 1001, 0) == 0);
  const DevPoint none = compute(Deviation::oadev, std::vector<double>(10, 0.0), 1.0, 5);
  CHECK(none.n == 0);
  CHECK(std::isnan(none.value));
}

TEST_CASE("MDEV/TDEV running sum and TOTDEV reflection equal the textbook loops", "[allan]") {
  const std::vector<double> x = rate_to_phase(white(3000, 1.0, 3), 0.5);
  for (std::size_t m : {1u, 2u, 7u, 64u, 333u, 900u}) {
    INFO("m = " << m);
    CHECK(compute(Deviation::mdev, x, 0.5, m).value == Approx(mdev_naive(x, 0.5, m)).epsilon(1e-12));
    CHECK(compute(Deviation::tdev, x, 0.5, m).value ==
          Approx(0.5 * m / std::sqrt(3.0) * mdev_naive(x, 0.5, m)).epsilon(1e-12));
    CHECK(compute(Deviation::totdev, x, 0.5, m).value == Approx(totdev_naive(x, 0.5, m)).epsilon(1e-12));
  }
}

TEST_CASE("a large constant rate does not cost precision", "[allan]") {
  // 700 deg/h gyro bias on 1e-5 rad/s noise, 2e5 samples at 200 Hz: the bias drops out exactly.
  std::vector<double> noise = white(200000, 1e-5, 11);
  std::vector<double> biased = noise;
  for (double& v : biased) v += 700.0 / 3600.0 * M_PI / 180.0;
  const std::vector<double> x0 = rate_to_phase(noise, 0.005), x1 = rate_to_phase(biased, 0.005);
  for (Deviation d : all_deviations()) {
    for (std::size_t m : {1u, 10u, 1000u, 30000u}) {
      INFO(name(d) << " m = " << m);
      CHECK(compute(d, x1, 0.005, m).value == Approx(compute(d, x0, 0.005, m).value).epsilon(1e-9));
    }
  }
}

TEST_CASE("white rate noise gives sigma / sqrt(m) and MDEV's white-FM ratio", "[allan]") {
  const double sigma = 0.3;
  const std::vector<double> x = rate_to_phase(white(400000, sigma, 5), 1.0);
  for (std::size_t m : {1u, 4u, 32u, 256u}) {
    INFO("m = " << m);
    const double expect = sigma / std::sqrt(static_cast<double>(m));
    CHECK(compute(Deviation::oadev, x, 1.0, m).value == Approx(expect).epsilon(0.03));
    CHECK(compute(Deviation::adev, x, 1.0, m).value == Approx(expect).epsilon(0.06));
    CHECK(compute(Deviation::ohdev, x, 1.0, m).value == Approx(expect).epsilon(0.03));
    CHECK(compute(Deviation::totdev, x, 1.0, m).value == Approx(expect).epsilon(0.03));
    if (m >= 32) {
      // White FM: Mod sigma^2 / sigma^2 -> 0.5 for large m (NIST SP 1065, Table 5).
      const double r = compute(Deviation::mdev, x, 1.0, m).value / compute(Deviation::oadev, x, 1.0, m).value;
      CHECK(r * r == Approx(0.5).epsilon(0.06));
    }
  }
}

TEST_CASE("Hadamard deviations ignore a linear rate drift, Allan deviations see it", "[allan]") {
  std::vector<double> y(5000);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = 1e-3 * static_cast<double>(i);
  const std::vector<double> x = rate_to_phase(y, 1.0);
  CHECK(compute(Deviation::ohdev, x, 1.0, 10).value < 1e-9);
  CHECK(compute(Deviation::hdev, x, 1.0, 10).value < 1e-9);
  // Ramp R: sigma = R tau / sqrt(2).
  CHECK(compute(Deviation::oadev, x, 1.0, 10).value == Approx(1e-3 * 10 / std::sqrt(2.0)).epsilon(1e-6));
}

TEST_CASE("rate to phase in place equals the copying form", "[allan]") {
  std::vector<double> y = white(1001, 2.0, 9);
  const std::vector<double> x = rate_to_phase(y, 0.01);
  std::vector<double> v = y;
  v.reserve(2000);
  rate_to_phase_in_place(v, 0.01);
  REQUIRE(v.size() == 1002);
  CHECK(v == x);
  CHECK(x[0] == 0.0);
  CHECK(x[1] == Approx((y[0] - std::accumulate(y.begin(), y.end(), 0.0) / y.size()) * 0.01));
}

TEST_CASE("deviation names round-trip", "[allan]") {
  for (Deviation d : all_deviations()) CHECK(parse_deviation(name(d)) == d);
  CHECK(!parse_deviation("avar"));
}

TEST_CASE("compute_at gives compute's values bit for bit at every factor", "[allan]") {
  // Long enough for the sweep's stretches (32768 terms) and its four-block kernel, with a length
  // that is not a multiple of 4 or of the block, and factors in any order, repeated, and past the
  // last one that has terms.
  const std::vector<double> x = rate_to_phase(white(300007, 1.0, 17), 0.01);
  const std::vector<std::size_t> ms = {1,     2, 3,     4,      7,      4096,   5000,
                                       16384, 1, 33333, 100000, 149999, 150003, 400000};
  for (Deviation d : all_deviations()) {
    const std::vector<DevPoint> at = compute_at(d, x, 0.01, ms);
    REQUIRE(at.size() == ms.size());
    for (std::size_t k = 0; k < ms.size(); ++k) {
      const DevPoint one = compute(d, x, 0.01, ms[k]);
      INFO(name(d) << " m = " << ms[k]);
      CHECK(at[k].n == one.n);
      if (one.n == 0) {
        CHECK(std::isnan(at[k].value));
      } else {
        CHECK(at[k].value == one.value);  // the same roundings, not merely close
      }
    }
  }
}

TEST_CASE("compute_at on several threads gives compute's values bit for bit", "[allan][threads]") {
  // Enough terms (> 2^22 over the factors) for compute_at to share the factors between threads;
  // 2 and 3 threads (every 2nd / 3rd factor on one), and 1, against one compute() per factor.
  const std::vector<double> x = rate_to_phase(white(1000003, 1.0, 23), 0.01);
  const std::vector<std::size_t> ms = {1, 2, 3, 4, 7, 4096, 5000, 16384, 1, 33333, 100000, 249999, 500001};
  std::vector<DevPoint> want;
  for (std::size_t m : ms) want.push_back(compute(Deviation::oadev, x, 0.01, m));
  for (const char* threads : {"1", "2", "3"}) {
    setenv("IMUCAL_THREADS", threads, 1);
    const std::vector<DevPoint> at = compute_at(Deviation::oadev, x, 0.01, ms);
    unsetenv("IMUCAL_THREADS");
    REQUIRE(at.size() == ms.size());
    for (std::size_t k = 0; k < ms.size(); ++k) {
      INFO("IMUCAL_THREADS=" << threads << " m = " << ms[k]);
      CHECK(at[k].n == want[k].n);
      if (want[k].n == 0) {
        CHECK(std::isnan(at[k].value));
      } else {
        CHECK(at[k].value == want[k].value);
      }
    }
  }
}
