// Issue #12, the real bench: mistakes that gave a plausible answer with exit status 0 (a new user's
// run of session 19) are refused, or bridged and said. Each case against the simulator's truth:
//   * ferraris with dropped samples: each turn integrated over its t span (was n / rate: gyro scale
//     9 % low), in the csv and in the peer's format (its `samples` counter within a section);
//   * --rate that disagrees with the file's t (ferraris took it: gyro scale 2x) is refused;
//   * t in ms read as s (multi-position, allan, lsq: every rate 1000x off) is refused, naming
//     --time-unit, and --time-unit ms gives the seconds file's answer;
//   * a deg/s gyro or a g accel fed to ferraris as SI (M diagonal 57.3, 0.102) is refused, naming
//     the units flag, and that flag gives the SI answer;
//   * a turn's direction given the wrong way round (gyro and accel of opposite handedness:
//     corrected rates mirrored) warns, on the console and in quality.notes.
#include <catch2/catch.hpp>

#include <Eigen/LU>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_run.hpp"
#include "model/calibration.hpp"

using imucal::host::Calibration;
using imucal::host::read_calibration;

namespace {

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The csv with every data row's fields col .. col + count - 1 (0-based) multiplied by k, then
// rounded to a multiple of `step` when step > 0 (the header and # lines kept).
void scale_column(const std::string& in, const std::string& out, int col, double k, int count = 1,
                  double step = 0.0) {
  std::ifstream f(in);
  std::ofstream o(out);
  std::string line;
  bool header = true;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#' || header) {
      header = header && (line.empty() || line[0] == '#');
      o << line << '\n';
      continue;
    }
    std::stringstream ss(line);
    std::string field, row;
    for (int i = 0; std::getline(ss, field, ','); ++i) {
      if (i >= col && i < col + count) {
        std::ostringstream v;
        v.precision(17);
        const double x = std::stod(field) * k;
        v << (step > 0.0 ? step * std::round(x / step) : x);
        field = v.str();
      }
      row += (i ? "," : "") + field;
    }
    o << row << '\n';
  }
}

// The simulated csv (counter,t,gx,gy,gz,ax,ay,az,temp,label,...) in the peer's format:
// part,samples,acc_x..acc_z,gyr_x..gyr_z.
void to_peer_format(const std::string& in, const std::string& out) {
  std::ifstream f(in);
  std::ofstream o(out);
  std::string line;
  bool header = true;
  o << "part,samples,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n";
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      REQUIRE(line.rfind("counter,t,gx,gy,gz,ax,ay,az,temp,label", 0) == 0);
      header = false;
      continue;
    }
    std::stringstream ss(line);
    std::string v[10];
    for (auto& x : v) std::getline(ss, x, ',');
    o << v[9] << ',' << v[0] << ',' << v[5] << ',' << v[6] << ',' << v[7] << ',' << v[2] << ',' << v[3] << ','
      << v[4] << '\n';
  }
}

// A short simulated rig (Xsens default): six.csv (six-position, seed 1) and rate.csv (rate-test, seed 2).
void simulate_rig(const cli::TempDir& d) {
  REQUIRE(
      cli::run("simulate --scenario six-position --seed 1 --duration-scale 0.2 -o '" + d / "six.csv" + "'", d)
          .status == 0);
  REQUIRE(
      cli::run("simulate --scenario rate-test --seed 2 --duration-scale 0.2 -o '" + d / "rate.csv" + "'", d)
          .status == 0);
}

double max_diag_error(const Calibration& c, const Calibration& truth) {
  double e = 0.0;
  for (int i = 0; i < 3; ++i) e = std::max(e, std::abs(c.gyro.matrix(i, i) - truth.gyro.matrix(i, i)));
  return e;
}

}  // namespace

