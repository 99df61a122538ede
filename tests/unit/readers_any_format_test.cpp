// The one reader of every command (io/readers/read_recording.hpp): every format gives the same
// samples; counts with a nominal sensitivity become SI; the column format; the time base (no t,
// a sample counter with gaps and wraps, t and counter disagreeing, gaps in t); and `convert`
// (io/convert_recording.hpp) read back gives the same samples.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "io/channels.hpp"
#include "io/convert_recording.hpp"
#include "io/errors.hpp"
#include "io/readers/read_recording.hpp"
#include "readers_fixtures.hpp"

using namespace imucal::host;
using namespace imucal::host::readers;

namespace {

ReadOptions counts_options(const cli::TempDir& d) {
  ReadOptions o;
  o.units.gyro = GyroUnit::kCounts;
  o.units.accel = AccelUnit::kCounts;
  o.rate_hz = fixtures::kRate;
  o.acc_path = d / "acc.txt";
  o.gyro_path = d / "gyr.txt";
  return o;
}

void check_fixture_samples(const Recording& r, double gyro_k = 1.0, double accel_k = 1.0) {
  REQUIRE(r.rows() == std::size_t(fixtures::kRows));
  for (int i = 0; i < fixtures::kRows; ++i) {
    INFO("row " << i);
    CHECK(r.col("t")[i] == Approx(i / fixtures::kRate).margin(1e-9));
    for (int c = 0; c < 6; ++c) {
      const double k = c < 3 ? gyro_k : accel_k;
      CHECK(r.col(kSensorColumns[c])[i] == Approx(fixtures::counts(i, c) * k).epsilon(1e-12));
    }
  }
}

std::vector<std::string> warnings;
ReadOptions collecting(ReadOptions o) {
  warnings.clear();
  o.warn = [](const std::string& m) { warnings.push_back(m); };
  return o;
}

}  // namespace

TEST_CASE("every format: the same samples, held in counts when told", "[readers]") {
  for (const char* f : fixtures::kFormats) {
    INFO(f);
    cli::TempDir d;
    const std::string path = fixtures::write_format(d, f);
    const Recording r = read_recording(f, path, counts_options(d));
    check_fixture_samples(r);
    CHECK(r.metadata.at("gyro_units") == "counts");
    CHECK(r.metadata.at("accel_units") == "counts");
    CHECK(r.metadata.at("rate_hz") == "100");
  }
}

TEST_CASE("counts with a nominal sensitivity become SI, and say so", "[readers]") {
  for (const char* f : fixtures::kFormats) {
    INFO(f);
    cli::TempDir d;
    const std::string path = fixtures::write_format(d, f);
    ReadOptions o = counts_options(d);
    o.units = {};
    o.units.gyro_counts_per_deg_s = 131.0;  // MPU-6050 +-250 deg/s
    o.units.accel_counts_per_g = 16384.0;   // +-2 g
    const Recording r = read_recording(f, path, o);
    check_fixture_samples(r, M_PI / 180.0 / 131.0, 9.80665 / 16384.0);
    CHECK(r.metadata.at("gyro_units") == "rad/s");
    CHECK(r.metadata.at("accel_units") == "m/s2");
    CHECK(r.metadata.at("gyro_units_in_file") == "counts");
    CHECK(r.metadata.at("gyro_counts_per_deg_s") == "131");
    // 15030 counts at 16384 per g: 0.91736 g = 8.99621 m/s^2
    CHECK(fixtures::counts(0, 5) == 15030);
    CHECK(r.col("az")[0] == Approx(8.99621).epsilon(1e-5));
  }
  cli::TempDir d;
  const std::string path = fixtures::write_format(d, "csv");
  ReadOptions o;
  o.units.gyro = GyroUnit::kDegPerS;
  o.units.gyro_counts_per_deg_s = 131.0;
  CHECK_THROWS_WITH(read_recording("csv", path, o), Catch::Contains("--gyro-units is deg/s"));
}

TEST_CASE("csv without unit flags: the units its metadata names", "[readers]") {
  cli::TempDir d;
  cli::write_text(d / "m.csv", "# gyro_units=counts\n# accel_units=g\nt,gx,gy,gz,ax,ay,az\n0,1,2,3,0,0,1\n");
  const Recording r = read_recording("csv", d / "m.csv", {});
  CHECK(r.metadata.at("gyro_units") == "counts");
  CHECK(r.metadata.at("accel_units") == "m/s2");
  CHECK(r.col("gz")[0] == 3);
  CHECK(r.col("az")[0] == Approx(9.80665));
  cli::write_text(d / "bad.csv", "# gyro_units=dps\nt,gx,gy,gz,ax,ay,az\n0,1,2,3,0,0,1\n");
  CHECK_THROWS_WITH(read_recording("csv", d / "bad.csv", {}), Catch::Contains("gyro_units=dps"));
}

