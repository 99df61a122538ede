// imucal align's maths (docs/align.md): the spline and the Kabsch rotation against known values; the
// clock fit on a simulated 2 min recording against its known offset and skew (the 30 min, 20-seed
// figures are bench/align_bench's), a disagreeing stretch found and masked, the frames rotated,
// the refusals (too little motion, an ambiguous peak), and the quaternion and angle references'
// attitude-derived truth against the analytic motion.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "align/clock_fit.hpp"
#include "align/cubic_spline.hpp"
#include "align/frame_rotation.hpp"
#include "align_sim_case.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"
#include "model/earth.hpp"

using namespace imucal::host;

namespace {

struct Dir {
  std::filesystem::path p;
  Dir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "imucal-align-XXXXXX").string();
    p = ::mkdtemp(tmpl.data());
  }
  ~Dir() { std::filesystem::remove_all(p); }
  std::string operator/(const std::string& n) const { return (p / n).string(); }
};

align::ReferenceSeries read_ref(const std::string& path) { return align::read_reference(path, {}); }

constexpr double kImuPeriod = 1.0 / 200.0;

}  // namespace

TEST_CASE("natural cubic spline interpolates a smooth signal on a jittered grid", "[align]") {
  std::mt19937_64 g(3);
  std::vector<double> x;
  for (int k = 0; k < 400; ++k)
    x.push_back(k * 0.01 + 0.002 * std::uniform_real_distribution<double>(0, 1)(g));
  auto f = [](double t) { return std::sin(2.0 * t) + 0.3 * std::cos(5.0 * t); };
  auto df = [](double t) { return 2.0 * std::cos(2.0 * t) - 1.5 * std::sin(5.0 * t); };
  std::vector<double> y;
  for (double t : x) y.push_back(f(t));
  const align::CubicSpline s(x, {y});
  std::size_t h = 0;
  for (double t = 0.5; t < 3.5; t += 0.0037) {
    h = s.interval(t, h);
    REQUIRE(s.value(0, t, h) == Approx(f(t)).margin(1e-8));
    REQUIRE(s.derivative(0, t, h) == Approx(df(t)).margin(1e-5));
  }
}

TEST_CASE("Kabsch recovers a known rotation from rate vectors", "[align]") {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(2.5, Eigen::Vector3d(0.3, -0.8, 0.5).normalized()).toRotationMatrix();
  std::vector<Eigen::Vector3d> v, w;
  std::mt19937_64 g(5);
  std::normal_distribution<double> n(0, 1);
  for (int i = 0; i < 200; ++i) {
    // One draw a statement (the order of a call's arguments is unspecified): z, y, x, the order
    // gcc gave the former emplace_back(n(g), n(g), n(g)), so every build draws the same vectors.
    const double z = n(g);
    const double y = n(g);
    const double x = n(g);
    v.emplace_back(x, y, z);
    w.push_back(R * v.back() + Eigen::Vector3d(0.1, -0.2, 0.05));
  }
  REQUIRE((align::kabsch_rotation(v, w) - R).norm() < 1e-12);
  REQUIRE(align::rotation_angle_deg(R) == Approx(2.5 / kDegToRad));
}

