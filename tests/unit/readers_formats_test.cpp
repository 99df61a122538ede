// The recording readers (io/readers/): one small file per format, read into t (s) and the six
// sensor columns in the declared units.
#include <catch2/catch.hpp>

#include <cmath>

#include "../functional/cli_run.hpp"
#include "io/readers/read_recording.hpp"

using namespace imucal::host;
using namespace imucal::host::readers;

TEST_CASE("imutk: two t x y z files, raw counts by default", "[readers]") {
  cli::TempDir d;
  cli::write_text(d / "acc.mat",
                  "   1.0e-02   3.3108e+04   3.3329e+04   3.6429e+04\n   2.0e-02   1   2   3\n");
  cli::write_text(d / "gyr.mat",
                  "   1.0e-02   3.2786e+04   3.2429e+04   3.2499e+04\n   2.0e-02   4   5   6\n");
  ReadOptions o;
  o.acc_path = d / "acc.mat";
  o.gyro_path = d / "gyr.mat";
  const Recording r = read_recording("imutk", "", o);
  REQUIRE(r.rows() == 2);
  CHECK(r.col("t")[1] == 0.02);
  CHECK(r.col("ax")[0] == 33108);
  CHECK(r.col("gz")[1] == 6);
  CHECK(r.metadata.at("gyro_units") == "counts");
  CHECK(r.metadata.at("accel_units") == "counts");
}

TEST_CASE("imucal: part labels, no time column (t = row / rate), gyro before accel", "[readers]") {
  cli::TempDir d;
  cli::write_text(
      d / "s.csv",
      "n_samples,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,part\n0,180,0,0,1,0,0,x_p\n1,0,-90,0,0,1,0,x_p\n");
  ReadOptions o;
  o.rate_hz = 100;
  o.units.gyro = GyroUnit::kDegPerS;
  o.units.accel = AccelUnit::kG;
  const Recording r = read_recording("imucal", d / "s.csv", o);
  REQUIRE(r.rows() == 2);
  CHECK(r.col("t")[1] == Approx(0.01));
  CHECK(r.col("gx")[0] == Approx(M_PI));
  CHECK(r.col("gy")[1] == Approx(-M_PI / 2));
  CHECK(r.col("ax")[0] == Approx(9.80665));
  CHECK(r.text.at("label")[0] == "x_p");
  CHECK(r.metadata.at("gyro_units") == "rad/s");
  CHECK_THROWS_WITH(read_recording("imucal", d / "s.csv", {}), Catch::Contains("--rate"));
}

TEST_CASE("cuyo: key,value metadata rows then ax..gz", "[readers]") {
  cli::TempDir d;
  cli::write_text(d / "c.csv",
                  "Fs,100\nLogging Type,0\nInitialization time,36.5\nWaiting time,3\nax,ay,az,gx,gy,gz\n"
                  "-12,-812,15032,-447,156,-86\n-208,-828,14796,-398,132,-63\n");
  const Recording r = read_recording("cuyo", d / "c.csv", {});
  REQUIRE(r.rows() == 2);
  CHECK(r.col("t")[1] == Approx(0.01));
  CHECK(r.col("az")[0] == 15032);
  CHECK(r.col("gx")[1] == -398);
  CHECK(r.metadata.at("init_static_s") == "36.5");
  CHECK(r.metadata.at("pose_wait_s") == "3");
}

TEST_CASE("xsens: MT Manager export, SampleTimeFine with wrap, optional Temperature", "[readers]") {
  cli::TempDir d;
  cli::write_text(d / "x.txt",
                  "// General information:\n//  MT Manager version: 2019.0.0\n// Update Rate: 100.0Hz\n"
                  "PacketCounter\tSampleTimeFine\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\tTemperature\n"
                  "1\t4294967000\t0.1\t0.2\t9.8\t0.01\t0.02\t0.03\t25.5\n"
                  "2\t4294967196\t0.1\t0.2\t9.8\t0.01\t0.02\t0.03\t25.5\n"
                  "3\t100\t0.1\t0.2\t9.8\t0.01\t0.02\t0.03\t25.6\n");
  const Recording r = read_recording("xsens", d / "x.txt", {});
  REQUIRE(r.rows() == 3);
  CHECK(r.col("t")[1] == Approx(0.0196));
  CHECK(r.col("t")[2] == Approx((4294967296.0 + 100 - 4294967000.0) * 1e-4));
  CHECK(r.col("temp")[2] == 25.6);
  CHECK(r.col("az")[0] == 9.8);
  CHECK(r.metadata.at("rate_hz") == "100");
  CHECK(r.metadata.at("gyro_units") == "rad/s");
}

TEST_CASE("euroc: imu0/data.csv found from the dataset folder, ns timestamps", "[readers]") {
  cli::TempDir d;
  std::filesystem::create_directories(d.path() / "mav0" / "imu0");
  cli::write_text(d / "mav0/imu0/data.csv",
                  "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],"
                  "a_RS_S_x [m s^-2],a_RS_S_y [m s^-2],a_RS_S_z [m s^-2]\n"
                  "1403636579758555392,-0.099134701513277898,0.14032447186034408,0.02722713633111154,"
                  "8.1476917083333333,-0.37592158333333331,-2.4026292499999999\n"
                  "1403636579763555584,-0.099134701513277898,0.13404128747576709,0.025132741228718343,"
                  "8.033280791666666,-0.40861041666666664,-2.4026292499999999\n");
  const Recording r = read_recording("euroc", d.path().string(), {});
  REQUIRE(r.rows() == 2);
  CHECK(r.col("t")[1] == Approx(0.005000192).epsilon(1e-12));
  CHECK(r.col("ax")[1] == 8.033280791666666);
  CHECK(r.col("gx")[0] == -0.099134701513277898);
}

TEST_CASE("csv: the default format with the units flags", "[readers]") {
  cli::TempDir d;
  cli::write_text(d / "r.csv", "t,gx,gy,gz,ax,ay,az,extra\n0,180,0,0,0,0,1,a\n0.01,0,0,0,0,0,1,b\n");
  ReadOptions o;
  o.units.gyro = GyroUnit::kDegPerS;
  o.units.accel = AccelUnit::kG;
  const Recording r = read_recording("csv", d / "r.csv", o);
  CHECK(r.col("gx")[0] == Approx(M_PI));
  CHECK(r.col("az")[1] == Approx(9.80665));
  CHECK(read_recordings("csv", {d / "r.csv", d / "r.csv"}, {}).size() == 2);
}
