// The simulator's bench options (sim/scenarios.hpp ScenarioOptions: rate dither, slow tilts, a
// horizontal table axis), the resolution keys and the mpu6050-class preset (sim/imu_spec.hpp), on
// noise-free truth: what each option promises, checked sample by sample.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <string>

#include "io/errors.hpp"
#include "io/units.hpp"
#include "sim/simulate.hpp"
#include "sim_runs.hpp"

using namespace imucal::host;
using namespace imucal::host::sim;

using sim_test::labelled_runs;
using sim_test::options;

TEST_CASE("rate dither: two levels w (1 +- d), switching every half period, mean w", "[sim][bench]") {
  ScenarioOptions o = options(0.2);
  o.rate_dither = 0.01;
  o.rate_dither_hz = 4.0;
  const ImuSpec spec = xsens_mti_g710();
  const Recording rec = simulate(spec, "rate-test", 1, o);
  CHECK(rec.metadata.at("rate_dither") == "0.01");
  const double earth_v = spec.earth_rate_enu()(2);  // x up: the vertical Earth rate on true_gx
  int holds = 0;
  for (const auto& run : labelled_runs(rec)) {
    if (run.label.rfind("rot_", 0) != 0) continue;
    ++holds;
    const int axis = run.label[4] - 'x';
    const auto& w = rec.col(std::string("true_g") + "xyz"[axis]);
    const double sign = run.label.find("_ccw") != std::string::npos ? 1.0 : -1.0;
    const double up = axis == 0 ? earth_v : w[run.begin] - sign * 1.01;  // the Earth term of that pose
    std::set<long> levels;
    double sum = 0.0;
    const std::size_t period = 50;  // 200 Hz / 4 Hz
    const std::size_t whole = (run.end - run.begin) / period * period;
    for (std::size_t i = run.begin; i < run.begin + whole; ++i) {
      const double rel = (w[i] - up) * sign - 1.0;  // +-0.01
      const std::size_t phase = (i - run.begin) % period;
      CHECK(rel == Approx(phase < period / 2 ? 0.01 : -0.01).margin(1e-9));
      levels.insert(std::lround(rel * 1e4));
      sum += w[i] - up;
    }
    CHECK(levels.size() == 2);
    CHECK(sum / double(whole) == Approx(sign).margin(1e-12));
  }
  CHECK(holds == 15);
  CHECK_THROWS_AS(simulate(spec, "six-position", 1, o), InputError);
}

TEST_CASE("slow tilts: pose changes at the tilt rate, the poses exact", "[sim][bench]") {
  ScenarioOptions o = options(0.05);
  o.tilt_rate_deg_s = 3.0;
  const ImuSpec spec = xsens_mti_g710();
  const Recording six = simulate(spec, "six-position", 1, o);
  const Recording ref = simulate(spec, "six-position", 1, options(0.05));
  const auto& lab = six.text.at("label");
  double peak = 0.0;
  for (std::size_t i = 0; i < six.rows(); ++i) {
    if (!lab[i].empty()) continue;
    const Eigen::Vector3d w(six.col("true_gx")[i], six.col("true_gy")[i], six.col("true_gz")[i]);
    peak = std::max(peak, w.norm());
  }
  CHECK(peak == Approx(3.0 * kDegToRad).epsilon(0.02));  // + the Earth rate, the rate rounding
  // The holds are the default's poses, bit for bit in the specific force.
  const auto runs = labelled_runs(six), ref_runs = labelled_runs(ref);
  REQUIRE(runs.size() == ref_runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r) {
    CHECK(runs[r].label == ref_runs[r].label);
    for (const char* c : {"true_ax", "true_ay", "true_az"})
      CHECK(six.col(c)[runs[r].begin + 10] == Approx(ref.col(c)[ref_runs[r].begin + 10]).margin(1e-9));
  }
  CHECK(six.rows() > ref.rows() + 200 * 100);  // five 90 deg and one 180 deg tilt at 3 deg/s
}

