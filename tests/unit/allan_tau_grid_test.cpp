// Tau grids (noise/tau_grid.hpp): octave, decade, Stable32's "all" and explicit lists.
#include <catch2/catch.hpp>

#include "io/errors.hpp"
#include "noise/tau_grid.hpp"

using namespace imucal::host;
using namespace imucal::host::noise;

TEST_CASE("octave and decade grids stop below Stable32's largest factor", "[allan]") {
  const TauSpec oct = parse_tau_spec("octave");
  CHECK(averaging_factors(oct, Deviation::oadev, 1001, 1.0) ==
        std::vector<std::size_t>{1, 2, 4, 8, 16, 32, 64, 128});
  CHECK(averaging_factors(oct, Deviation::totdev, 1001, 1.0).back() == 256);
  CHECK(averaging_factors(parse_tau_spec("decade"), Deviation::oadev, 100001, 1.0) ==
        std::vector<std::size_t>{1, 2, 4, 10, 20, 40, 100, 200, 400, 1000, 2000, 4000, 10000, 20000});
}

TEST_CASE("the all grid steps by 1 + floor(m / 71)", "[allan]") {
  const auto all = averaging_factors(parse_tau_spec("all"), Deviation::totdev, 1001, 1.0);
  CHECK(all.size() == 185);
  CHECK(all[70] == 71);
  CHECK(all[71] == 73);
  CHECK(all.back() == 499);
  const auto adev = averaging_factors(parse_tau_spec("all"), Deviation::adev, 1001, 1.0);
  CHECK(adev.back() == 197);
  // A long record stays at about a thousand taus.
  CHECK(averaging_factors(parse_tau_spec("all"), Deviation::oadev, 10000001, 0.005).size() < 1000);
}

TEST_CASE("explicit tau lists are in seconds and must be multiples of tau0", "[allan]") {
  const TauSpec list = parse_tau_spec("0.01,1,0.005,1");
  CHECK(averaging_factors(list, Deviation::oadev, 100000, 0.005) == std::vector<std::size_t>{1, 2, 200});
  // Factors without terms are dropped.
  CHECK(averaging_factors(parse_tau_spec("1,1000"), Deviation::oadev, 100, 1.0) ==
        std::vector<std::size_t>{1});
  CHECK_THROWS_AS(averaging_factors(parse_tau_spec("0.0075"), Deviation::oadev, 1000, 0.005), InputError);
  CHECK_THROWS_AS(parse_tau_spec("1,x"), InputError);
  CHECK_THROWS_AS(parse_tau_spec("-1"), InputError);
  CHECK_THROWS_AS(parse_tau_spec(""), InputError);
}
