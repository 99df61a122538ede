// The Ferraris closed form (calib/ferraris.hpp) on noise-free synthetic sections: it recovers
// M_a, b_a, b_g, G and M_g exactly, names the missing section with the pose to add, and with a
// latitude removes the Earth's vertical rate whether a turn's axis points up or down.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "calib/ferraris.hpp"
#include "io/errors.hpp"
#include "model/earth.hpp"

using namespace imucal::host;
using namespace imucal::host::calib;

namespace {

struct Truth {
  Eigen::Matrix3d ma, mg, g;
  Eigen::Vector3d ba, bg;
};

Truth truth() {
  Truth t;
  t.ma << 1.01, 0.002, -0.003, 0.001, 0.99, 0.004, -0.002, 0.003, 1.02;
  t.mg << -0.98, 0.004, 0.002, -0.003, 1.015, 0.001, 0.002, -0.005, 0.995;
  t.g << 1e-4, -2e-4, 3e-4, 2e-4, 1e-4, -1e-4, -3e-4, 2e-4, 1e-4;
  t.ba << 0.1, -0.2, 0.3;
  t.bg << 0.01, -0.02, 0.005;
  return t;
}

// Static sections then rotations of `angle` about each axis at a constant rate, sampled at `rate`.
// omega_v: the Earth's vertical rate (no horizontal part): static a along +-g sees +-omega_v e_a;
// each turn, its axis up (u = +1) or down (u = -1), sees angle / T + u omega_v about it, f = u g e_a.
Recording make(const Truth& tr, double g, double angle, double rate, bool drop_y_a = false,
               double omega_v = 0.0, int u = 1) {
  Recording r;
  r.source = "synthetic.csv";
  for (const char* c : {"t", "gx", "gy", "gz", "ax", "ay", "az"}) {
    r.column_order.push_back(c);
    r.numeric[c];
  }
  r.column_order.push_back("label");
  auto& lab = r.text["label"];
  auto push = [&](const Eigen::Vector3d& w, const Eigen::Vector3d& f, const std::string& l) {
    const Eigen::Vector3d yg = tr.mg * w + tr.g * f + tr.bg, ya = tr.ma * f + tr.ba;
    r.numeric["t"].push_back(double(r.numeric["t"].size()) / rate);
    const char* gn[3] = {"gx", "gy", "gz"};
    const char* an[3] = {"ax", "ay", "az"};
    for (int i = 0; i < 3; ++i) {
      r.numeric[gn[i]].push_back(yg(i));
      r.numeric[an[i]].push_back(ya(i));
    }
    lab.push_back(l);
    r.line.push_back(r.line.size() + 2);
  };
  const char* names[6] = {"x_p", "x_a", "y_p", "y_a", "z_p", "z_a"};
  for (int k = 0; k < 6; ++k) {
    if (drop_y_a && k == 3) continue;
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
    f(k / 2) = k % 2 ? -g : g;
    w(k / 2) = k % 2 ? -omega_v : omega_v;
    for (int s = 0; s < 50; ++s) push(w, f, names[k]);
  }
  const char* rot[3] = {"x_rot", "y_rot", "z_rot"};
  for (int a = 0; a < 3; ++a) {
    // Rotating about axis a with a vertical: f stays g e_a, w = angle / T e_a.
    const int n = 400;
    Eigen::Vector3d w = Eigen::Vector3d::Zero(), f = Eigen::Vector3d::Zero();
    w(a) = angle / (double(n) / rate) + u * omega_v;
    f(a) = u * g;
    for (int s = 0; s < n; ++s) push(w, f, rot[a]);
  }
  r.metadata["accel_units"] = "m/s2";
  r.metadata["gyro_units"] = "rad/s";
  return r;
}

}  // namespace

TEST_CASE("ferraris recovers M_a, b_a, b_g, G and M_g exactly on noise-free sections", "[ferraris]") {
  const Truth tr = truth();
  const Recording rec = make(tr, 9.81, -2 * M_PI, 100.0);
  FerrarisOptions o;
  o.rate_hz = 100.0;
  const Calibration c = calibrate_ferraris(rec, sections_from_labels(rec), o);
  CHECK((c.accel.matrix - tr.ma).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((c.accel.bias - tr.ba).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((c.g_sensitivity - tr.g).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((c.gyro.matrix - tr.mg).cwiseAbs().maxCoeff() < 1e-12);
  // The static samples' mean includes G f, which cancels over the +-g pairs.
  CHECK((c.gyro.bias - tr.bg).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(c.has_g_sensitivity);
  CHECK(c.quality["method"] == "ferraris");
}

TEST_CASE("ferraris names the missing section and the pose to add", "[ferraris]") {
  const Recording rec = make(truth(), 9.81, -2 * M_PI, 100.0, true);
  CHECK_THROWS_WITH(calibrate_ferraris(rec, sections_from_labels(rec), {}),
                    Catch::Contains("synthetic.csv: ferraris: no y_a section: add a pose with -Y up"));
}

TEST_CASE("ferraris section list: our label names map to the peer's", "[ferraris]") {
  Recording rec = make(truth(), 9.81, -2 * M_PI, 100.0);
  for (auto& l : rec.text["label"]) {
    if (l == "x_p") l = "x_up";
    if (l == "z_rot") l = "rot_z_cw";
  }
  const Sections s = sections_from_labels(rec);
  CHECK(s.count("x_p") == 1);
  CHECK(s.count("z_rot") == 1);
  CHECK(s.at("x_p").first == 0);
  CHECK(s.at("x_p").second == 50);
}

TEST_CASE("ferraris' Earth-rate removal with each turn axis up and down", "[ferraris][earth]") {
  const Truth tr = truth();
  const double lat = 48.08, omega_v = earth_rate_vertical(lat);
  for (int u : {1, -1}) {
    INFO("turn axis " << (u > 0 ? "up" : "down"));
    const Recording rec = make(tr, 9.81, -2 * M_PI, 100.0, false, omega_v, u);
    FerrarisOptions o;
    o.rate_hz = 100.0;
    o.gravity = 9.81;
    o.latitude_deg = lat;
    const Calibration c = calibrate_ferraris(rec, sections_from_labels(rec), o);
    CHECK((c.gyro.matrix - tr.mg).cwiseAbs().maxCoeff() < 1e-9);   // a wrong u: 7e-5
    CHECK((c.g_sensitivity - tr.g).cwiseAbs().maxCoeff() < 1e-9);  // without the removal: Omega_v / g
    o.latitude_deg.reset();
    const Calibration peer = calibrate_ferraris(rec, sections_from_labels(rec), o);
    CHECK((peer.g_sensitivity - tr.g).diagonal().cwiseAbs().minCoeff() > 0.5 * omega_v / 9.81);
  }
}