TEST_CASE("a simulated reference on its own clock: offset and skew recovered, truth written", "[align]") {
  Dir d;
  const align_sim::Case c = align_sim::make_case(3, 0.3, d.p.string(), true);
  const align::ReferenceSeries ref = read_ref(c.reference_path);
  const align::AlignResult r = align::align_recording(align_sim::without_truth(c.imu), ref, {});
  const align_sim::Errors e = align_sim::errors(r, c);
  INFO("offset " << c.clock.offset_s << " s, skew " << c.clock.skew * 1e6 << " ppm, errors "
                 << e.offset_s * 1e6 << " us, " << e.skew_ppm << " ppm, sigma " << e.offset_sigma_s * 1e6
                 << " us, " << e.skew_sigma_ppm << " ppm");
  CHECK(std::abs(e.offset_s) <= 0.05 * kImuPeriod);
  CHECK(std::abs(e.offset_mid_s) <= 0.05 * kImuPeriod);
  // A 132 s recording: the 1 ppm goal is for 30 min (align_bench); here 3 ppm and 4 sigma.
  CHECK(std::abs(e.skew_ppm) <= 3.0);
  CHECK(std::abs(e.skew_ppm) <= 4.0 * e.skew_sigma_ppm);
  CHECK(r.rows_masked == 0);
  // Truth: the simulator's where the reference covers the IMU, NaN before it starts.
  const Recording& out = r.recording;
  std::size_t used = 0;
  double worst_g = 0.0, worst_a = 0.0;
  for (std::size_t i = 0; i < out.rows(); ++i) {
    const bool u = out.text.at("align_state")[i] == "used";
    if (out.col("t")[i] < c.clock.start_trim - 0.1) REQUIRE(!u);
    if (!u) {
      REQUIRE(std::isnan(out.col("true_gx")[i]));
      continue;
    }
    ++used;
    for (int k = 0; k < 3; ++k) {
      worst_g = std::max(worst_g, std::abs(out.col(kTruthColumns[k])[i] - c.imu.col(kTruthColumns[k])[i]));
      worst_a =
          std::max(worst_a, std::abs(out.col(kTruthColumns[3 + k])[i] - c.imu.col(kTruthColumns[3 + k])[i]));
    }
  }
  CHECK(used > out.rows() * 8 / 10);
  CHECK(worst_g < 0.05);  // the reference's own noise (<= 0.01 rad/s, 1 sigma), interpolated
  CHECK(worst_a < 0.06);  // 0.01 m/s^2 noise
}

TEST_CASE("a stretch of motion the reference does not share is found and masked", "[align]") {
  Dir d;
  align_sim::Case c = align_sim::make_case(4, 0.3, d.p.string());
  Recording imu = align_sim::without_truth(c.imu);
  // 6 s of other motion on the IMU only, from 30 s on.
  const std::vector<double>& t = imu.col("t");
  for (std::size_t i = 0; i < imu.rows(); ++i) {
    if (t[i] >= 30.0 && t[i] < 36.0) imu.col("gx")[i] += 1.5 * std::sin(2.0 * kPi * 2.7 * t[i]);
  }
  const align::AlignResult r = align::align_recording(imu, read_ref(c.reference_path), {});
  const align_sim::Errors e = align_sim::errors(r, c);
  REQUIRE(r.fit.masked.size() == 1);
  CHECK(r.fit.masked[0].t_start <= 30.0 + 0.25);
  CHECK(r.fit.masked[0].t_start >= 30.0 - 0.25);
  CHECK(r.fit.masked[0].t_end >= 36.0 - 0.25);
  CHECK(r.fit.masked[0].t_end <= 36.0 + 0.25);
  CHECK(std::abs(e.offset_s) <= 0.05 * kImuPeriod);
}

TEST_CASE("a reference in another frame: refused with --frame same, rotated with fit", "[align]") {
  Dir d;
  align_sim::Case c = align_sim::make_case(5, 0.3, d.p.string());
  c.clock.frame = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                  Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  write_csv(c.reference_path, align::simulated_reference(c.imu, c.clock));
  const Recording imu = align_sim::without_truth(c.imu);
  const align::ReferenceSeries ref = read_ref(c.reference_path);
  REQUIRE_THROWS_WITH(align::align_recording(imu, ref, {}), Catch::Contains("--frame fit"));
  align::AlignOptions o;
  o.frame = "fit";
  const align::AlignResult r = align::align_recording(imu, ref, o);
  CHECK(align::rotation_angle_deg(r.rotation * c.clock.frame) < 0.2);
  CHECK(std::abs(align_sim::errors(r, c).offset_s) <= 0.05 * kImuPeriod);
}

