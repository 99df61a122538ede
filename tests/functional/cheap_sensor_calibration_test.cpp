// The classical chain (six-position / rate-test / lsq, calib/calibrate.hpp) on the cheap-sensor and
// cheap-bench cases of issue #10, each simulated (sim/scenarios.hpp bench options, the
// mpu6050-class preset, the resolution keys) and checked against the simulator's truth.
//
// Tolerances: every estimate must be within 5 sigma of the truth, sigma the quadrature sum of
//   - the fit's own white-noise 1-sigma (CalibrationResult: within-pose variance / samples,
//     propagated through the estimator; docs/calibration.md),
//   - the flicker floor the white-noise sigma does not cover: B for a bias (the Gauss-Markov sum's
//     mean over holds of 10-60 s is 0.8-1.2 B, docs/imu-spec.md), B / K for the gyro scale and
//     misalignment ((ccw - cw) / 2K of a reversing pattern: a slow bias wander of B between the
//     reversals), B / g for the accel's;
// plus, per case, the deterministic error its defect leaves (stated at the case): quantisation
// bias of a mean, a dither's partial period, the unmodelled Earth rate along a horizontal axis.
// Short holds (duration_scale 0.2) keep each case well under a second of simulation.
#include <catch2/catch.hpp>

#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "calib/calibrate.hpp"
#include "cli_run.hpp"
#include "io/errors.hpp"
#include "io/readers/read_recording.hpp"
#include "io/recording.hpp"
#include "io/units.hpp"
#include "sim/imu_spec.hpp"
#include "sim/simulate.hpp"

using namespace imucal::host;