TEST_CASE("column format: one series, field names, skipped fields", "[readers]") {
  cli::TempDir d;
  cli::write_text(d / "one.txt", "# comment\n1.5\n2.5\n\n3.5\n");
  ReadOptions o;
  o.need_sensors = false;
  const Recording one = read_recording("column", d / "one.txt", o);
  CHECK(one.col("value") == std::vector<double>{1.5, 2.5, 3.5});
  CHECK_THROWS_WITH(read_recording("column", d / "one.txt", {}), Catch::Contains("--column-names"));
  cli::write_text(d / "named.txt", "7,9,0.1,0.2,0.3,1,2,3\n8,9,0.1,0.2,0.3,1,2,3\n");
  ReadOptions n;
  n.column_names = {"counter", "-", "gx", "gy", "gz", "ax", "ay", "az"};
  n.rate_hz = 50;
  const Recording r = read_recording("column", d / "named.txt", n);
  CHECK(r.col("t") == std::vector<double>{0.0, 0.02});
  CHECK(r.col("gy")[1] == 0.2);
  CHECK(r.metadata.at("time_source") == "counter");
  cli::write_text(d / "lab.txt", "0 0 0 0 0 0 9.8 z_up\n0.01 0 0 0 0 0 9.8 z_up\n");
  ReadOptions l;
  l.column_names = {"t", "gx", "gy", "gz", "ax", "ay", "az", "label"};
  const Recording lab = read_recording("column", d / "lab.txt", l);
  CHECK(lab.text.at("label") == std::vector<std::string>{"z_up", "z_up"});
  CHECK(lab.col("az")[1] == 9.8);
  cli::write_text(d / "three.txt", "1 2 3\n");
  CHECK_THROWS_WITH(read_recording("column", d / "three.txt", {}), Catch::Contains("3 numbers a line"));
}

TEST_CASE("no t: t = row / rate, or counter / rate; a rate is required", "[readers][time]") {
  cli::TempDir d;
  cli::write_text(d / "not.csv", "gx,gy,gz,ax,ay,az\n0,0,0,0,0,9.8\n0,0,0,0,0,9.8\n0,0,0,0,0,9.8\n");
  CHECK_THROWS_WITH(read_recording("csv", d / "not.csv", {}),
                    Catch::Contains("no 't' column: pass --rate HZ (t = row / rate)"));
  ReadOptions o;
  o.rate_hz = 200;
  const Recording r = read_recording("csv", d / "not.csv", o);
  CHECK(r.col("t") == std::vector<double>{0.0, 0.005, 0.01});
  CHECK(r.column_order.front() == "t");
  CHECK(r.metadata.at("time_source") == "row");
}

TEST_CASE("counter gaps: dropped samples found, t from the counter, 16-bit wrap", "[readers][time]") {
  cli::TempDir d;
  // 65534, 65535, (0, 1 dropped), 2, 3, (4..6 dropped), 7
  cli::write_text(d / "c.csv",
                  "counter,gx,gy,gz,ax,ay,az\n65534,0,0,0,0,0,9.8\n65535,0,0,0,0,0,9.8\n2,0,0,0,0,0,9.8\n"
                  "3,0,0,0,0,0,9.8\n7,0,0,0,0,0,9.8\n");
  ReadOptions o = collecting({});
  o.rate_hz = 100;
  const Recording r = read_recording("csv", d / "c.csv", o);
  const std::vector<double>& t = r.col("t");
  REQUIRE(t.size() == 5);
  CHECK(t[1] == Approx(0.01));
  CHECK(t[2] == Approx(0.04));
  CHECK(t[3] == Approx(0.05));
  CHECK(t[4] == Approx(0.09));
  CHECK(r.metadata.at("dropped_samples") == "5");
  CHECK(r.metadata.at("dropped_gaps") == "2");
  CHECK(r.metadata.at("longest_gap_samples") == "3");
  CHECK(r.metadata.at("first_gap_line") == "4");
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Catch::Contains("c.csv:4: 5 dropped samples in 2 counter gaps (longest 3"));
  CHECK_THAT(describe_recording(r), Catch::Contains("5 dropped samples in 2 gaps (longest 3)"));

  // 32-bit counters wrap at 2^32; a counter that goes back (not a wrap) or repeats is an error.
  cli::write_text(d / "c32.csv", "counter,gx,gy,gz,ax,ay,az\n4294967295,0,0,0,0,0,9.8\n0,0,0,0,0,0,9.8\n");
  CHECK(read_recording("csv", d / "c32.csv", o).col("t")[1] == Approx(0.01));
  cli::write_text(d / "back.csv", "counter,gx,gy,gz,ax,ay,az\n10,0,0,0,0,0,9.8\n9,0,0,0,0,0,9.8\n");
  CHECK_THROWS_WITH(read_recording("csv", d / "back.csv", o),
                    Catch::Contains("back.csv:3: column 'counter': 9 after 10"));
  cli::write_text(d / "frac.csv", "counter,gx,gy,gz,ax,ay,az\n1.5,0,0,0,0,0,9.8\n");
  CHECK_THROWS_WITH(read_recording("csv", d / "frac.csv", o), Catch::Contains("integer sample counter"));
}