TEST_CASE("too little motion and an ambiguous peak are refused with the reason", "[align]") {
  Dir d;
  sim::ScenarioOptions so;
  so.duration_s = 60.0;
  const Recording still = sim::simulate(sim::xsens_mti_g710(), "static", 1, so);
  align::SimulatedClock k;
  k.offset_s = 3.0;
  k.noise = 0.003;
  write_csv(d / "still.csv", align::simulated_reference(still, k));
  REQUIRE_THROWS_WITH(align::align_recording(align_sim::without_truth(still), read_ref(d / "still.csv"), {}),
                      Catch::Contains("too little motion"));
  // A pure 0.5 Hz swing about z: the norm repeats every second, every peak alike.
  Recording imu;
  imu.source = "swing.csv";
  imu.column_order = {"t", "gx", "gy", "gz"};
  Recording ref = imu;
  ref.source = "swing_ref";
  for (int i = 0; i < 12000; ++i) {
    const double t = i / 200.0;
    imu.numeric["t"].push_back(t);
    imu.numeric["gx"].push_back(0.0);
    imu.numeric["gy"].push_back(0.0);
    imu.numeric["gz"].push_back(std::sin(kPi * t));
    imu.line.push_back(i + 2);
  }
  for (int i = 0; i < 6000; ++i) {
    const double tau = i / 100.0;
    ref.numeric["t"].push_back(tau + 2.37);
    ref.numeric["gx"].push_back(0.0);
    ref.numeric["gy"].push_back(0.0);
    ref.numeric["gz"].push_back(std::sin(kPi * tau));
    ref.line.push_back(i + 2);
  }
  write_csv(d / "swing_ref.csv", ref);
  REQUIRE_THROWS_WITH(align::align_recording(imu, read_ref(d / "swing_ref.csv"), {}),
                      Catch::Contains("ambiguous correlation"));
}

namespace {

// q_nb(t) = Rz(a(t)) Rx(b(t)) (a with a chirp, so that the rate norm does not repeat) and its body rate
// Rx(b)^T [0, 0, a'] + [b', 0, 0].
double qa(double t) {
  return 0.6 * std::sin(2 * kPi * (0.02 * t + 0.002 * t * t)) + 0.4 * std::sin(2 * kPi * 0.377 * t + 0.5) +
         0.25 * std::sin(2 * kPi * 0.719 * t + 2) + 0.8 * std::sin(2 * kPi * 0.213 * t) +
         0.3 * std::sin(2 * kPi * 1.137 * t) + 0.5 * std::sin(2 * kPi * 0.0517 * t);
}
double qda(double t) {
  return 0.6 * std::cos(2 * kPi * (0.02 * t + 0.002 * t * t)) * 2 * kPi * (0.02 + 0.004 * t) +
         0.4 * 2 * kPi * 0.377 * std::cos(2 * kPi * 0.377 * t + 0.5) +
         0.25 * 2 * kPi * 0.719 * std::cos(2 * kPi * 0.719 * t + 2) +
         0.8 * 2 * kPi * 0.213 * std::cos(2 * kPi * 0.213 * t) +
         0.3 * 2 * kPi * 1.137 * std::cos(2 * kPi * 1.137 * t) +
         0.5 * 2 * kPi * 0.0517 * std::cos(2 * kPi * 0.0517 * t);
}
double qb(double t) { return 0.5 * std::sin(2 * kPi * 0.45 * t + 1) + 0.2 * std::sin(2 * kPi * 1.7 * t); }
double qdb(double t) {
  return 0.5 * 2 * kPi * 0.45 * std::cos(2 * kPi * 0.45 * t + 1) +
         0.2 * 2 * kPi * 1.7 * std::cos(2 * kPi * 1.7 * t);
}
Eigen::Quaterniond q_of(double t) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(qa(t), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(qb(t), Eigen::Vector3d::UnitX()));
}
Eigen::Vector3d w_of(double t) {
  return Eigen::AngleAxisd(qb(t), Eigen::Vector3d::UnitX()).toRotationMatrix().transpose() *
             Eigen::Vector3d(0, 0, qda(t)) +
         Eigen::Vector3d(qdb(t), 0, 0);
}

}  // namespace