TEST_CASE("ferraris bridges dropped samples in a turn, in the csv and in the peer's format",
          "[cli][bench][ferraris]") {
  const cli::TempDir d;
  REQUIRE(cli::run("simulate --scenario ferraris --seed 11 -o '" + d / "full.csv" + "' --truth '" +
                       d / "truth.json" + "'",
                   d)
              .status == 0);
  REQUIRE(
      cli::run("simulate --scenario ferraris --seed 11 --drop-fraction 0.1 -o '" + d / "drop.csv" + "'", d)
          .status == 0);
  const Calibration truth = read_calibration(d / "truth.json");
  REQUIRE(cli::run("calibrate --method ferraris -i '" + d / "full.csv" + "' -o '" + d / "full.json" + "'", d)
              .status == 0);
  const Calibration full = read_calibration(d / "full.json");
  CHECK(max_diag_error(full, truth) < 1e-3);

  const cli::Result r =
      cli::run("calibrate --method ferraris -i '" + d / "drop.csv" + "' -o '" + d / "drop.json" + "'", d);
  REQUIRE(r.status == 0);
  const Calibration drop = read_calibration(d / "drop.json");
  // n / rate gave 0.910-0.914 against 1.0015 here.
  CHECK(max_diag_error(drop, truth) < 2e-3);
  CHECK(has(r.out, "note: turn with gaps in t: x_rot: "));
  CHECK(has(drop.quality["notes"].dump(), "turn with gaps in t"));
  // A gap in a static pose, no rate given: the rate is the median step's, not n / span.
  REQUIRE(cli::run("simulate --scenario ferraris --seed 11 --drop-gaps 50:20 -o '" + d / "gap.csv" + "'", d)
              .status == 0);
  {
    std::ifstream in(d / "gap.csv");
    std::ofstream out(d / "gap_norate.csv");
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("# rate_hz=", 0) != 0) out << line << '\n';
  }
  REQUIRE(
      cli::run("calibrate --method ferraris -i '" + d / "gap_norate.csv" + "' -o '" + d / "g.json" + "'", d)
          .status == 0);
  CHECK(max_diag_error(read_calibration(d / "g.json"), truth) < 1e-3);  // (n - 1) / span gave 1.088
  // A 2 s gap inside a 10 s turn is too much to bridge.
  REQUIRE(cli::run("simulate --scenario ferraris --seed 11 --drop-gaps 119:2 -o '" + d / "long.csv" + "'", d)
              .status == 0);
  const cli::Result lg =
      cli::run("calibrate --method ferraris -i '" + d / "long.csv" + "' -o '" + d / "l.json" + "'", d);
  CHECK(lg.status != 0);
  CHECK(has(lg.err, "x_rot has a gap of 2"));
  CHECK(has(lg.err, "re-record the turn"));
  CHECK_FALSE(cli::exists(d / "l.json"));
  CHECK_FALSE(has(
      cli::run("calibrate --method ferraris -i '" + d / "full.csv" + "' -o '" + d / "f2.json" + "'", d).out,
      "gaps in t"));

  // The peer's format: t from its `samples` counter within each section.
  to_peer_format(d / "drop.csv", d / "peer.csv");
  const cli::Result p = cli::run(
      "calibrate --method ferraris --format imucal --rate 200 --gyro-units rad/s "
      "--accel-units m/s2 --gravity 9.808980817947601 -i '" +
          d / "peer.csv" + "' -o '" + d / "peer.json" + "'",
      d);
  REQUIRE(p.status == 0);
  CHECK(max_diag_error(read_calibration(d / "peer.json"), truth) < 2e-3);
  CHECK(has(p.err, "gaps in t"));  // the reader says so too
  CHECK(has(p.out, "note: turn with gaps in t"));
}

TEST_CASE("a --rate that disagrees with the file's t is refused", "[cli][bench][rate]") {
  const cli::TempDir d;
  REQUIRE(cli::run("simulate --scenario ferraris --seed 11 -o '" + d / "f.csv" + "'", d).status == 0);
  const cli::Result r = cli::run(
      "calibrate --method ferraris --rate 100 -i '" + d / "f.csv" + "' -o '" + d / "x.json" + "'", d);
  CHECK(r.status != 0);
  CHECK(has(r.err, "--rate 100 Hz disagrees with the file's t column (mean step 0.005 s = 200 Hz)"));
  CHECK_FALSE(cli::exists(d / "x.json"));
  CHECK(
      cli::run("calibrate --method ferraris --rate 200 -i '" + d / "f.csv" + "' -o '" + d / "y.json" + "'", d)
          .status == 0);
}

