// Reader errors name the file, line and column and say what was expected; the readers stream
// (memory grows with the kept columns, ~8 bytes per number, not with the file).
#include <catch2/catch.hpp>

#include <sys/resource.h>

#include <cstdio>
#include <fstream>

#include "../functional/cli_run.hpp"
#include "io/errors.hpp"
#include "io/readers/read_recording.hpp"

using namespace imucal::host;
using namespace imucal::host::readers;

// AddressSanitizer (the sanitize build, docs/fuzzing.md) keeps freed blocks in quarantine and adds
// shadow memory: the peak RSS then measures the sanitizer, not the reader.
#if defined(__SANITIZE_ADDRESS__)
#define IMUCAL_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define IMUCAL_TEST_ASAN 1
#endif
#endif

TEST_CASE("reader errors: file, line, column, what was expected", "[readers]") {
  cli::TempDir d;
  cli::write_text(d / "c.csv", "Fs,100\nax,ay,az,gx,gy,gz\n1,2,3,4,5,6\n1,2,x3,4,5,6\n");
  CHECK_THROWS_WITH(read_recording("cuyo", d / "c.csv", {}),
                    Catch::Contains("c.csv:4: column 'az' (3): expected a number, got 'x3'"));
  cli::write_text(d / "a.mat", "0.01 1 2 3\n0.02 1 2 3\n");
  cli::write_text(d / "g.mat", "0.01 1 2 3\n0.03 1 2 3\n");
  ReadOptions o;
  o.acc_path = d / "a.mat";
  o.gyro_path = d / "g.mat";
  CHECK_THROWS_WITH(read_recording("imutk", "", o),
                    Catch::Contains("g.mat:2: column 't' (1): expected the accelerometer's timestamp"));
  cli::write_text(d / "g.mat", "0.01 1 2 3\n");
  CHECK_THROWS_WITH(read_recording("imutk", "", o), Catch::Contains("a.mat:2: has more samples than"));
  cli::write_text(d / "g.mat", "0.01 1 2\n");
  CHECK_THROWS_WITH(read_recording("imutk", "", o), Catch::Contains("g.mat:1: expected 4 numbers 't x y z'"));
  cli::write_text(d / "x.txt", "PacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\n");
  CHECK_THROWS_WITH(read_recording("xsens", d / "x.txt", {}),
                    Catch::Contains("x.txt:1: xsens header: no column 'gyr_z'"));
  cli::write_text(d / "s.csv", "part,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\nx_p,1,2,3,4,5\n");
  ReadOptions r;
  r.rate_hz = 100;
  CHECK_THROWS_WITH(read_recording("imucal", d / "s.csv", r),
                    Catch::Contains("s.csv:2: expected 7 fields as in the header, got 6"));
  CHECK_THROWS_WITH(read_recording("nope", d / "s.csv", r), Catch::Contains("unknown --format 'nope'"));
  CHECK_THROWS_WITH(read_recording("cuyo", d / "missing.csv", {}),
                    Catch::Contains("missing.csv: cannot open"));
  CHECK_THROWS_WITH(parse_gyro_unit("rpm"), Catch::Contains("expected rad/s, deg/s or counts"));
  CHECK_THROWS_WITH(parse_accel_unit("ft/s2"), Catch::Contains("expected m/s2, g or counts"));
}

TEST_CASE("readers stream: memory grows with the kept columns, not the text", "[readers]") {
  cli::TempDir d;
  const std::size_t rows = 300000;  // ~50 MB of text in two files: each sample line plus a comment line
  {
    std::ofstream a(d / "a2.mat"), g(d / "g2.mat");
    const std::string comment = "% " + std::string(60, 'x') + "\n";
    char buf[160];
    for (std::size_t k = 0; k < rows; ++k) {
      std::snprintf(buf, sizeof buf, "   %.7e   %.7e   %.7e   %.7e\n", 0.01 * double(k + 1),
                    33108.0 + double(k % 7), 33329.0, 36429.0);
      a << buf << comment;
      g << buf << comment;
    }
  }
  const auto file_bytes = 2 * std::filesystem::file_size(d / "a2.mat");
  rusage before{};
  getrusage(RUSAGE_SELF, &before);
  ReadOptions o;
  o.acc_path = d / "a2.mat";
  o.gyro_path = d / "g2.mat";
  const Recording r = read_recording("imutk", "", o);
  rusage after{};
  getrusage(RUSAGE_SELF, &after);
  REQUIRE(r.rows() == rows);
  const double grown = double(after.ru_maxrss - before.ru_maxrss) * 1024.0;  // bytes (Linux: KiB)
  INFO("file " << file_bytes << " B, peak growth " << grown << " B");
#ifdef IMUCAL_TEST_ASAN
  WARN("peak-RSS bound not checked under AddressSanitizer (quarantine, shadow memory)");
  return;
#endif
  // 7 columns + the line index, doubled by vector growth at worst: ~128 B per row; the text is ~260 B per
  // row.
  CHECK(grown < 0.75 * double(file_bytes));
}