namespace {

constexpr double kOmega = 7.292115e-5;  // rad/s

struct Extra {  // deterministic error allowances on top of the noise (see the header)
  double gyro_bias = 0.0, gyro_matrix = 0.0, accel_bias = 0.0, accel_matrix = 0.0;
};

// Every estimated entry of one sensor within 5 sigma (+ extra) of the truth.
void check_sensor(const char* name, const calib::SensorEstimate& est, const SensorCal& truth,
                  double flicker_bias, double flicker_matrix, double extra_bias, double extra_matrix,
                  bool off_diagonals) {
  for (int i = 0; i < 3; ++i) {
    const double tol = 5.0 * std::hypot(est.bias_sigma(i), flicker_bias) + extra_bias;
    INFO(name << " bias " << i << ": " << est.bias(i) << " vs " << truth.bias(i) << ", tolerance " << tol);
    CHECK(std::abs(est.bias(i) - truth.bias(i)) < tol);
    for (int j = 0; j < 3; ++j) {
      if (i != j && !off_diagonals) continue;
      const double tol_m = 5.0 * std::hypot(est.matrix_sigma(i, j), flicker_matrix) + extra_matrix;
      INFO(name << " M(" << i << "," << j << "): " << est.matrix(i, j) << " vs " << truth.matrix(i, j)
                << ", tolerance " << tol_m);
      CHECK(est.matrix_sigma(i, j) > 0.0);
      CHECK(std::abs(est.matrix(i, j) - truth.matrix(i, j)) < tol_m);
    }
  }
}

void check_result(const calib::CalibrationResult& res, const sim::ImuSpec& spec, double rate_ref,
                  const Extra& extra, bool off_diagonals = true) {
  const Calibration truth = spec.truth();
  const double g = spec.gravity();
  check_sensor("gyro", res.gyro, truth.gyro, spec.gyro.bias_instability,
               spec.gyro.bias_instability / rate_ref, extra.gyro_bias, extra.gyro_matrix, off_diagonals);
  check_sensor("accel", res.accel, truth.accel, spec.accel.bias_instability, spec.accel.bias_instability / g,
               extra.accel_bias, extra.accel_matrix, off_diagonals);
}

std::vector<Recording> six_and_rate(const sim::ImuSpec& spec, sim::ScenarioOptions six,
                                    sim::ScenarioOptions rate, std::uint64_t seed) {
  six.duration_scale = rate.duration_scale = 0.2;
  return {sim::simulate(spec, "six-position", seed, six), sim::simulate(spec, "rate-test", seed + 1, rate)};
}

calib::CalibrateOptions options(const sim::ImuSpec& spec, calib::Method m, calib::SegmentSource src) {
  calib::CalibrateOptions opt;
  opt.method = m;
  opt.segments = src;
  opt.latitude_deg = spec.site.latitude_deg;
  return opt;
}

// Automatic segments are each one labelled hold of the same label, and every labelled hold yields
// exactly one ("one hold is one hold"). A segment may reach a few samples into the neighbouring
// transition where the rig has not yet moved: there the true rate and specific force must still be
// those of the hold's edge (within 1e-3 rad/s, plus 1.1 % for a dither's two levels, and 1e-3 m/s^2),
// i.e. no transition is in a hold.
void check_auto_segments_are_the_holds(const std::vector<Recording>& recs,
                                       const calib::CalibrationResult& res) {
  std::size_t holds = 0;
  for (std::size_t f = 0; f < recs.size(); ++f) {
    const auto& lab = recs[f].text.at("label");
    for (std::size_t i = 0; i < lab.size(); ++i)
      if (!lab[i].empty() && (i == 0 || lab[i - 1] != lab[i])) ++holds;
  }
  CHECK(res.segments.size() == holds);
  for (const auto& s : res.segments) {
    const Recording& rec = recs[s.file];
    const auto& lab = rec.text.at("label");
    INFO(s.source << " " << s.label.name() << " rows " << s.begin << ".." << s.end);
    std::size_t first = s.begin, last = s.end - 1;  // the labelled part
    while (first < s.end && lab[first] != s.label.name()) ++first;
    while (last > first && lab[last] != s.label.name()) --last;
    REQUIRE(first < s.end);
    for (std::size_t i = first; i <= last; ++i) REQUIRE(lab[i] == s.label.name());
    for (std::size_t i = s.begin; i < s.end; ++i) {
      if (i >= first && i <= last) continue;
      const std::size_t edge = i < first ? first : last;
      for (const char* c : {"true_gx", "true_gy", "true_gz"})
        REQUIRE(std::abs(rec.col(c)[i] - rec.col(c)[edge]) < 1e-3 + 0.011 * std::abs(rec.col(c)[edge]));
      if (s.horizontal_axis) continue;  // there gravity turns in the hold itself
      for (const char* c : {"true_ax", "true_ay", "true_az"})
        REQUIRE(std::abs(rec.col(c)[i] - rec.col(c)[edge]) < 1e-3);
    }
  }
}

// Quantisation bias of the mean of round(x / q) q for x = mu + Gaussian noise sigma: the first
// Fourier term of the rounding error, at most (q / pi) exp(-2 pi^2 sigma^2 / q^2).
double quantisation_bias(double q, double sigma) {
  return q / kPi * std::exp(-2.0 * kPi * kPi * sigma * sigma / (q * q));
}

}  // namespace

