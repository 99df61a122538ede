// `imucal align` on the five Twist-n-Sync phone pairs (../shared/data/ext/twistnsync-gyro-pairs,
// PROVENANCE.md), read in place: gyro_0 (client) is the IMU, gyro_1 (leader) the reference, both
// `x,y,z,t` with t in ns, the frames ~180 deg apart (--frame fit). Goal of issue #11: the five
// offsets (t_ref - t_imu at mid record) agree with each other within 0.5 ms and with the
// independent check of PROVENANCE.md within 0.5 ms (both its "gyro_0 from 1.3 s on" and its
// "rotation fit" columns), with the disagreeing first second found and masked by the tool, not cut.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cli_run.hpp"

namespace {

const std::string kDir = std::string(IMUCAL_EXT_DATA) + "/twistnsync-gyro-pairs/";

// PROVENANCE.md, s: the authors' offsets; the independent check from 1.3 s on; its rotation fit.
constexpr double kAuthors[5] = {409725.1556556, 409725.1606291, 409725.1722126, 409725.1823002,
                                409725.1429096};
constexpr double kCheck[5] = {409725.161310, 409725.160993, 409725.161357, 409725.161165, 409725.161094};
constexpr double kRotationFit[5] = {409725.161484, 409725.160743, 409725.161575, 409725.161035,
                                    409725.161126};

}  // namespace

TEST_CASE("align: the five Twist-n-Sync pairs agree within 0.5 ms and with the independent check",
          "[align][ext]") {
  cli::TempDir dir;
  double offset[5];
  for (int s = 0; s < 5; ++s) {
    const std::string n = std::to_string(s);
    const cli::Result r =
        cli::run("align -i '" + kDir + "gyro_0-session_" + n +
                     ".csv' --format column --column-names gx,gy,gz,t --time-unit ns --reference '" + kDir +
                     "gyro_1-session_" + n +
                     ".csv' --reference-format column --reference-columns gx,gy,gz,t "
                     "--reference-time-unit ns --frame fit -o '" +
                     (dir / ("s" + n + ".csv")) + "' --json '" + (dir / ("s" + n + ".json")) + "'",
                 dir);
    INFO(r.err);
    REQUIRE(r.status == 0);
    const nlohmann::json j = nlohmann::json::parse(cli::slurp(dir / ("s" + n + ".json")));
    offset[s] = j.at("offset_at_mid_s").get<double>();
    std::printf(
        "session %d: offset %.7f s +- %.1f us, skew %.1f +- %.1f ppm; - authors %+.3f ms, - check %+.3f ms, "
        "- rotation fit %+.3f ms; masked %.3f .. %.3f s\n",
        s, offset[s], j.at("offset_at_mid_sigma_s").get<double>() * 1e6, j.at("skew_ppm").get<double>(),
        j.at("skew_sigma_ppm").get<double>(), (offset[s] - kAuthors[s]) * 1e3, (offset[s] - kCheck[s]) * 1e3,
        (offset[s] - kRotationFit[s]) * 1e3, j.at("masked").at(0).at("from_start_s").get<double>(),
        j.at("masked").at(0).at("to_start_s").get<double>());
    CHECK(std::abs(offset[s] - kCheck[s]) <= 0.5e-3);
    CHECK(std::abs(offset[s] - kRotationFit[s]) <= 0.5e-3);
    // The disagreeing start (0.25 .. 1.5 s in PROVENANCE.md) is the one masked stretch.
    REQUIRE(j.at("masked").size() == 1);
    CHECK(j.at("masked").at(0).at("from_start_s").get<double>() < 0.05);
    CHECK(j.at("masked").at(0).at("to_start_s").get<double>() >= 0.25);
    CHECK(j.at("masked").at(0).at("to_start_s").get<double>() <= 2.0);
    // The phones are back to back: ~180 deg about y (178.5 .. 180 deg in PROVENANCE.md).
    CHECK(j.at("best_rotation_deg").get<double>() > 177.0);
  }
  const double spread = *std::max_element(offset, offset + 5) - *std::min_element(offset, offset + 5);
  std::printf("spread of the five offsets: %.3f ms\n", spread * 1e3);
  CHECK(spread <= 0.5e-3);
}
