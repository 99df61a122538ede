// The simulated alignment figures of issue #11 (docs/align.md): N seeds (default 20) of a 30 min
// dynamic recording at 200 Hz against a reference on its own clock (tests/unit/align_sim_case.hpp),
// each aligned by align_recording(); prints per seed and the worst and RMS errors of the offset
// (convention offset at t_imu = 0, and at mid) and the skew, and the error / 1-sigma.
// Build: cmake --build build --target align_bench; run: build/bin/align_bench [seeds] [duration_scale].
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "align_sim_case.hpp"

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  const double scale = argc > 2 ? std::atof(argv[2]) : 1800.0 / 440.0;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "imucal-align-bench";
  std::filesystem::create_directories(dir);
  double w_off = 0, w_mid = 0, w_skew = 0, s_off = 0, s_mid = 0, s_skew = 0, w_zo = 0, w_zs = 0;
  const double period = 1.0 / 200.0;
  std::printf(
      "seed  offset_true_s  skew_true_ppm  ref_Hz  err_offset_us  err_mid_us  err_skew_ppm  sigma_off_us  "
      "sigma_skew_ppm  masked\n");
  for (int s = 1; s <= seeds; ++s) {
    const align_sim::Case c = align_sim::make_case(s, scale, dir.string());
    imucal::host::align::ReferenceOptions ro;
    const auto ref = imucal::host::align::read_reference(c.reference_path, ro);
    const auto r = imucal::host::align::align_recording(align_sim::without_truth(c.imu), ref, {});
    const align_sim::Errors e = align_sim::errors(r, c);
    std::printf("%4d  %13.6f  %13.3f  %6.1f  %13.2f  %10.2f  %12.4f  %12.2f  %14.4f  %zu\n", s,
                c.clock.offset_s, c.clock.skew * 1e6, c.clock.rate_hz, e.offset_s * 1e6, e.offset_mid_s * 1e6,
                e.skew_ppm, e.offset_sigma_s * 1e6, e.skew_sigma_ppm, r.rows_masked);
    w_off = std::max(w_off, std::abs(e.offset_s));
    w_mid = std::max(w_mid, std::abs(e.offset_mid_s));
    w_skew = std::max(w_skew, std::abs(e.skew_ppm));
    w_zo = std::max(w_zo, std::abs(e.offset_s) / e.offset_sigma_s);
    w_zs = std::max(w_zs, std::abs(e.skew_ppm) / e.skew_sigma_ppm);
    s_off += e.offset_s * e.offset_s;
    s_mid += e.offset_mid_s * e.offset_mid_s;
    s_skew += e.skew_ppm * e.skew_ppm;
    std::filesystem::remove(c.reference_path);
  }
  const double n = seeds;
  std::printf("offset error (t_imu = 0): worst %.2f us, RMS %.2f us (goal <= %.0f us = 0.05 IMU periods)\n",
              w_off * 1e6, std::sqrt(s_off / n) * 1e6, 0.05 * period * 1e6);
  std::printf("offset error (mid):       worst %.2f us, RMS %.2f us\n", w_mid * 1e6,
              std::sqrt(s_mid / n) * 1e6);
  std::printf("skew error:               worst %.4f ppm, RMS %.4f ppm (goal <= 1 ppm)\n", w_skew,
              std::sqrt(s_skew / n));
  std::printf("worst |error| / 1-sigma:  offset %.2f, skew %.2f\n", w_zo, w_zs);
  return 0;
}