TEST_CASE("case 1: readings quantised to a few LSB (a channel on two or three values per hold)", "[cheap]") {
  // 0.5 deg/s and 1500 ug steps against per-sample noise of 0.47 and 0.57 steps: a static channel
  // sits on its nearest level and one neighbour; the labelled holds' MAD is 0.
  const sim::ImuSpec spec = sim::imu_spec_from_json(
      nlohmann::json::parse(R"({"gyro": {"resolution_deg_per_s": 0.5}, "accel": {"resolution_ug": 1500}})"),
      "case1");
  const auto recs = six_and_rate(spec, {}, {}, 11);
  const double qg = spec.gyro.lsb(), qa = spec.accel.lsb();
  const double sg = spec.gyro.white_density * std::sqrt(spec.rate_hz);
  const double sa = spec.accel.white_density * std::sqrt(spec.rate_hz);
  REQUIRE(sg / qg == Approx(0.47).epsilon(0.05));
  // Each pose mean may be off by the quantisation bias; a bias (mean of two) and a slope (difference
  // over 2K or 2g) by at most that much, resp. that / K or / g.
  Extra extra;
  extra.gyro_bias = quantisation_bias(qg, sg);
  extra.gyro_matrix = quantisation_bias(qg, sg) / 1.0;
  extra.accel_bias = quantisation_bias(qa, sa);
  extra.accel_matrix = quantisation_bias(qa, sa) / spec.gravity();
  for (auto src : {calib::SegmentSource::kLabel, calib::SegmentSource::kAuto}) {
    INFO("segments " << (src == calib::SegmentSource::kLabel ? "label" : "auto"));
    const auto res = calib::calibrate_detailed(recs, options(spec, calib::Method::kRateTest, src));
    check_result(res, spec, 1.0, extra);
    if (src == calib::SegmentSource::kAuto) check_auto_segments_are_the_holds(recs, res);
  }
}

TEST_CASE("case 2: a rate table whose servo dithers +-0.5 % at 4 Hz", "[cheap]") {
  // A low-noise gyro (0.3 deg/sqrt(h), MPU class) so that the dither (5e-3 rad/s) is larger than
  // the noise threshold of the detector: before, each hold fell apart into pieces.
  const sim::ImuSpec spec =
      sim::imu_spec_from_json(nlohmann::json::parse(R"({"gyro": {"arw_deg_per_sqrt_h": 0.3}})"), "case2");
  sim::ScenarioOptions rate;
  rate.rate_dither = 0.005;
  rate.rate_dither_hz = 4.0;
  const auto recs = six_and_rate(spec, {}, rate, 21);
  for (auto src : {calib::SegmentSource::kLabel, calib::SegmentSource::kAuto}) {
    const auto res = calib::calibrate_detailed(recs, options(spec, calib::Method::kRateTest, src));
    // A square wave of amplitude d K cut at an arbitrary phase leaves at most d K / (2 f) rad in a
    // segment, so a pooled pose mean is off by at most segments d K / (2 f T_total); the scale
    // (ccw - cw) / 2K by half the sum of the two. The worst axis bounds them all.
    double worst = 0.0;
    for (int a = 0; a < 3; ++a) {
      double bound = 0.0;
      for (int sign : {1, -1}) {
        double total_s = 0.0, count = 0.0;
        for (const auto& s : res.segments) {
          if (s.label == calib::SegmentLabel{calib::Motion::kRate, a, sign}) {
            total_s += double(s.samples()) / spec.rate_hz;
            count += 1.0;
          }
        }
        REQUIRE(total_s > 0.0);
        bound += count * rate.rate_dither / (2.0 * rate.rate_dither_hz) / total_s;
      }
      worst = std::max(worst, bound / 2.0);
    }
    Extra extra;
    extra.gyro_matrix = worst;
    INFO("dither bound on the gyro scale " << worst);
    check_result(res, spec, 1.0, extra);
    if (src == calib::SegmentSource::kAuto) check_auto_segments_are_the_holds(recs, res);
  }
}

TEST_CASE("case 3: slow tilts between the holds are transitions, not holds", "[cheap]") {
  // MPU-class accel noise (400 ug/sqrt(Hz)): its steady threshold (~0.2 m/s^2) passes a 3 deg/s
  // tilt's accel drift, so the tilt itself must be recognised (gravity turning in the window).
  const sim::ImuSpec spec =
      sim::imu_spec_from_json(nlohmann::json::parse(R"({"accel": {"vrw_ug_per_sqrt_hz": 400}})"), "case3");
  for (double tilt : {3.0, 8.0}) {
    INFO("tilt rate " << tilt << " deg/s");
    sim::ScenarioOptions o;
    o.tilt_rate_deg_s = tilt;
    const auto recs = six_and_rate(spec, o, o, 31);
    const auto res =
        calib::calibrate_detailed(recs, options(spec, calib::Method::kRateTest, calib::SegmentSource::kAuto));
    check_auto_segments_are_the_holds(recs, res);
    check_result(res, spec, 1.0, {});
  }
}