TEST_CASE("quaternion and angle references: attitude-derived gravity and Earth rate", "[align]") {
  Dir d;
  const double lat = 45.0, g = 9.8;
  const Eigen::Vector3d wie =
      kEarthRateRadPerS * Eigen::Vector3d(0, std::cos(lat * kDegToRad), std::sin(lat * kDegToRad));
  const double off = -4.2, skew = 80e-6;
  std::mt19937_64 gen(9);
  std::normal_distribution<double> noise(0.0, 0.003);
  for (const bool angle : {false, true}) {
    Recording imu;
    imu.source = "imu.csv";
    imu.column_order = {"t", "gx", "gy", "gz"};
    imu.metadata["gravity_m_s2"] = "9.8";
    std::vector<Eigen::Vector3d> tg, ta;
    for (int i = 0; i < 100 * 120; ++i) {
      const double t = i / 100.0;
      const Eigen::Quaterniond q =
          angle ? Eigen::Quaterniond(Eigen::AngleAxisd(qa(t), Eigen::Vector3d::UnitZ())) : q_of(t);
      const Eigen::Vector3d w = (angle ? Eigen::Vector3d(0, 0, qda(t)) : w_of(t)) + q.conjugate() * wie;
      tg.push_back(w);
      ta.push_back(q.conjugate() * Eigen::Vector3d(0, 0, g));
      imu.numeric["t"].push_back(t);
      for (int k = 0; k < 3; ++k) imu.numeric[kGyroColumns[k]].push_back(w(k) + noise(gen));
      imu.line.push_back(i + 2);
    }
    std::ofstream f(d / "ref.csv");
    f << (angle ? "t,angle\n" : "t,qw,qx,qy,qz\n");
    f.precision(17);
    for (int k = 0; k < 120 * 120; ++k) {
      const double tau = 3.0 + k / 120.0;
      const double t = (tau - off) / (1.0 + skew);
      if (t > 118.0) break;
      if (angle) {
        f << tau << "," << qa(t) << "\n";
      } else {
        const Eigen::Quaterniond q = q_of(t);
        f << tau << "," << q.w() << "," << q.x() << "," << q.y() << "," << q.z() << "\n";
      }
    }
    f.close();
    align::ReferenceOptions ro;
    ro.axis = "z";
    align::AlignOptions o;
    o.latitude_deg = lat;
    const align::AlignResult r = align::align_recording(imu, align::read_reference(d / "ref.csv", ro), o);
    INFO((angle ? "angle" : "quaternion")
         << " offset " << static_cast<double>(r.offset_s) << " skew " << r.skew_ppm);
    CHECK(std::abs(static_cast<double>(r.offset_s) - off) < 0.05 / 100.0);
    CHECK(std::abs(r.skew_ppm - skew * 1e6) < 5.0);
    double wg = 0, wa = 0, wh = 0;
    std::size_t used = 0, worst_at = 0;
    for (std::size_t i = 0; i < imu.rows(); ++i) {
      if (r.recording.text.at("align_state")[i] != "used") continue;
      ++used;
      for (int k = 0; k < 3; ++k) {
        const double e = std::abs(r.recording.col(kTruthColumns[k])[i] - tg[i](k));
        if (e > wg) worst_at = i;
        wg = std::max(wg, e);
        wa = std::max(wa, std::abs(r.recording.col(kTruthColumns[3 + k])[i] - ta[i](k)));
      }
      if (angle) wh = std::max(wh, std::abs(r.recording.col("true_heading")[i] - qa(i / 100.0)));
    }
    INFO("offset error " << (static_cast<double>(r.offset_s) - off) * 1e6 << " us, worst rate error at row "
                         << worst_at);
    CHECK(used > 10000);
    CHECK(wg < 2e-3);  // rad/s: the rate from 120 Hz quaternions / a 120 Hz angle
    CHECK(wa < 2e-3);  // m/s^2
    CHECK(wh < 1e-4);  // rad
  }
}
