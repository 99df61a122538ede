// Classical calibration round trips (thesis Eq. 3.1-3.3 six-position / rate test, Eq. 3.6-3.10
// least squares): synthetic recordings with known M, b and the Earth's rate are fitted back,
// noise-free to 1e-9, noisy within 3 sigma of the reported white-noise uncertainty.
#include <catch2/catch.hpp>

#include <cmath>

#include "calib/calibrate.hpp"
#include "calib_synth.hpp"
#include "model/earth.hpp"

using namespace imucal::host;
using namespace imucal::host::calib;

namespace {

CalibrateOptions options(Method m, double latitude) {
  CalibrateOptions o;
  o.method = m;
  o.latitude_deg = latitude;
  return o;
}

// Largest |estimate - truth| over the entries the method estimates.
double worst(const SensorEstimate& e, const Eigen::Matrix3d& m, const Eigen::Vector3d& b, bool off_diagonal) {
  double w = (e.bias - b).cwiseAbs().maxCoeff();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i != j && !off_diagonal) continue;
      w = std::max(w, std::abs(e.matrix(i, j) - m(i, j)));
    }
  }
  return w;
}

// Largest |estimate - truth| / sigma over the estimated entries.
double worst_sigma(const SensorEstimate& e, const Eigen::Matrix3d& m, const Eigen::Vector3d& b,
                   bool off_diagonal) {
  double w = 0.0;
  for (int i = 0; i < 3; ++i) {
    REQUIRE(e.bias_sigma(i) > 0.0);
    w = std::max(w, std::abs(e.bias(i) - b(i)) / e.bias_sigma(i));
    for (int j = 0; j < 3; ++j) {
      if (i != j && !off_diagonal) continue;
      REQUIRE(e.matrix_sigma(i, j) > 0.0);
      w = std::max(w, std::abs(e.matrix(i, j) - m(i, j)) / e.matrix_sigma(i, j));
    }
  }
  return w;
}

}  // namespace

TEST_CASE("noise-free: every method recovers what it estimates to 1e-9", "[calib]") {
  const auto truth = calib_synth::default_truth();
  calib_synth::Options so;  // pole: Earth rate all vertical, modelled exactly
  const std::vector<Recording> recs{calib_synth::make_recording(truth, so)};
  for (SegmentSource src : {SegmentSource::kLabel, SegmentSource::kAuto}) {
    INFO("segments " << (src == SegmentSource::kLabel ? "label" : "auto"));
    auto o = options(Method::kLsq, 90.0);
    o.segments = src;
    const auto lsq = calibrate_detailed(recs, o);
    CHECK(worst(lsq.gyro, truth.gyro_m, truth.gyro_b, true) < 1e-9);
    CHECK(worst(lsq.accel, truth.accel_m, truth.accel_b, true) < 1e-9);
    CHECK(lsq.gyro_quality.residual_rms.maxCoeff() < 1e-9);
    CHECK(lsq.accel_quality.residual_rms.maxCoeff() < 1e-9);

    o.method = Method::kRateTest;
    const auto rt = calibrate_detailed(recs, o);
    CHECK(worst(rt.gyro, truth.gyro_m, truth.gyro_b, true) < 1e-9);
    CHECK(worst(rt.accel, truth.accel_m, truth.accel_b, true) < 1e-9);

    o.method = Method::kSixPosition;
    const auto sp = calibrate_detailed(recs, o);
    CHECK(worst(sp.gyro, truth.gyro_m, truth.gyro_b, false) < 1e-9);
    CHECK(worst(sp.accel, truth.accel_m, truth.accel_b, false) < 1e-9);
    CHECK(sp.gyro.matrix(0, 1) == 0.0);
    CHECK(sp.accel.matrix(2, 0) == 0.0);
  }
}