TEST_CASE("t and a counter: disagreements reported, t kept; gaps in t alone", "[readers][time]") {
  cli::TempDir d;
  // The counter skips one sample at row 3, t does not: they disagree there.
  cli::write_text(
      d / "tc.csv",
      "t,counter,gx,gy,gz,ax,ay,az\n0,1,0,0,0,0,0,9.8\n0.01,2,0,0,0,0,0,9.8\n0.02,4,0,0,0,0,0,9.8\n");
  ReadOptions o = collecting({});
  o.rate_hz = 100;
  const Recording r = read_recording("csv", d / "tc.csv", o);
  CHECK(r.col("t")[2] == 0.02);
  REQUIRE(warnings.size() == 2);
  CHECK_THAT(warnings[1], Catch::Contains("tc.csv:4: t and counter disagree at 1 rows"));
  // No counter: a step of t above 1.5 periods (the median step here) is a gap.
  cli::write_text(d / "tg.csv",
                  "t,gx,gy,gz,ax,ay,az\n0,0,0,0,0,0,9.8\n0.01,0,0,0,0,0,9.8\n0.02,0,0,0,0,0,9.8\n"
                  "0.05,0,0,0,0,0,9.8\n0.06,0,0,0,0,0,9.8\n");
  const Recording g = read_recording("csv", d / "tg.csv", collecting({}));
  CHECK(g.metadata.at("time_gaps") == "1");
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Catch::Contains("tg.csv:5: 1 gaps in t longer than 1.5 sample periods"));
  CHECK_THAT(warnings[0], Catch::Contains("about 2 samples missing"));
}

TEST_CASE("convert: any format to csv, read back the same samples", "[readers][convert]") {
  for (const char* f : fixtures::kFormats) {
    INFO(f);
    cli::TempDir d;
    const std::string path = fixtures::write_format(d, f);
    ReadOptions o = counts_options(d);
    const ConvertResult c = convert_recording(f, path, o, d / "out.csv");
    CHECK_THAT(c.summary, Catch::Contains("64 samples, 100 Hz, gyro counts, accel counts"));
    const Recording back = read_recording("csv", d / "out.csv", {});  // units from its metadata
    check_fixture_samples(back);
    CHECK(back.metadata.at("gyro_units") == "counts");
    CHECK(back.metadata.at("source_format") == f);
    std::vector<std::string> order{"t", "gx", "gy", "gz", "ax", "ay", "az"};
    if (std::string(f) == "xsens") {  // its PacketCounter is kept as the counter
      order.insert(order.begin() + 1, "counter");
      CHECK(back.col("counter")[0] == 7);
      CHECK(back.metadata.at("dropped_samples") == "0");
    }
    CHECK(back.column_order == order);
  }
  cli::TempDir d;
  cli::write_text(d / "c.csv", "counter,gx,gy,gz,ax,ay,az\n5,0,0,0,0,0,9.8\n8,0,0,0,0,0,9.8\n");
  ReadOptions o;
  o.rate_hz = 10;
  const ConvertResult c = convert_recording("csv", d / "c.csv", o, d / "c_out.csv");
  CHECK_THAT(c.summary, Catch::Contains("2 dropped samples in 1 gaps (longest 2), t = counter / rate"));
  const Recording back = read_recording("csv", d / "c_out.csv", {});
  CHECK(back.col("t") == std::vector<double>{0.0, 0.3});
  CHECK(back.col("counter") == std::vector<double>{5, 8});
  CHECK(back.metadata.at("dropped_samples") == "2");
  // Nothing is written when the input is refused.
  CHECK_THROWS_AS(convert_recording("csv", d / "c.csv", {}, d / "none.csv"), InputError);
  CHECK_FALSE(cli::exists(d / "none.csv"));
}

TEST_CASE("xsens: PacketCounter gaps are dropped packets, t stays right", "[readers][time]") {
  cli::TempDir d;
  cli::write_text(d / "x.txt",
                  "// Update Rate: 100.0Hz\nPacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n"
                  "65534\t0\t0\t9.8\t0\t0\t0\n65535\t0\t0\t9.8\t0\t0\t0\n1\t0\t0\t9.8\t0\t0\t0\n");
  const Recording r = read_recording("xsens", d / "x.txt", collecting({}));
  CHECK(r.col("t")[2] == Approx(0.03));
  CHECK(r.metadata.at("dropped_samples") == "1");
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Catch::Contains("x.txt:5: 1 dropped samples in 1 counter gaps"));
}