TEST_CASE("t in milliseconds is refused, naming --time-unit, which then gives the seconds answer",
          "[cli][bench][time]") {
  const cli::TempDir d;
  REQUIRE(
      cli::run("simulate --scenario six-position --seed 3 --duration-scale 0.3 -o '" + d / "s.csv" + "'", d)
          .status == 0);
  scale_column(d / "s.csv", d / "ms.csv", 0, 1000.0);  // t,gx,...: t in ms
  cli::Result r =
      cli::run("calibrate --method six-position -i '" + d / "ms.csv" + "' -o '" + d / "x.json" + "'", d);
  CHECK(r.status != 0);
  CHECK(has(r.err,
            "column t steps by 5 (the median step): 0.2 Hz if it is in s, slow for an IMU; 200 Hz if in ms"));
  CHECK(has(r.err, "give --time-unit ms, us or ns"));
  CHECK_FALSE(cli::exists(d / "x.json"));
  r = cli::run("allan -i '" + d / "ms.csv" + "' -o '" + d / "a.json" + "'", d);
  CHECK(r.status != 0);
  CHECK(has(r.err, "give --time-unit ms, us or ns"));
  // A format that makes its own t in seconds takes no --time-unit.
  cli::write_text(d / "peer.csv",
                  "acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n1,2,3,4,5,6\n1,2,3,4,5,6\n1,2,3,4,5,6\n");
  r = cli::run("convert --format imucal --rate 200 --time-unit ms -i '" + d / "peer.csv" + "' -o '" +
                   d / "c.csv" + "'",
               d);
  CHECK(r.status != 0);
  CHECK(has(r.err, "--time-unit applies to a t column of the file's own numbers"));
  REQUIRE(cli::run("calibrate --method six-position -i '" + d / "s.csv" + "' -o '" + d / "s.json" + "'", d)
              .status == 0);
  REQUIRE(cli::run("calibrate --method six-position --time-unit ms -i '" + d / "ms.csv" + "' -o '" +
                       d / "ms.json" + "'",
                   d)
              .status == 0);
  const Calibration s = read_calibration(d / "s.json"), ms = read_calibration(d / "ms.json");
  CHECK((s.gyro.bias - ms.gyro.bias).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((s.accel.matrix - ms.accel.matrix).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(ms.rate_hz == Approx(200.0));
}

TEST_CASE("ferraris refuses a deg/s gyro or a g accel read as SI, naming the units flag",
          "[cli][bench][units]") {
  const cli::TempDir d;
  REQUIRE(cli::run("simulate --scenario ferraris --seed 11 -o '" + d / "f.csv" + "'", d).status == 0);
  scale_column(d / "f.csv", d / "deg.csv", 1, 180.0 / M_PI, 3);  // t,gx,gy,gz,...: the gyro in deg/s
  scale_column(d / "f.csv", d / "g.csv", 4, 1.0 / 9.80665, 3);   // ...,ax,ay,az: the accel in g
  cli::Result r =
      cli::run("calibrate --method ferraris -i '" + d / "deg.csv" + "' -o '" + d / "x.json" + "'", d);
  CHECK(r.status != 0);
  CHECK(has(r.err, "the gyro matrix diagonal is 57."));
  CHECK(has(r.err, "give --gyro-units deg/s"));
  CHECK_FALSE(cli::exists(d / "x.json"));
  r = cli::run("calibrate --method ferraris -i '" + d / "g.csv" + "' -o '" + d / "x.json" + "'", d);
  CHECK(r.status != 0);
  CHECK(has(r.err, "the accel matrix diagonal is 0.10"));
  CHECK(has(r.err, "give --accel-units g"));
  REQUIRE(
      cli::run("calibrate --method ferraris -i '" + d / "f.csv" + "' -o '" + d / "si.json" + "'", d).status ==
      0);
  REQUIRE(cli::run("calibrate --method ferraris --gyro-units deg/s -i '" + d / "deg.csv" + "' -o '" +
                       d / "deg.json" + "'",
                   d)
              .status == 0);
  r = cli::run(
      "calibrate --method ferraris --rotation-deg -720 -i '" + d / "f.csv" + "' -o '" + d / "x.json" + "'",
      d);
  CHECK(r.status != 0);  // one turn given as two: M_g 0.5
  CHECK(has(r.err, "the gyro matrix diagonal is 0.50"));
  CHECK(has(r.err, "--rotation-deg"));
  const Calibration si = read_calibration(d / "si.json"), deg = read_calibration(d / "deg.json");
  CHECK((si.gyro.matrix - deg.gyro.matrix).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("a turn given the wrong way round (opposite handedness) warns", "[cli][bench][handedness]") {
  const cli::TempDir d;
  REQUIRE(cli::run("simulate --scenario ferraris --seed 11 -o '" + d / "f.csv" + "'", d).status == 0);
  const cli::Result ok =
      cli::run("calibrate --method ferraris -i '" + d / "f.csv" + "' -o '" + d / "ok.json" + "'", d);
  REQUIRE(ok.status == 0);
  CHECK_FALSE(has(ok.out, "opposite handedness"));
  const cli::Result r = cli::run(
      "calibrate --method ferraris --rotation-deg 360 -i '" + d / "f.csv" + "' -o '" + d / "x.json" + "'", d);
  REQUIRE(r.status == 0);  // a sensor may be wired so: said, not refused
  CHECK(has(r.out, "warning: opposite handedness: det M_g = -1.0"));
  CHECK(has(r.out, "-360 is clockwise, 360 counter-clockwise"));
  const Calibration c = read_calibration(d / "x.json");
  CHECK(c.gyro.matrix.determinant() < 0.0);
  CHECK(has(c.quality["notes"].dump(), "opposite handedness"));
}

TEST_CASE("several rates under one label are refused, and --rate-tolerance is not offered for them",
          "[cli][bench][rates]") {
  const cli::TempDir d;
  REQUIRE(
      cli::run("simulate --scenario six-position --seed 1 --duration-scale 0.2 -o '" + d / "six.csv" + "'", d)
          .status == 0);
  // Five levels about x, labelled rot_x_cw / rot_x_ccw by sign: 0.2 .. 1 rad/s under one label.
  REQUIRE(
      cli::run("simulate --scenario step-rates --up x --rates -1:1:11 --duration-scale 0.1 --seed 2 -o '" +
                   d / "st.csv" + "'",
               d)
          .status == 0);
  const std::string in = " -i '" + d / "six.csv" + "' -i '" + d / "st.csv" + "'";
  cli::Result r = cli::run("calibrate --method lsq" + in + " -o '" + d / "x.json" + "'", d);
  CHECK(r.status != 0);
  CHECK(has(r.err, "is no sensor's: the labels rot_<axis>_cw / _ccw mean turns at the one rate reference"));
  CHECK_FALSE(has(r.err, "--rate-tolerance"));
  // Past the tolerance (the advice of old), the pooling of the levels is refused.
  r = cli::run("calibrate --method lsq --rate-tolerance 0.96" + in + " -o '" + d / "x.json" + "'", d);
  CHECK(r.status != 0);
  CHECK(has(r.err, "segments of one label must turn at one rate"));
  CHECK(has(r.err, "--method holds"));
  CHECK_FALSE(cli::exists(d / "x.json"));
}

TEST_CASE("apply warns when the input looks like other units than the blob's", "[cli][bench][apply]") {
  const cli::TempDir d;
  simulate_rig(d);  // six.csv, rate.csv
  REQUIRE(cli::run("simulate --scenario dynamic --seed 3 --duration-scale 0.1 -o '" + d / "dyn.csv" + "'", d)
              .status == 0);
  REQUIRE(cli::run("calibrate --method lsq -i '" + d / "six.csv" + "' -i '" + d / "rate.csv" + "' -o '" +
                       d / "c.json" + "'",
                   d)
              .status == 0);
  REQUIRE(cli::run("export -i '" + d / "c.json" + "' -o '" + d / "c.bin" + "'", d).status == 0);
  scale_column(d / "dyn.csv", d / "g.csv", 4, 1.0 / 9.80665, 3);   // t,gx,gy,gz,ax,ay,az: accel in g
  scale_column(d / "dyn.csv", d / "deg.csv", 1, 180.0 / M_PI, 3);  // gyro in deg/s
  cli::Result r =
      cli::run("apply -m '" + d / "c.bin" + "' -i '" + d / "dyn.csv" + "' -o '" + d / "o.csv" + "'", d);
  REQUIRE(r.status == 0);
  CHECK_FALSE(has(r.err, "warning"));
  r = cli::run("apply -m '" + d / "c.bin" + "' -i '" + d / "g.csv" + "' -o '" + d / "o.csv" + "'", d);
  REQUIRE(r.status == 0);  // a file may be so: said, not refused
  CHECK(has(r.err, "warning: the corrected accel's median |a| is 1.0"));
  CHECK(has(r.err, "--accel-units g"));
  r = cli::run("apply -m '" + d / "c.bin" + "' -i '" + d / "deg.csv" + "' -o '" + d / "o.csv" + "'", d);
  REQUIRE(r.status == 0);
  CHECK(has(r.err, "samples ("));
  CHECK(has(r.err, "flagged at the blob's range or not finite (the status column)"));
  CHECK(has(r.err, "--gyro-units deg/s"));
}

TEST_CASE("a deg/s gyro on a rate table and a dead gyro axis are named as such", "[cli][bench][rates]") {
  const cli::TempDir d;
  simulate_rig(d);  // six.csv, rate.csv
  scale_column(d / "rate.csv", d / "deg.csv", 1, 180.0 / M_PI, 3);
  scale_column(d / "rate.csv", d / "dead.csv", 3, 0.0, 1);  // gz reads 0
  cli::Result r =
      cli::run("calibrate --method rate-test -i '" + d / "deg.csv" + "' -o '" + d / "x.json" + "'", d);
  CHECK(r.status != 0);
  CHECK(has(r.err, "the file's gyro reads deg/s, not rad/s? give --gyro-units deg/s"));
  r = cli::run("calibrate --method rate-test -i '" + d / "dead.csv" + "' -o '" + d / "x.json" + "'", d);
  CHECK(r.status != 0);
  CHECK(has(r.err, "no turn on the gyro's z axis: a dead axis"));
  CHECK_FALSE(cli::exists(d / "x.json"));
}

TEST_CASE("an accel quantised coarser than its noise warns; the gravity used is said",
          "[cli][bench][quantised]") {
  const cli::TempDir d;
  REQUIRE(
      cli::run("simulate --scenario six-position --seed 1 --duration-scale 0.2 -o '" + d / "six.csv" + "'", d)
          .status == 0);
  scale_column(d / "six.csv", d / "q.csv", 4, 1.0, 3, 0.1);  // ax ay az rounded to 0.1 m/s2
  cli::Result r =
      cli::run("calibrate --method six-position -i '" + d / "six.csv" + "' -o '" + d / "a.json" + "'", d);
  REQUIRE(r.status == 0);
  CHECK_FALSE(has(r.out, "quantised"));
  CHECK(has(r.out, "gravity 9.808981 m/s2 (metadata)"));
  r = cli::run("calibrate --method six-position -i '" + d / "q.csv" + "' -o '" + d / "q.json" + "'", d);
  REQUIRE(r.status == 0);
  CHECK(has(r.out, "warning: quantised coarser than the noise: accel x, y, z"));
  CHECK(has(r.out, "(up to 0.1 m/s2)"));
  CHECK_FALSE(has(r.out, "quantised coarser than the noise: gyro"));
  CHECK(has(read_calibration(d / "q.json").quality["notes"].dump(), "quantised coarser than the noise"));
}