TEST_CASE("case 4: rate holds about a horizontal table axis", "[cheap]") {
  const sim::ImuSpec spec = sim::xsens_mti_g710();
  sim::ScenarioOptions rate;
  rate.horizontal_table = true;
  const auto recs = six_and_rate(spec, {}, rate, 41);
  for (auto src : {calib::SegmentSource::kLabel, calib::SegmentSource::kAuto}) {
    const auto res = calib::calibrate_detailed(recs, options(spec, calib::Method::kRateTest, src));
    std::size_t horizontal = 0;
    for (const auto& s : res.segments) horizontal += s.horizontal_axis ? 1 : 0;
    CHECK(horizontal == 15);  // every rate hold of the rate-test file
    // rate-test: gyro bias from the statics, scale and misalignment from (ccw - cw) / 2K, in which
    // the unknown Earth rate along the table axis cancels: the noise tolerance alone.
    check_result(res, spec, 1.0, {});
    if (src == calib::SegmentSource::kAuto) check_auto_segments_are_the_holds(recs, res);
  }
  // lsq: the Earth rate along the axis (<= Omega cos(lat)) is not modelled and can move the gyro
  // bias by up to that much; the accel does not use the horizontal holds.
  Extra extra;
  extra.gyro_bias = kOmega * std::cos(spec.site.latitude_deg * kPi / 180.0);
  const auto res =
      calib::calibrate_detailed(recs, options(spec, calib::Method::kLsq, calib::SegmentSource::kAuto));
  check_result(res, spec, 1.0, extra);
}

TEST_CASE("case 5: mpu6050-class part, gyro bias 20 deg/s and 3 % scale error", "[cheap]") {
  const sim::ImuSpec spec = sim::imu_preset("mpu6050-class");
  CHECK(spec.gyro.lsb() == Approx(kPi / 180.0 / 131.0));
  CHECK(spec.accel.lsb() == Approx(9.80665 / 16384.0));
  CHECK(spec.gyro.bias.cwiseAbs().maxCoeff() == Approx(20.0 * kPi / 180.0));
  const auto recs = six_and_rate(spec, {}, {}, 51);
  for (auto m : {calib::Method::kRateTest, calib::Method::kLsq, calib::Method::kSixPosition}) {
    for (auto src : {calib::SegmentSource::kLabel, calib::SegmentSource::kAuto}) {
      INFO(calib::method_name(m) << (src == calib::SegmentSource::kLabel ? " label" : " auto"));
      const auto res = calib::calibrate_detailed(recs, options(spec, m, src));
      check_result(res, spec, 1.0, {}, m != calib::Method::kSixPosition);
      if (src == calib::SegmentSource::kAuto) check_auto_segments_are_the_holds(recs, res);
    }
  }
}

TEST_CASE("case 5: a rate outside the tolerance names the segment, and the suggested flag works", "[cheap]") {
  // A gyro x scale error of 8 %: the bias-corrected rate is 1.08 rad/s, outside 5 %.
  const sim::ImuSpec spec = sim::imu_spec_from_json(
      nlohmann::json::parse(
          R"({"preset": "mpu6050-class", "gyro": {"scale_factor_ppm": [80000, -20000, 25000]}})"),
      "case5b");
  const auto recs = six_and_rate(spec, {}, {}, 53);
  calib::CalibrateOptions opt = options(spec, calib::Method::kRateTest, calib::SegmentSource::kLabel);
  std::string msg;
  try {
    calib::calibrate_detailed(recs, opt);
    FAIL("an 8 % rate error passed a 5 % tolerance");
  } catch (const InputError& e) {
    msg = e.what();
  }
  INFO(msg);
  CHECK(msg.find("rot_x_ccw segment at t=") != std::string::npos);
  CHECK(msg.find("turns at 1.08") != std::string::npos);
  CHECK(msg.find("minus the bias") != std::string::npos);
  CHECK(msg.find("--rate-ref") != std::string::npos);
  std::smatch m;
  REQUIRE(std::regex_search(msg, m, std::regex("--rate-tolerance ([0-9.]+)")));
  opt.rate_tolerance = std::stod(m[1]);
  CHECK(opt.rate_tolerance == Approx(0.1));
  const auto res = calib::calibrate_detailed(recs, opt);  // the workaround works
  check_result(res, spec, 1.0, {});
}