TEST_CASE("horizontal table: the spin axis is horizontal, gravity turns about it", "[sim][bench]") {
  ScenarioOptions o = options(0.2);
  o.horizontal_table = true;
  const ImuSpec spec = xsens_mti_g710();
  const Recording rec = simulate(spec, "rate-test", 1, o);
  CHECK(rec.metadata.at("table_axis") == "horizontal");
  const double g = spec.gravity();
  for (const auto& run : labelled_runs(rec)) {
    INFO(run.label << " rows " << run.begin);
    if (run.label.rfind("rot_", 0) != 0) {
      // Rests are at the exact pose: gravity along one axis.
      const Eigen::Vector3d f(rec.col("true_ax")[run.begin], rec.col("true_ay")[run.begin],
                              rec.col("true_az")[run.begin]);
      CHECK(f.cwiseAbs().maxCoeff() == Approx(g).margin(1e-9));
      continue;
    }
    const int axis = run.label[4] - 'x';
    const auto& along = rec.col(std::string("true_a") + "xyz"[axis]);
    const auto& rate = rec.col(std::string("true_g") + "xyz"[axis]);
    for (std::size_t i = run.begin; i < run.end; i += 7) {
      CHECK(std::abs(along[i]) < 1e-9);
      const Eigen::Vector3d f(rec.col("true_ax")[i], rec.col("true_ay")[i], rec.col("true_az")[i]);
      CHECK(f.norm() == Approx(g).epsilon(1e-12));
      CHECK(rate[i] == Approx(rate[run.begin]).margin(1e-12));  // the Earth rate along the axis is constant
    }
    CHECK(std::abs(std::abs(rate[run.begin]) - 1.0) < spec.earth_rate_enu().norm());
  }
  CHECK_THROWS_AS(simulate(spec, "step-rates", 1, o), InputError);
}

TEST_CASE("resolution keys and the mpu6050-class preset", "[sim][bench]") {
  const ImuSpec mpu = imu_preset("mpu6050-class");
  CHECK(mpu.gyro.lsb() == Approx(kDegToRad / 131.0).epsilon(1e-15));
  CHECK(mpu.accel.lsb() == Approx(kStandardGravity / 16384.0).epsilon(1e-15));
  CHECK(mpu.gyro.range == Approx(250.0 * kDegToRad));
  CHECK(mpu.accel.range == Approx(2.0 * kStandardGravity));
  CHECK(mpu.gyro.white_density == Approx(0.005 * kDegToRad));
  CHECK(mpu.accel.white_density == Approx(400e-6 * kStandardGravity));
  CHECK(mpu.gyro.scale_factor.cwiseAbs().maxCoeff() == Approx(0.03));
  const nlohmann::json j = imu_spec_to_json(mpu);
  CHECK(j["gyro"]["resolution_deg_per_s"].get<double>() == Approx(1.0 / 131.0));
  CHECK(j["accel"]["resolution_ug"].get<double>() == Approx(1e6 / 16384.0));
  const ImuSpec back = imu_spec_from_json(j, "round trip");
  CHECK(back.gyro.lsb() == Approx(mpu.gyro.lsb()).epsilon(1e-11));
  // Unset, the key is not written (the default spec's JSON, and so its metadata, keep their bytes).
  CHECK_FALSE(imu_spec_to_json(xsens_mti_g710())["gyro"].contains("resolution_deg_per_s"));
  // The output sits on the grid of the resolution.
  ScenarioOptions o;
  o.duration_scale = 0.02;
  const Recording rec = simulate(mpu, "six-position", 3, o);
  for (std::size_t i = 0; i < rec.rows(); i += 13) {
    const double counts = rec.col("gx")[i] / mpu.gyro.lsb();
    CHECK(std::abs(counts - std::nearbyint(counts)) < 1e-6);
  }
}
