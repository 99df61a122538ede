// Segments (calib/segments.hpp): labels parse, automatic detection finds the same holds as the
// label column (inside them, trimmed by about one window at each edge) on noise-free and noisy
// data, with a noise threshold learnt from the data.
#include <catch2/catch.hpp>

#include "calib/calibrate.hpp"
#include "calib/segments.hpp"
#include "calib_synth.hpp"
#include "io/errors.hpp"

using namespace imucal::host;
using namespace imucal::host::calib;

namespace {

void check_auto_matches_labels(const Recording& rec) {
  DetectOptions opt;
  opt.gravity = imucal::host::normal_gravity(90.0);
  DetectReport rep;
  const auto lab = segments_from_labels(rec, 0);
  const auto det = detect_segments(rec, 0, opt, &rep);
  REQUIRE(lab.size() == det.size());
  const std::size_t w = rep.window_samples;
  CHECK(w == 100);
  for (std::size_t i = 0; i < lab.size(); ++i) {
    INFO("segment " << i << " " << lab[i].label.name());
    CHECK(det[i].label == lab[i].label);
    CHECK(det[i].begin >= lab[i].begin);
    CHECK(det[i].begin <= lab[i].begin + 2 * w);
    CHECK(det[i].end <= lab[i].end);
    CHECK(det[i].end + 2 * w >= lab[i].end);
  }
}

}  // namespace

TEST_CASE("labels parse both ways", "[segments]") {
  for (const auto& l : all_static_labels()) CHECK(parse_label(l.name()) == l);
  for (const auto& l : all_rate_labels()) CHECK(parse_label(l.name()) == l);
  CHECK(parse_label("x_up")->motion == Motion::kStatic);
  CHECK(parse_label("rot_y_cw")->sign == -1);
  CHECK(parse_label("rot_y_ccw")->axis == 1);
  CHECK_FALSE(parse_label("w_up"));
  CHECK_FALSE(parse_label(""));
}

TEST_CASE("auto detection agrees with the labels (noise-free)", "[segments]") {
  calib_synth::Options so;
  check_auto_matches_labels(calib_synth::make_recording(calib_synth::default_truth(), so));
}

TEST_CASE("auto detection agrees with the labels (noisy), threshold learnt from the noise", "[segments]") {
  calib_synth::Options so;
  so.gyro_noise = 2.9e-3;
  so.accel_noise = 5.9e-3;
  so.seed = 5;
  const Recording rec = calib_synth::make_recording(calib_synth::default_truth(), so);
  check_auto_matches_labels(rec);
  DetectOptions opt;
  DetectReport rep;
  detect_segments(rec, 0, opt, &rep);
  // The floor is the window std of the noise, not a constant.
  CHECK(rep.gyro_noise_floor == Approx(2.9e-3).epsilon(0.2));
  CHECK(rep.accel_noise_floor == Approx(5.9e-3).epsilon(0.2));
  so.gyro_noise *= 10;
  so.accel_noise *= 10;
  const Recording loud = calib_synth::make_recording(calib_synth::default_truth(), so);
  detect_segments(loud, 0, opt, &rep);
  CHECK(rep.gyro_noise_floor == Approx(2.9e-2).epsilon(0.2));
  check_auto_matches_labels(loud);
}

TEST_CASE("--segments auto ignores labels; default uses them; label needs the column", "[segments]") {
  calib_synth::Options so;
  Recording rec = calib_synth::make_recording(calib_synth::default_truth(), so);
  std::string used;
  DetectOptions opt;
  find_segments(rec, 0, SegmentSource::kDefault, opt, &used);
  CHECK(used == "label");
  find_segments(rec, 0, SegmentSource::kAuto, opt, &used);
  CHECK(used == "auto");
  rec.text.clear();
  find_segments(rec, 0, SegmentSource::kDefault, opt, &used);
  CHECK(used == "auto");
  CHECK_THROWS_WITH(find_segments(rec, 0, SegmentSource::kLabel, opt),
                    Catch::Contains("synthetic.csv") && Catch::Contains("no 'label' column"));
}

TEST_CASE("repeated labels are pooled; unknown labels are errors with file and line", "[segments]") {
  calib_synth::Options so;
  so.poses = {"x_up", "x_down", "x_up", "y_up", "y_down", "z_up", "z_down"};
  Recording rec = calib_synth::make_recording(calib_synth::default_truth(), so);
  const auto segs = segments_from_labels(rec, 0);
  CHECK(segs.size() == 7);
  Site site;
  site.gravity = so.gravity;
  site.latitude_deg = 90.0;
  site.earth_rate_vertical = imucal::host::earth_rate_vertical(90.0);
  const auto poses = make_poses(segs, site, 1.0);
  REQUIRE(poses.size() == 6);
  CHECK(poses[0].segments == 2);
  CHECK(poses[0].samples == 4000);
  rec.text["label"][700] = "sideways";
  CHECK_THROWS_WITH(segments_from_labels(rec, 0),
                    Catch::Contains("synthetic.csv:702: unknown label 'sideways'"));
}

TEST_CASE("auto detection and labels give the same calibration (noisy)", "[segments]") {
  calib_synth::Options so;
  so.gyro_noise = 2.9e-3;
  so.accel_noise = 5.9e-3;
  const Recording rec = calib_synth::make_recording(calib_synth::default_truth(), so);
  CalibrateOptions o;
  o.latitude_deg = 90.0;
  o.segments = SegmentSource::kLabel;
  const auto a = calibrate_detailed({rec}, o);
  o.segments = SegmentSource::kAuto;
  const auto b = calibrate_detailed({rec}, o);
  for (int i = 0; i < 3; ++i) {
    // Auto uses ~90 % of the labelled samples: the two agree well within their sigma.
    CHECK(std::abs(a.gyro.bias(i) - b.gyro.bias(i)) < 2 * a.gyro.bias_sigma(i));
    CHECK(std::abs(a.accel.bias(i) - b.accel.bias(i)) < 2 * a.accel.bias_sigma(i));
    for (int j = 0; j < 3; ++j) {
      CHECK(std::abs(a.gyro.matrix(i, j) - b.gyro.matrix(i, j)) < 2 * a.gyro.matrix_sigma(i, j));
      CHECK(std::abs(a.accel.matrix(i, j) - b.accel.matrix(i, j)) < 2 * a.accel.matrix_sigma(i, j));
    }
  }
  CHECK(b.calibration.quality["segment_detection"][0]["source"] == "auto");
  CHECK(a.calibration.quality["segment_detection"][0]["source"] == "label");
}
