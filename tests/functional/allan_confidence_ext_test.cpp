// The 68.3 % confidence intervals of the overlapping Allan deviation (noise/edf.hpp: Howe's edf,
// chi-squared) against Stable32 1.60's on PHASE.DAT (../shared/data/ext/allan-phasedat,
// phase_dat_oadev_octave.txt: AF, tau, n, alpha, min sigma, sigma, max sigma; 1001 phase points).
// Stable32's edf differs from Howe's simple formula by up to ~20 % at the shortest factors (its
// own edf computation), which moves a bound by < 0.5 % of sigma there: the bounds must agree to
// 1 % of sigma at every factor and the interval widths to 10 % from m = 16 on.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "noise/edf.hpp"

using namespace imucal::host::noise;

TEST_CASE("OADEV confidence intervals agree with Stable32's on PHASE.DAT", "[allan][edf][ext]") {
  std::ifstream in(std::string(IMUCAL_EXT_DATA) + "/allan-phasedat/phase_dat_oadev_octave.txt");
  REQUIRE(in.good());
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    long af = 0, n = 0;
    int alpha = 0;
    double tau = 0, lo = 0, sigma = 0, hi = 0;
    ss >> af >> tau >> n >> alpha >> lo >> sigma >> hi;
    REQUIRE(!ss.fail());
    const double edf = oadev_edf(1001, static_cast<std::size_t>(af), alpha);
    const Interval ci = deviation_interval(sigma, edf);
    INFO("AF " << af << ": edf " << edf << ", ours [" << ci.lo << ", " << ci.hi << "], Stable32 [" << lo
               << ", " << hi << "]");
    CHECK(std::fabs(ci.lo - lo) < 0.01 * sigma);
    CHECK(std::fabs(ci.hi - hi) < 0.01 * sigma);
    if (af >= 16) CHECK((ci.hi - ci.lo) == Approx(hi - lo).epsilon(0.10));
    ++rows;
  }
  CHECK(rows == 8);
}