TEST_CASE("noisy: errors within 3 sigma of the reported uncertainty", "[calib]") {
  const auto truth = calib_synth::default_truth();
  calib_synth::Options so;
  so.latitude_deg = 48.0;  // horizontal Earth rate present, unmodelled: far below the noise
  so.gravity = normal_gravity(48.0);
  so.gyro_noise = 2.9e-3;   // 1 deg/sqrt(h) at 100 Hz, rad/s
  so.accel_noise = 5.9e-3;  // 60 ug/sqrt(Hz) at 100 Hz, m/s^2
  so.seed = 11;
  const std::vector<Recording> recs{calib_synth::make_recording(truth, so)};
  for (SegmentSource src : {SegmentSource::kLabel, SegmentSource::kAuto}) {
    INFO("segments " << (src == SegmentSource::kLabel ? "label" : "auto"));
    auto o = options(Method::kLsq, 48.0);
    o.segments = src;
    const auto lsq = calibrate_detailed(recs, o);
    CHECK(worst_sigma(lsq.gyro, truth.gyro_m, truth.gyro_b, true) < 3.0);
    CHECK(worst_sigma(lsq.accel, truth.accel_m, truth.accel_b, true) < 3.0);
    // The uncertainty is the white-noise one: sigma_b ~ noise / sqrt(samples).
    CHECK(lsq.accel.bias_sigma(0) < 1e-3);
    CHECK(lsq.accel.bias_sigma(0) > 1e-5);
    o.method = Method::kRateTest;
    const auto rt = calibrate_detailed(recs, o);
    CHECK(worst_sigma(rt.gyro, truth.gyro_m, truth.gyro_b, true) < 3.0);
    CHECK(worst_sigma(rt.accel, truth.accel_m, truth.accel_b, true) < 3.0);
    o.method = Method::kSixPosition;
    const auto sp = calibrate_detailed(recs, o);
    CHECK(worst_sigma(sp.gyro, truth.gyro_m, truth.gyro_b, false) < 3.0);
    CHECK(worst_sigma(sp.accel, truth.accel_m, truth.accel_b, false) < 3.0);
  }
}

