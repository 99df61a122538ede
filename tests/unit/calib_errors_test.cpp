// Bad calibration input: one-line InputError naming the file and what is wrong.
#include <catch2/catch.hpp>

#include "calib/calibrate.hpp"
#include "calib_synth.hpp"
#include "io/errors.hpp"

using namespace imucal::host;
using namespace imucal::host::calib;
using Catch::Contains;

namespace {
CalibrateOptions lsq() {
  CalibrateOptions o;
  o.latitude_deg = 90.0;
  return o;
}
bool one_line(const std::string& s) { return s.find('\n') == std::string::npos; }
}  // namespace

TEST_CASE("missing column names the file and the column", "[calib]") {
  calib_synth::Options so;
  Recording rec = calib_synth::make_recording(calib_synth::default_truth(), so, "lab.csv");
  rec.numeric.erase("gy");
  try {
    calibrate({rec}, lsq());
    FAIL("no throw");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("lab.csv") && Contains("gy"));
    CHECK(one_line(e.what()));
  }
}

TEST_CASE("a missing pose is named with what to add", "[calib]") {
  calib_synth::Options so;
  so.poses = {"x_up",     "x_down",    "y_up",     "z_up",      "z_down",  "rot_x_ccw",
              "rot_x_cw", "rot_y_ccw", "rot_y_cw", "rot_z_ccw", "rot_z_cw"};
  const Recording rec = calib_synth::make_recording(calib_synth::default_truth(), so, "lab.csv");
  for (Method m : {Method::kSixPosition, Method::kRateTest}) {
    auto o = lsq();
    o.method = m;
    CHECK_THROWS_WITH(calibrate({rec}, o),
                      Contains("lab.csv") && Contains("no y_down segment found: add a pose "
                                                      "with -Y up"));
  }
  // lsq: five static poses plus the rate holds still determine the accel; six-position needs all.
  CHECK_NOTHROW(calibrate({rec}, lsq()));
}

TEST_CASE("missing rotations: rate-test and lsq say which", "[calib]") {
  calib_synth::Options so;
  so.poses = {"x_up", "x_down", "y_up", "y_down", "z_up", "z_down", "rot_z_ccw", "rot_z_cw"};
  const Recording rec = calib_synth::make_recording(calib_synth::default_truth(), so, "lab.csv");
  auto o = lsq();
  CHECK_THROWS_WITH(calibrate({rec}, o), Contains("lab.csv: lsq: the gyro is not observable") &&
                                             Contains("no rot_x_ccw segment found") &&
                                             Contains("no rot_y_cw segment found"));
  o.method = Method::kRateTest;
  CHECK_THROWS_WITH(calibrate({rec}, o),
                    Contains("rate-test") && Contains("no rot_x_cw segment found: add a clockwise"));
  o.method = Method::kSixPosition;
  CHECK_NOTHROW(calibrate({rec}, o));
}

TEST_CASE("a rotation off the rate reference is refused", "[calib]") {
  calib_synth::Options so;
  so.rate_actual = 0.5;
  const Recording rec = calib_synth::make_recording(calib_synth::default_truth(), so, "lab.csv");
  for (SegmentSource src : {SegmentSource::kLabel, SegmentSource::kAuto}) {
    auto o = lsq();
    o.segments = src;
    CHECK_THROWS_WITH(calibrate({rec}, o), Contains("lab.csv: rot_x_ccw segment at t=") &&
                                               Contains("not within 5 % of the rate reference +1 rad/s") &&
                                               Contains("--rate-ref"));
    o.rate_ref_rad_s = 0.5;
    CHECK_NOTHROW(calibrate({rec}, o));
  }
}

TEST_CASE("no segments at all, wrong labels and wrong units are refused", "[calib]") {
  calib_synth::Options so;
  Recording rec = calib_synth::make_recording(calib_synth::default_truth(), so, "lab.csv");
  Recording flat = rec;
  for (auto& v : flat.text["label"]) v.clear();
  CHECK_THROWS_WITH(calibrate({flat}, lsq()), Contains("lab.csv: no static or constant-rate segments found"));
  Recording swapped = rec;
  for (auto& v : swapped.text["label"])
    if (v == "x_up") v = "x_down";
  CHECK_THROWS_WITH(calibrate({swapped}, lsq()),
                    Contains("lab.csv: x_down segment at t=") && Contains("wrong label or units"));
  Recording in_g = rec;
  for (const char* c : {"ax", "ay", "az"})
    for (auto& v : in_g.numeric[c]) v /= 9.81;
  CHECK_THROWS_WITH(calibrate({in_g}, lsq()), Contains("wrong label or units"));
}
