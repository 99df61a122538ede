// The sigma terms added for issue #12 ("Uncertainty that means what it says") on small synthetic
// cases whose true variance is known exactly (no Monte Carlo):
//   1. walk_window_cov (random_walk_noise.hpp) against the exact covariance of window means of a
//      discrete random walk x_k = K sqrt(dt) sum_{j<k} w_j: K^2 dt sum_k sum_l min(k, l) / (n_1 n_2);
//   2. six-position: the accel bias and scale variance gain exactly the walk's
//      K^2 (G_uu + G_dd +- 2 G_ud) / (4 | (2g)^2), G from that discrete sum;
//   3. lsq: with every pose in one recording and equal weights the walk's bias variance of a
//      fit whose bias is the plain mean of the poses is K^2 mean_kl G_kl.
// (The multi-position common offset: multi_position_common_offset_test.cpp.)
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "calib/calibrate.hpp"
#include "calib/classical.hpp"
#include "calib/linear_fit.hpp"
#include "calib/random_walk_noise.hpp"

using namespace imucal::host;

namespace {

// Exact cov of the means of samples [i0, i1) and [j0, j1) of x_k = sqrt(dt) sum_{j<k} w_j (unit K).
double discrete_walk_cov(std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1, double dt) {
  double s = 0.0;
  for (std::size_t k = i0; k < i1; ++k)
    for (std::size_t l = j0; l < j1; ++l) s += double(std::min(k, l));
  return dt * s / (double(i1 - i0) * double(j1 - j0));
}

calib::Segment segment(calib::Motion motion, int axis, int sign, std::size_t file, std::size_t begin,
                       std::size_t end, double dt) {
  calib::Segment s;
  s.label = {motion, axis, sign};
  s.file = file;
  s.begin = begin;
  s.end = end;
  s.t_start = double(begin) * dt;
  s.t_end = double(end - 1) * dt;
  return s;
}

}  // namespace

TEST_CASE("walk window covariance matches the discrete random walk", "[sigma][random_walk]") {
  const double dt = 0.01;
  struct Case {
    std::size_t i0, i1, j0, j1;
  };
  for (const Case c : {Case{200, 500, 200, 500}, Case{0, 300, 0, 300}, Case{200, 500, 700, 800},
                       Case{700, 800, 200, 500}, Case{100, 600, 300, 900}}) {
    const double exact = discrete_walk_cov(c.i0, c.i1, c.j0, c.j1, dt);
    const double cont =
        calib::walk_window_cov(double(c.i0) * dt, double(c.i1) * dt, double(c.j0) * dt, double(c.j1) * dt);
    INFO("windows " << c.i0 << ".." << c.i1 << ", " << c.j0 << ".." << c.j1 << ": " << exact << " vs "
                    << cont);
    CHECK(cont == Approx(exact).epsilon(0.01));
  }
  CHECK(calib::walk_window_cov(2.0, 5.0, 2.0, 5.0) == Approx(2.0 + 3.0 / 3.0));
  CHECK(calib::walk_window_cov(2.0, 5.0, 7.0, 8.0) == Approx(3.5));
}

TEST_CASE("six-position and lsq sigmas gain the walk's exact variance", "[sigma][random_walk]") {
  const double dt = 0.01, g = 9.81, k = 3e-4;  // K, m/s^2/sqrt(s)
  const std::size_t n = 400, gap = 100;        // 4 s holds, 1 s apart
  std::vector<calib::Segment> segs;
  std::size_t t = 0;
  for (int a = 0; a < 3; ++a) {
    for (int sign : {1, -1}) {
      segs.push_back(segment(calib::Motion::kStatic, a, sign, 0, t, t + n, dt));
      t += n + gap;
    }
  }
  std::vector<calib::Pose> poses;
  for (const auto& s : segs) {
    calib::Pose p;
    p.label = s.label;
    p.samples = n;
    p.segments = 1;
    p.accel_truth(s.label.axis) = s.label.sign * g;
    p.accel_mean = p.accel_truth;
    p.accel_var = Eigen::Vector3d::Constant(1e-6);
    p.gyro_var = Eigen::Vector3d::Constant(1e-8);
    poses.push_back(p);
  }
  const auto plain = calib::six_position(poses, "synthetic");
  calib::add_random_walk(poses, segs, {0.0}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(k));
  const auto walk = calib::six_position(poses, "synthetic");
  for (int a = 0; a < 3; ++a) {
    const std::size_t u = std::size_t(2 * a), d = u + 1;
    const auto cov = [&](std::size_t p, std::size_t q) {
      return discrete_walk_cov(segs[p].begin, segs[p].end, segs[q].begin, segs[q].end, dt);
    };
    const double sum = k * k * (cov(u, u) + cov(d, d) + 2 * cov(u, d)) / 4.0;
    const double diff = k * k * (cov(u, u) + cov(d, d) - 2 * cov(u, d)) / (4.0 * g * g);
    const double bias_gain = std::pow(walk.accel.bias_sigma(a), 2) - std::pow(plain.accel.bias_sigma(a), 2);
    const double scale_gain =
        std::pow(walk.accel.matrix_sigma(a, a), 2) - std::pow(plain.accel.matrix_sigma(a, a), 2);
    CHECK(bias_gain == Approx(sum).epsilon(0.01));
    CHECK(scale_gain == Approx(diff).epsilon(0.01));
    CHECK(walk.gyro.bias_sigma(a) == plain.gyro.bias_sigma(a));  // no gyro K given
  }

  // lsq, one output row: 6 poses with x = +-g e_a (the row's bias is the mean of the 6 poses, its
  // slopes the up - down differences), equal weights: var(b) gains K^2 mean_kl G_kl.
  calib::SensorRows rows;
  for (std::size_t p = 0; p < poses.size(); ++p) {
    calib::FitRow r;
    r.x = poses[p].accel_truth;
    r.y = poses[p].accel_mean(0);
    r.var = 1e-6;
    r.n = double(n);
    r.pose = p;
    r.walk_kernel = poses[p].walk_kernel;
    r.walk2 = k * k;
    for (int i = 0; i < 3; ++i) rows[std::size_t(i)].push_back(r);
  }
  calib::SensorRows white = rows;
  for (auto& row : white)
    for (auto& r : row) r.walk2 = 0.0;
  const auto fw = calib::fit_rows(rows), f0 = calib::fit_rows(white);
  double mean_g = 0.0;
  for (std::size_t p = 0; p < segs.size(); ++p)
    for (std::size_t q = 0; q < segs.size(); ++q)
      mean_g += discrete_walk_cov(segs[p].begin, segs[p].end, segs[q].begin, segs[q].end, dt);
  mean_g /= double(segs.size() * segs.size());
  CHECK(std::pow(fw.bias_sigma(0), 2) - std::pow(f0.bias_sigma(0), 2) ==
        Approx(k * k * mean_g).epsilon(0.01));
}
