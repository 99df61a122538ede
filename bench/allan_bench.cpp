// Benchmark of `imucal allan`'s core: OADEV at octave taus on 10^7 samples x 3 axes (rate data,
// white + random walk, 200 Hz), the way the command runs it: each axis' rate becomes its phase in
// place (noise/phase.hpp), then every octave factor in O(N) (noise/deviation.hpp). Prints wall time,
// CPU time and the peak resident set size (getrusage ru_maxrss, KiB), beside the size of the
// data itself. Not a ctest test: timings depend on the machine.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "noise/deviation.hpp"
#include "noise/noise_fit.hpp"
#include "noise/phase.hpp"
#include "noise/tau_grid.hpp"

using namespace imucal::host::noise;

namespace {
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
long peak_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}
}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? static_cast<std::size_t>(std::atof(argv[1])) : 10000000;
  const double tau0 = 1.0 / 200.0;
  std::printf("allan_bench: OADEV, octave taus, %zu samples x 3 axes at 200 Hz\n", n);
  std::vector<std::vector<double>> axes(3);
  for (auto& a : axes) {
    a.reserve(n + 1);  // room for the phase's extra point, as a vector grown by a reader has
    a.resize(n);
  }
  std::mt19937_64 rng(42);
  std::normal_distribution<double> g(0.0, 1.0);
  for (auto& a : axes) {
    double walk = 0.0;
    for (double& v : a) {
      walk += 1e-6 * g(rng);
      v = 4e-3 * g(rng) + walk + 3.4e-3;  // ~1 deg/sqrt(h) white, a random walk, 700 deg/h bias
    }
  }
  const long rss_data = peak_rss_kib();
  std::printf("data: %.1f MiB (3 x %zu doubles), peak RSS after generating it %.1f MiB\n",
              3.0 * n * sizeof(double) / 1048576.0, n, rss_data / 1024.0);
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  std::size_t taus = 0;
  double checksum = 0.0;
  for (auto& a : axes) {
    std::vector<double>& x = a;
    rate_to_phase_in_place(x, tau0);  // as the command does: the phase overwrites the data
    for (std::size_t m : averaging_factors(TauSpec{}, Deviation::oadev, x.size(), tau0)) {
      checksum += compute(Deviation::oadev, x, tau0, m).value;
      ++taus;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  const double cpu = cpu_seconds() - c0;
  std::printf("OADEV: %zu taus over 3 axes in %.2f s wall, %.2f s CPU (%.0f ns per sample per tau)\n", taus,
              wall, cpu, 1e9 * cpu / (static_cast<double>(n) * taus));
  std::printf("peak RSS: %.1f MiB (getrusage ru_maxrss)   [checksum %.6g]\n", peak_rss_kib() / 1024.0,
              checksum);
  // For comparison, every deviation at octave taus on the last axis' phase.
  const std::vector<double>& x = axes.back();
  for (Deviation d : all_deviations()) {
    const double c1 = cpu_seconds();
    std::size_t k = 0;
    for (std::size_t m : averaging_factors(TauSpec{}, d, x.size(), tau0)) {
      checksum += compute(d, x, tau0, m).value;
      ++k;
    }
    std::printf("  %-6s %2zu octave taus on 1 axis: %.2f s CPU\n", name(d), k, cpu_seconds() - c1);
  }
  // What `imucal allan` runs per axis: OADEV at the octave taus and the fit's ~10 per decade in one
  // cache-blocked sweep (compute_at), beside the same factors one compute() each.
  std::vector<std::size_t> ms = averaging_factors(TauSpec{}, Deviation::oadev, x.size(), tau0);
  for (std::size_t m : fit_factors(x.size())) ms.push_back(m);
  const double c2 = cpu_seconds();
  for (const DevPoint& p : compute_at(Deviation::oadev, x, tau0, ms)) checksum += p.value;
  const double sweep = cpu_seconds() - c2;
  const double c3 = cpu_seconds();
  for (std::size_t m : ms) checksum += compute(Deviation::oadev, x, tau0, m).value;
  const double single = cpu_seconds() - c3;
  std::printf(
      "OADEV at %zu factors (octave + fit) on 1 axis: one sweep %.2f s CPU, one pass per factor %.2f s "
      "CPU (%.1fx)   [checksum %.6g]\n",
      ms.size(), sweep, single, single / sweep, checksum);
  return 0;
}