TEST_CASE("Earth rate: without a latitude the gyro is off by ~Omega sin(lat), with it exact", "[calib]") {
  const auto truth = calib_synth::default_truth();
  calib_synth::Options so;
  so.latitude_deg = 90.0;
  const double omega_v = earth_rate_vertical(90.0);
  const std::vector<Recording> recs{calib_synth::make_recording(truth, so)};
  auto with = options(Method::kLsq, 90.0);
  with.gravity_m_s2 = so.gravity;
  auto without = with;
  without.latitude_deg.reset();
  const auto a = calibrate_detailed(recs, with);
  const auto b = calibrate_detailed(recs, without);
  CHECK((a.gyro.bias - truth.gyro_b).cwiseAbs().maxCoeff() < 1e-9);
  const double err = (b.gyro.bias - truth.gyro_b).cwiseAbs().maxCoeff();
  CHECK(err > 0.1 * omega_v);
  CHECK(err < 1.5 * omega_v);
  CHECK(b.gyro_quality.residual_rms.maxCoeff() > 0.1 * omega_v);  // the misfit shows
  CHECK(b.calibration.quality["latitude_source"] == "none");
  CHECK(a.calibration.quality["latitude_source"] == "--latitude");
  // The six-position gyro bias needs no Earth model: up and down cancel its vertical component.
  with.method = without.method = Method::kSixPosition;
  CHECK((calibrate_detailed(recs, without).gyro.bias - truth.gyro_b).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("site: latitude and gravity from metadata, flags win, else standard", "[calib]") {
  const auto truth = calib_synth::default_truth();
  calib_synth::Options so;
  Recording rec = calib_synth::make_recording(truth, so);
  rec.metadata["latitude_deg"] = "90";
  const auto from_meta = calibrate_detailed({rec}, options(Method::kLsq, 90.0));
  CHECK(from_meta.site.latitude_source == "--latitude");
  CalibrateOptions o;
  const auto meta = calibrate_detailed({rec}, o);
  CHECK(meta.site.latitude_source == "metadata");
  CHECK(meta.site.gravity_source == "WGS84 normal gravity");
  CHECK(meta.site.gravity == Approx(normal_gravity(90.0)).epsilon(1e-12));
  CHECK((meta.gyro.bias - truth.gyro_b).cwiseAbs().maxCoeff() < 1e-9);
  rec.metadata["gravity_m_s2"] = "9.8321";
  CHECK(calibrate_detailed({rec}, o).site.gravity == 9.8321);
  // The recording's own gravity beats the WGS84 formula, even when --latitude is given.
  CHECK(calibrate_detailed({rec}, options(Method::kLsq, 90.0)).site.gravity_source == "metadata");
  o.gravity_m_s2 = 9.83;
  CHECK(calibrate_detailed({rec}, o).site.gravity_source == "--gravity");
  rec.metadata.clear();
  o.gravity_m_s2.reset();
  const auto none = calibrate_detailed({rec}, o);
  CHECK(none.site.gravity == kStandardGravity);
  CHECK(none.site.latitude_source == "none");
  CHECK(none.site.earth_rate_vertical == 0.0);
}

TEST_CASE("several files pool into one calibration; quality lists every segment", "[calib]") {
  const auto truth = calib_synth::default_truth();
  calib_synth::Options statics;
  statics.poses = {"x_up", "x_down", "y_up", "y_down", "z_up", "z_down"};
  calib_synth::Options rates;
  rates.poses = {"rot_x_ccw", "rot_x_cw", "rot_y_ccw", "rot_y_cw", "rot_z_ccw", "rot_z_cw", "z_up"};
  const std::vector<Recording> recs{calib_synth::make_recording(truth, statics, "static.csv"),
                                    calib_synth::make_recording(truth, rates, "rates.csv")};
  const auto r = calibrate_detailed(recs, options(Method::kLsq, 90.0));
  CHECK(worst(r.gyro, truth.gyro_m, truth.gyro_b, true) < 1e-9);
  CHECK(worst(r.accel, truth.accel_m, truth.accel_b, true) < 1e-9);
  const auto& q = r.calibration.quality;
  REQUIRE(q["segments"].size() == 13);
  CHECK(q["segments"][12]["file"] == "rates.csv");
  CHECK(q["segments"][12]["label"] == "z_up");
  CHECK(q["segments"][12]["samples"] == 2000);
  CHECK(q["poses"][4]["segments"] == 2);  // z_up from both files, merged
  CHECK(q["method"] == "lsq");
  CHECK(q["gyro"]["residual_rms_units"] == "rad/s");
  CHECK(q["accel"]["sigma"]["bias_units"] == "m/s2");
  CHECK(q["gyro"]["condition_number"].get<double>() > 1.0);
}

TEST_CASE("six-position without rotations: gyro scale left at 0 with a note", "[calib]") {
  const auto truth = calib_synth::default_truth();
  calib_synth::Options so;
  so.poses = {"x_up", "x_down", "y_up", "y_down", "z_up", "z_down"};
  const auto r =
      calibrate_detailed({calib_synth::make_recording(truth, so)}, options(Method::kSixPosition, 90.0));
  CHECK(r.gyro.matrix == Eigen::Matrix3d::Identity());
  CHECK((r.gyro.bias - truth.gyro_b).cwiseAbs().maxCoeff() < 1e-9);
  CHECK((r.accel.matrix.diagonal() - truth.accel_m.diagonal()).cwiseAbs().maxCoeff() < 1e-9);
  const std::string notes = r.calibration.quality["notes"].dump();
  CHECK(notes.find("no rot_x_ccw segment found") != std::string::npos);
}

TEST_CASE("calibrate() gives the CAL.json content", "[calib]") {
  const auto truth = calib_synth::default_truth();
  calib_synth::Options so;
  const Calibration cal = calibrate({calib_synth::make_recording(truth, so)}, options(Method::kLsq, 90.0));
  CHECK((cal.gyro.matrix - truth.gyro_m).cwiseAbs().maxCoeff() < 1e-9);
  CHECK(cal.gyro.units == "rad/s");
  CHECK(cal.accel.units == "m/s2");
  CHECK(cal.rate_hz == Approx(100.0));
  const auto j = calibration_to_json(cal);
  CHECK(j["quality"]["method"] == "lsq");
}

TEST_CASE("mid latitude, noise-free: the unmodelled horizontal Earth rate stays below 3e-7", "[calib]") {
  // Static poses leak M_ij * Omega cos(lat) (<= 3e-3 * 4.9e-5 rad/s); rate holds are cut to whole turns.
  const auto truth = calib_synth::default_truth();
  calib_synth::Options so;
  so.latitude_deg = 48.0;
  so.gravity = normal_gravity(48.0);
  const std::vector<Recording> recs{calib_synth::make_recording(truth, so)};
  for (Method m : {Method::kLsq, Method::kRateTest}) {
    const auto r = calibrate_detailed(recs, options(m, 48.0));
    CHECK(worst(r.gyro, truth.gyro_m, truth.gyro_b, true) < 3e-7);
    CHECK(worst(r.accel, truth.accel_m, truth.accel_b, true) < 1e-9);
  }
}
