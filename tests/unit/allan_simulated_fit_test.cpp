// docs/allan.md's noise fit on a simulated 6 h static record with Table 5.1's budget (the simulator's
// xsens_mti_g710(): gyro ARW 1 deg/sqrt(h), BI 10 deg/h; accel VRW 60 ug/sqrt(Hz), BI 15 ug), the
// five-term fit of the overlapping Allan variance recovers ARW/VRW and bias instability within
// 10 %. To keep the suite fast the record is simulated at 20 Hz instead of the spec's 200 Hz
// (432 k samples per axis, ~1 s; at 200 Hz the simulator alone takes ~17 s): the densities N and
// B do not depend on the rate (at 20 Hz the 16-bit accel LSB adds ~1.3 % to the VRW). The simulator's flicker
// (sum of Gauss-Markov poles) is 1/f only up to its bi_tau_max_s, by default 100 s; beyond that its Allan
// curve falls off and no longer has the floor of IEEE 952's bias instability, so the test widens the band to
// the record length. (With the default band, at 200 Hz, the fit gives B 7.5-7.7 deg/h and 13.2-13.7 ug on
// seeds 1-3: the floor then exists only below ~300 s, where the gyro's white noise still dominates. With the
// widened band at 200 Hz: 9.3-10.5 deg/h and 14.0-15.2 ug.)
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "noise/noise_fit.hpp"
#include "noise/phase.hpp"
#include "sim/simulate.hpp"

using namespace imucal::host;

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr double kMicroG = 9.80665e-6;
}  // namespace

TEST_CASE("the fit recovers Table 5.1's ARW, VRW and bias instability from a 6 h static record",
          "[allan][noise_fit]") {
  const auto t0 = std::chrono::steady_clock::now();
  sim::ImuSpec spec = sim::xsens_mti_g710();
  spec.rate_hz = 20.0;
  sim::ScenarioOptions opts;
  opts.duration_s = 6.0 * 3600.0;
  spec.gyro.flicker.tau_max_s = opts.duration_s;
  spec.accel.flicker.tau_max_s = opts.duration_s;
  Recording rec = sim::simulate(spec, "static", 4, opts);
  const double tau0 = 1.0 / spec.rate_hz;
  const auto t1 = std::chrono::steady_clock::now();
  for (const char* axis : {"gx", "gy", "gz", "ax", "ay", "az"}) {
    const bool gyro = axis[0] == 'g';
    std::vector<double>& y = rec.col(axis);
    const std::vector<double> x = noise::rate_to_phase(y, tau0);
    std::vector<double>().swap(y);
    const noise::NoiseFit f = noise::fit_noise(x, tau0);
    if (gyro) {
      const double arw = f.terms.white / kDeg * 60.0;              // deg/sqrt(h)
      const double bi = f.terms.bias_instability / kDeg * 3600.0;  // deg/h
      std::printf("%s: ARW %.4f deg/sqrt(h) (1), BI %.3f deg/h (10), rms rel residual %.3f\n", axis, arw, bi,
                  f.rms_rel_residual);
      CHECK(arw == Approx(1.0).epsilon(0.10));
      CHECK(bi == Approx(10.0).epsilon(0.10));
    } else {
      const double vrw = f.terms.white / kMicroG;            // ug/sqrt(Hz)
      const double bi = f.terms.bias_instability / kMicroG;  // ug
      std::printf("%s: VRW %.3f ug/sqrt(Hz) (60), BI %.3f ug (15), rms rel residual %.3f\n", axis, vrw, bi,
                  f.rms_rel_residual);
      CHECK(vrw == Approx(60.0).epsilon(0.10));
      CHECK(bi == Approx(15.0).epsilon(0.10));
    }
  }
  const auto t2 = std::chrono::steady_clock::now();
  std::printf("simulate %.1f s, 6 axes Allan + fit %.1f s\n", std::chrono::duration<double>(t1 - t0).count(),
              std::chrono::duration<double>(t2 - t1).count());
}
