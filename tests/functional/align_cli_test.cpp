// `imucal align` as a command: --help lists the shared input flags and its own with units; a
// refusal is one line, exit 1, and leaves no output (docs/interfaces.md 6.6).
#include <catch2/catch.hpp>

#include "cli_run.hpp"

TEST_CASE("align --help lists the input flags and its own", "[functional][align]") {
  cli::TempDir d;
  const cli::Result h = cli::run("align --help", d);
  CHECK(h.status == 0);
  for (const char* flag : {"--format", "column", "--rate", "--gyro-units", "--column-names", "--reference",
                           "--reference-format", "--reference-time-unit", "--time-unit", "--axis", "--frame",
                           "--max-offset", "--skew-ppm", "--smooth", "--json", "rad/s", "m/s^2"})
    CHECK_THAT(h.out, Catch::Contains(flag));
}

TEST_CASE("align refuses a still reference and a reference without its columns, writing nothing",
          "[functional][align]") {
  cli::TempDir d;
  std::string imu = "t,gx,gy,gz\n", ref = "t,gx,gy,gz\n", bad = "t,angle_deg\n";
  for (int i = 0; i < 2000; ++i) {
    const double t = i * 0.01;
    imu += std::to_string(t) + ",0.001,-0.002,0.0005\n";
    ref += std::to_string(t + 3.0) + ",0.0012,-0.0021,0.0004\n";
    bad += std::to_string(t) + ",1\n";
  }
  cli::write_text(d / "imu.csv", imu);
  cli::write_text(d / "ref.csv", ref);
  cli::write_text(d / "bad.csv", bad);
  cli::Result r = cli::run("align -i '" + d / "imu.csv" + "' --reference '" + d / "ref.csv" + "' -o '" +
                               d / "out.csv" + "' --json '" + d / "a.json" + "'",
                           d);
  CHECK(r.status == 1);
  CHECK(cli::lines(r.err) == 1);
  CHECK_THAT(r.err, Catch::Contains("too little motion to align"));
  CHECK_FALSE(cli::exists(d / "out.csv"));
  CHECK_FALSE(cli::exists(d / "a.json"));
  r = cli::run(
      "align -i '" + d / "imu.csv" + "' --reference '" + d / "bad.csv" + "' -o '" + d / "out.csv" + "'", d);
  CHECK(r.status == 1);
  CHECK(cli::lines(r.err) == 1);
  CHECK_THAT(r.err, Catch::Contains("exactly one of gx,gy,gz"));
  CHECK_FALSE(cli::exists(d / "out.csv"));
}