TEST_CASE("case 6: dropped samples and no t: the file is as specified, the chain copes", "[cheap]") {
  const sim::ImuSpec spec = sim::xsens_mti_g710();
  sim::ScenarioOptions six, rate;
  six.drop_fraction = 0.01;
  six.drop_gaps = {{10.0, 2.0}, {40.0, 0.5}};
  rate.drop_fraction = 0.01;
  rate.drop_gaps = {{30.0, 1.5}};
  const auto recs = six_and_rate(spec, six, rate, 61);
  sim::ScenarioOptions full_opt;
  full_opt.duration_scale = 0.2;
  const Recording full = sim::simulate(spec, "six-position", 61, full_opt);
  {
    // Read back what was written: counter first, integers, +1 per nominal sample, a jump per drop.
    const Recording back = [&] {
      const std::string path = std::string(IMUCAL_BUILD_DIR) + "/cheap_case6.csv";
      write_csv(path, recs[0]);
      return read_csv(path);
    }();
    REQUIRE(back.column_order.front() == "counter");
    const auto& counter = back.col("counter");  // a numeric column once read
    const auto& t = back.col("t");
    REQUIRE(counter.size() == t.size());
    long long prev = -1;
    std::size_t dropped = 0, in_gaps = 0;
    for (std::size_t i = 0; i < counter.size(); ++i) {
      const long long c = static_cast<long long>(counter[i]);
      REQUIRE(c > prev);
      CHECK(t[i] == full.col("t")[std::size_t(c)]);  // the kept samples are the full run's
      CHECK(back.col("gx")[i] == full.col("gx")[std::size_t(c)]);
      dropped += std::size_t(c - prev - 1);
      prev = c;
    }
    for (double tk : full.col("t")) in_gaps += (tk >= 10.0 && tk < 12.0) || (tk >= 40.0 && tk < 40.5);
    for (std::size_t i = 0; i < t.size(); ++i)
      CHECK_FALSE(((t[i] >= 10.0 && t[i] < 12.0) || (t[i] >= 40.0 && t[i] < 40.5)));
    const std::size_t nominal = full.rows();
    CHECK(prev <= static_cast<long long>(nominal) - 1);
    dropped += nominal - 1 - std::size_t(prev);
    CHECK(counter.size() + dropped == nominal);
    // 1 % of the samples outside the gaps (binomial sd sqrt(n p)), plus the gaps themselves.
    const double expect = 0.01 * double(nominal - in_gaps) + double(in_gaps);
    CHECK(std::abs(double(dropped) - expect) < 5.0 * std::sqrt(0.01 * double(nominal)) + 1.0);
  }
  {
    sim::ScenarioOptions no_t;
    no_t.duration_scale = 0.2;
    no_t.write_time = false;
    const Recording r = sim::simulate(spec, "rate-test", 62, no_t);
    CHECK_FALSE(r.has("t"));
    CHECK(r.metadata.at("rate_hz") == "200");
    const auto& counter = r.text.at("counter");
    for (std::size_t i = 0; i < counter.size(); i += 997) CHECK(counter[i] == std::to_string(i));
  }
  {
    // No t and dropped samples, through the one reader: t = counter / rate, the drops reported.
    sim::ScenarioOptions no_t = rate;
    no_t.duration_scale = 0.2;
    no_t.write_time = false;
    const Recording sim_rec = sim::simulate(spec, "rate-test", 63, no_t);
    const std::string path = std::string(IMUCAL_BUILD_DIR) + "/cheap_case6_no_t.csv";
    write_csv(path, sim_rec);
    readers::ReadOptions ro;
    ro.rate_hz = 200.0;
    const Recording back = readers::read_recording("csv", path, ro);
    REQUIRE(back.has("t"));
    const auto& counter = sim_rec.text.at("counter");
    std::size_t missing = 0;
    for (std::size_t i = 0; i < counter.size(); ++i) {
      const double c = std::stod(counter[i]);
      CHECK(back.col("t")[i] == Approx((c - std::stod(counter[0])) / 200.0).margin(1e-9));
      if (i > 0) missing += static_cast<std::size_t>(c - std::stod(counter[i - 1]) - 1.0);
    }
    CHECK(missing > 0);
    CHECK(back.metadata.at("dropped_samples") == std::to_string(missing));
  }
  // The chain on the recordings with drops (t present): labels and auto.
  for (auto src : {calib::SegmentSource::kLabel, calib::SegmentSource::kAuto}) {
    const auto res = calib::calibrate_detailed(recs, options(spec, calib::Method::kRateTest, src));
    check_result(res, spec, 1.0, {});
  }
}

