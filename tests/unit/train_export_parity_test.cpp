// The trainer's forward pass and the exported model agree: a network built by the trainer (LSTM ->
// dense, dense -> LSTM -> dense; residual and replace; a full calibration with g-sensitivity) is
// exported with to_model() and run sample by sample by the host's reference forward pass
// (host/src/reference/forward_pass.hpp, the runtime's per-sample path in double) over 1000 steps from a
// reset. Parameters are rounded to float first (the model stores float), so both sides compute with the same
// numbers and must agree to ~1e-12 (relative 1e-9 asserted).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <memory>

#include "reference/forward_pass.hpp"
#include "sim/simulate.hpp"
#include "train/model_export.hpp"
#include "train/trainer.hpp"

using namespace imucal;
using namespace imucal::host;
using namespace imucal::host::train;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

double f32(double v) { return static_cast<double>(static_cast<float>(v)); }

void check_parity(std::vector<LayerSpec> layers, NnMode mode, std::uint64_t seed) {
  sim::ScenarioOptions o;
  o.duration_scale = 0.03;
  Recording rec = sim::simulate(sim::xsens_mti_g710(), "dynamic", seed, o);
  TrainConfig cfg;
  cfg.inputs = {"gx", "gy", "gz", "ax", "ay", "az", "temp"};
  cfg.outputs = {"gx", "gy", "gz"};
  cfg.target_columns = {"true_gx", "true_gy", "true_gz"};
  cfg.mode = mode;
  TrainResult r;
  r.net = Network(layers);
  sim::GaussianRng rng(seed, 9);
  r.net.initialise(rng);
  for (Eigen::Index p = 0; p < r.net.params.size(); ++p)
    r.net.params(p) = f32(r.net.params(p) + 0.2 * rng.normal());
  Calibration& cal = r.calibration;
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      cal.gyro.matrix(i, k) = f32((i == k ? 1.0 : 0.0) + 0.01 * rng.normal());
      cal.accel.matrix(i, k) = f32((i == k ? 1.0 : 0.0) + 0.01 * rng.normal());
      cal.g_sensitivity(i, k) = f32(1e-4 * rng.normal());
    }
    cal.gyro.bias(i) = f32(0.003 * rng.normal());
    cal.accel.bias(i) = f32(0.05 * rng.normal());
  }
  cal.has_g_sensitivity = true;
  r.norm.in_mean = VectorXd(7);
  r.norm.in_std = VectorXd(7);
  r.norm.out_mean = VectorXd(3);
  r.norm.out_std = VectorXd(3);
  for (int i = 0; i < 7; ++i) {
    r.norm.in_mean(i) = f32(0.1 * rng.normal());
    r.norm.in_std(i) = f32(1.0 + 0.5 * rng.uniform_open());
  }
  for (int i = 0; i < 3; ++i) {
    r.norm.out_mean(i) = f32(0.01 * rng.normal());
    r.norm.out_std(i) = f32(0.05 * (1.0 + rng.uniform_open()));
  }
  r.sensor_id = "parity";
  r.rate_hz = 200.0;
  const auto model = std::make_unique<Model>(to_model(r, cfg));
  ForwardPass fp(*model);
  fp.reset();

  // Trainer side: one window of T samples.
  const Series s = build_series(rec, cal, cfg);
  const int T = 1000;
  REQUIRE(s.x.cols() >= T);
  const std::vector<Window> w{{0, 0, T}};
  const Batch b = make_batch({s}, w, 0, 1, T, r.norm, cfg);
  const MatrixXd y = r.net.forward(b.x, T, 1);
  double worst = 0.0;
  for (int t = 0; t < T; ++t) {
    Sample7 in{};
    for (int a = 0; a < 3; ++a) {
      in.gyro[a] = rec.col(std::string("g") + "xyz"[a])[static_cast<std::size_t>(t)];
      in.accel[a] = rec.col(std::string("a") + "xyz"[a])[static_cast<std::size_t>(t)];
    }
    in.temp = rec.col("temp")[static_cast<std::size_t>(t)];
    double g[3], acc[3];
    fp.correct(in, g, acc);
    for (int k = 0; k < 3; ++k) {
      double mine = r.norm.out_mean(k) + r.norm.out_std(k) * y(k, t);
      if (mode == NnMode::kResidual) mine += b.base(k, t);
      worst = std::max(worst, std::abs(mine - g[k]) / std::max(std::abs(g[k]), 1e-3));
    }
  }
  std::printf("trainer vs exported model (%zu layers, %s): max rel diff %.2e over %d steps\n", layers.size(),
              mode == NnMode::kResidual ? "residual" : "replace", worst, T);
  CHECK(worst < 1e-9);
}

}  // namespace

TEST_CASE("trainer forward == exported model's reference forward: LSTM -> dense, residual",
          "[train][parity]") {
  check_parity(
      {{LayerType::kLstm, 7, 12, Activation::kNone, 0.0}, {LayerType::kDense, 12, 3, Activation::kNone, 0.0}},
      NnMode::kResidual, 1);
}

TEST_CASE("trainer forward == exported model's reference forward: dense -> LSTM -> dense, replace",
          "[train][parity]") {
  check_parity({{LayerType::kDense, 7, 8, Activation::kTanh, 0.0},
                {LayerType::kLstm, 8, 6, Activation::kNone, 0.0},
                {LayerType::kDense, 6, 5, Activation::kRelu, 0.0},
                {LayerType::kDense, 5, 3, Activation::kSigmoid, 0.0}},
               NnMode::kReplace, 2);
}
