// Optimisers of the trainer: Adam on a convex quadratic (the exact minimiser is known) and
// Levenberg-Marquardt (trainlm) driving a small feed-forward regression to near-zero error.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "train/adam.hpp"
#include "train/levenberg_marquardt.hpp"
#include "train/loss.hpp"
#include "train/network.hpp"

using namespace imucal;
using namespace imucal::host::train;
using Eigen::MatrixXd;
using Eigen::VectorXd;

TEST_CASE("Adam converges on a convex quadratic to its known minimiser", "[train][optim]") {
  // f(w) = 1/2 (w - w*)^T A (w - w*), A SPD with condition 100.
  const int n = 5;
  MatrixXd A = MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) A(i, i) = std::pow(10.0, 2.0 * i / (n - 1));
  A(0, 1) = A(1, 0) = 0.3;
  VectorXd target(n);
  target << 1.0, -2.0, 0.5, 3.0, -1.5;
  VectorXd w = VectorXd::Zero(n);
  Adam adam(n, AdamOptions{});
  for (int k = 0; k < 20000; ++k) {
    VectorXd g = A * (w - target);
    adam.step(w, g, k < 10000 ? 0.01 : 0.001);
  }
  std::printf("adam quadratic: |w - w*| = %.2e after %ld steps\n", (w - target).norm(), adam.steps());
  CHECK((w - target).norm() < 1e-4);
}

TEST_CASE("Adam: L2 and gradient clipping change the step as documented", "[train][optim]") {
  VectorXd w = VectorXd::Constant(2, 1.0);
  VectorXd g(2);
  g << 300.0, 400.0;  // |g| = 500
  Adam adam(2, AdamOptions{0.9, 0.999, 1e-8, 0.0, 5.0});
  adam.step(w, g, 0.1);
  CHECK(g.norm() == Approx(5.0));
  // First Adam step moves every weight by lr * sign(g) (bias-corrected m / sqrt(v) = +-1).
  CHECK(w(0) == Approx(0.9).epsilon(1e-6));
  CHECK(w(1) == Approx(0.9).epsilon(1e-6));
}

TEST_CASE("Levenberg-Marquardt fits a small tanh network to near-zero error", "[train][optim]") {
  // Targets made by a teacher network of the same shape: the global minimum is 0.
  Network teacher(
      {{LayerType::kDense, 2, 6, Activation::kTanh, 0.0}, {LayerType::kDense, 6, 1, Activation::kNone, 0.0}});
  host::sim::GaussianRng rng(1, 1);
  teacher.initialise(rng);
  for (Eigen::Index p = 0; p < teacher.params.size(); ++p) teacher.params(p) += 0.5 * rng.normal();
  const int N = 200;
  MatrixXd x(2, N);
  for (Eigen::Index k = 0; k < x.size(); ++k) x.data()[k] = 2.0 * rng.uniform_open() - 1.0;
  const MatrixXd t = teacher.forward(x, 1, N);
  Network net(
      {{LayerType::kDense, 2, 6, Activation::kTanh, 0.0}, {LayerType::kDense, 6, 1, Activation::kNone, 0.0}});
  host::sim::GaussianRng rng2(2, 1);
  net.initialise(rng2);
  const VectorXd mask = VectorXd::Ones(N);
  LevenbergMarquardt lm(LmOptions{});
  const double sse0 = network_sse(net, x, t, mask);
  double sse = sse0;
  int epochs = 0;
  for (; epochs < 300 && sse > 1e-20 && !lm.stalled(); ++epochs) sse = lm.epoch(net, x, t, mask);
  std::printf("lm teacher regression: sse %.3e -> %.3e in %d epochs (mu %.1e)\n", sse0, sse, epochs, lm.mu());
  CHECK(sse < 1e-7 * sse0);  // rms error below 3e-4 of the initial
}

TEST_CASE("Levenberg-Marquardt respects the mask", "[train][optim]") {
  Network net({{LayerType::kDense, 1, 1, Activation::kNone, 0.0}});
  net.params << 0.0, 0.0;
  MatrixXd x(1, 4), t(1, 4);
  x << 0, 1, 2, 3;
  t << 1, 3, 5, 100;  // the last sample is an outlier, masked out: y = 2 x + 1
  VectorXd mask(4);
  mask << 1, 1, 1, 0;
  LevenbergMarquardt lm(LmOptions{});
  for (int k = 0; k < 50; ++k) lm.epoch(net, x, t, mask);
  CHECK(net.params(0) == Approx(2.0).epsilon(1e-6));
  CHECK(net.params(1) == Approx(1.0).epsilon(1e-6));
}

TEST_CASE("Levenberg-Marquardt on the strapdown angle target: Jacobian and near-zero error",
          "[train][optim]") {
  // A teacher net's rates, integrated per window, are the target headings; the student must
  // recover them through the integral (the Jacobian rows are trapezoid sums of rate rows).
  const std::vector<LayerSpec> shape{{LayerType::kDense, 2, 4, Activation::kTanh, 0.0},
                                     {LayerType::kDense, 4, 1, Activation::kNone, 0.0}};
  Network teacher(shape), net(shape);
  host::sim::GaussianRng rng(3, 1), rng2(4, 1);
  teacher.initialise(rng);
  net.initialise(rng2);
  const double out_mean = 0.1, out_std = 0.5;
  std::vector<Batch> batches;
  for (int q = 0; q < 3; ++q) {
    Batch b;
    b.T = 50;
    b.B = 2;
    const int n = b.T * b.B;
    b.x.resize(2, n);
    for (int k = 0; k < n; ++k) {
      b.x(0, k) = std::sin(0.1 * k + q);
      b.x(1, k) = std::cos(0.07 * k - q);
    }
    b.base = MatrixXd::Zero(1, n);
    b.dt = VectorXd::Constant(n, 0.01);
    b.mask = VectorXd::Ones(n);
    for (int k = 0; k < n; k += 7) b.mask(k) = 0.0;
    const VectorXd rate =
        (out_mean + out_std * teacher.forward(b.x, b.T, b.B).row(0).array()).matrix().transpose();
    VectorXd theta0 = VectorXd::Constant(n, 0.3 * q);
    b.theta = integrate_aligned(rate, b.dt, theta0, b.T, b.B);
    batches.push_back(b);
  }
  LevenbergMarquardt lm(LmOptions{});
  const double sse0 = angle_sse(net, batches, out_mean, out_std, false);
  double sse = sse0;
  int epochs = 0;
  for (; epochs < 200 && sse > 1e-24 && !lm.stalled(); ++epochs)
    sse = lm.angle_epoch(net, batches, out_mean, out_std, false);
  std::printf("lm strapdown angle: sse %.3e -> %.3e rad^2 in %d epochs\n", sse0, sse, epochs);
  CHECK(sse < 1e-8 * sse0);
}