TEST_CASE("the command line: bench flags, the counter column, the --rate-tolerance workaround",
          "[cheap][cli]") {
  const cli::TempDir tmp;
  // --no-time and --drop-gaps: counter first, no t, the gap's counters missing.
  REQUIRE(cli::run("simulate --scenario six-position --duration-scale 0.02 --no-time --drop-gaps 1:0.5 -o " +
                       tmp / "n.csv",
                   tmp)
              .status == 0);
  const std::string text = cli::slurp(tmp / "n.csv");
  CHECK(text.find("\ncounter,gx,gy,gz,ax,ay,az,temp,label,") != std::string::npos);
  CHECK(text.find("# rate_hz=200\n") != std::string::npos);
  CHECK(text.find("\n199,") != std::string::npos);
  CHECK(text.find("\n200,") == std::string::npos);  // t = 1.0 s .. 1.495 s dropped
  CHECK(text.find("\n299,") == std::string::npos);
  CHECK(text.find("\n300,") != std::string::npos);
  // A flag an option does not apply to is refused with the scenario named.
  const cli::Result bad =
      cli::run("simulate --scenario six-position --horizontal-table -o " + tmp / "x.csv", tmp);
  CHECK(bad.status == 1);
  CHECK(bad.err.find("--horizontal-table applies to the rate-test scenario only") != std::string::npos);
  // An 8 % gyro scale error: refused with a suggested --rate-tolerance, which then works.
  cli::write_text(tmp / "m8.json",
                  R"({"preset": "mpu6050-class", "gyro": {"scale_factor_ppm": [80000, -20000, 25000]}})");
  for (const char* sc : {"six-position", "rate-test"}) {
    REQUIRE(cli::run(std::string("simulate --scenario ") + sc + " --imu " + tmp / "m8.json" +
                         " --duration-scale 0.2 -o " + tmp / (std::string(sc) + ".csv"),
                     tmp)
                .status == 0);
  }
  const std::string cal = "calibrate --method rate-test -i " + tmp / "six-position.csv" + " -i " +
                          tmp / "rate-test.csv" + " -o " + tmp / "cal.json";
  const cli::Result refused = cli::run(cal, tmp);
  INFO(refused.err);
  CHECK(refused.status == 1);
  CHECK_FALSE(cli::exists(tmp / "cal.json"));
  std::smatch m;
  REQUIRE(std::regex_search(refused.err, m, std::regex("(--rate-tolerance [0-9.]+)")));
  const cli::Result ok = cli::run(cal + " " + m[1].str(), tmp);
  INFO(ok.err);
  CHECK(ok.status == 0);
  CHECK(cli::exists(tmp / "cal.json"));
}
