// Gradient checks of the trainer by central finite differences (DESIGN note 11): every layer type
// and activation, both losses with a mask, the LSTM through BPTT over a multi-step window and the
// strapdown integral loss. Dropout off; double precision; relative error < 1e-6.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "train/loss.hpp"
#include "train/network.hpp"

using namespace imucal;
using namespace imucal::host::train;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

MatrixXd random_matrix(host::sim::GaussianRng& rng, Eigen::Index r, Eigen::Index c) {
  MatrixXd m(r, c);
  for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = rng.normal();
  return m;
}

VectorXd half_mask(Eigen::Index n) {
  VectorXd m = VectorXd::Ones(n);
  for (Eigen::Index k = 0; k < n; k += 3) m(k) = 0.0;  // a third masked out
  return m;
}

// Max over parameters of |analytic - numeric| / max(|analytic| + |numeric|, 1e-4 max|analytic|):
// the per-component relative error, floored where a component is 1e4 times below the largest
// (there the difference quotient's rounding noise, eps L / h, dominates). The numeric derivative
// is the 5-point central difference (truncation O(h^4)) with h = 1e-4. Also returns, in *norm_err,
// |analytic - numeric| / |analytic| over the whole vector.
template <class LossFn>
double gradient_check(Network& net, LossFn loss_of_output, const MatrixXd& x, int T, int B,
                      double* norm_err = nullptr, double h = 1e-4) {
  MatrixXd dy;
  loss_of_output(net.forward(x, T, B), &dy);
  VectorXd grad = VectorXd::Zero(static_cast<Eigen::Index>(net.n_params()));
  net.backward(dy, grad);
  VectorXd numeric(grad.size());
  for (Eigen::Index p = 0; p < net.params.size(); ++p) {
    const double w = net.params(p);
    double f[4];
    const double steps[4] = {-2 * h, -h, h, 2 * h};
    for (int k = 0; k < 4; ++k) {
      net.params(p) = w + steps[k];
      f[k] = loss_of_output(net.forward(x, T, B), nullptr);
    }
    net.params(p) = w;
    numeric(p) = (f[0] - 8 * f[1] + 8 * f[2] - f[3]) / (12 * h);
  }
  const double floor = 1e-4 * grad.cwiseAbs().maxCoeff();
  double worst = 0.0;
  for (Eigen::Index p = 0; p < grad.size(); ++p) {
    const double den = std::max(std::abs(grad(p)) + std::abs(numeric(p)), floor);
    worst = std::max(worst, std::abs(grad(p) - numeric(p)) / den);
  }
  const double ne = (grad - numeric).norm() / grad.norm();
  if (norm_err) *norm_err = ne;
  CHECK(ne < 1e-6);
  return worst;
}

Network make_net(std::vector<LayerSpec> layers, std::uint64_t seed) {
  Network net(std::move(layers));
  host::sim::GaussianRng rng(seed, 7);
  net.initialise(rng);
  // Non-zero biases everywhere so every path is exercised.
  for (Eigen::Index p = 0; p < net.params.size(); ++p) net.params(p) += 0.1 * rng.normal();
  return net;
}

}  // namespace

TEST_CASE("dense layers: every activation, MSE and SSE with a mask", "[train][gradient]") {
  const Activation acts[] = {Activation::kNone, Activation::kTanh, Activation::kSigmoid, Activation::kRelu};
  const char* names[] = {"none", "tanh", "sigmoid", "relu"};
  for (int a = 0; a < 4; ++a) {
    for (LossKind kind : {LossKind::kMse, LossKind::kSse}) {
      Network net = make_net(
          {{LayerType::kDense, 4, 6, acts[a], 0.0}, {LayerType::kDense, 6, 3, acts[a], 0.0}}, 11 + a);
      host::sim::GaussianRng rng(3, a);
      const int N = 40;
      const MatrixXd x = random_matrix(rng, 4, N), t = random_matrix(rng, 3, N);
      const VectorXd mask = half_mask(N);
      auto loss = [&](const MatrixXd& y, MatrixXd* dy) { return masked_loss(kind, y, t, mask, dy).loss; };
      const double err = gradient_check(net, loss, x, 1, N);
      std::printf("gradient check dense %-7s %s: max rel err %.2e\n", names[a],
                  kind == LossKind::kMse ? "mse" : "sse", err);
      CHECK(err < 1e-6);
    }
  }
}

TEST_CASE("LSTM through BPTT over a 12-step window, batch of 3, then dense", "[train][gradient]") {
  for (LossKind kind : {LossKind::kMse, LossKind::kSse}) {
    Network net = make_net(
        {{LayerType::kLstm, 3, 5, Activation::kNone, 0.0}, {LayerType::kDense, 5, 2, Activation::kNone, 0.0}},
        21);
    host::sim::GaussianRng rng(5, 1);
    const int T = 12, B = 3;
    const MatrixXd x = random_matrix(rng, 3, T * B), t = random_matrix(rng, 2, T * B);
    const VectorXd mask = half_mask(T * B);
    auto loss = [&](const MatrixXd& y, MatrixXd* dy) { return masked_loss(kind, y, t, mask, dy).loss; };
    const double err = gradient_check(net, loss, x, T, B);
    std::printf("gradient check lstm->dense BPTT T=12 %s: max rel err %.2e\n",
                kind == LossKind::kMse ? "mse" : "sse", err);
    CHECK(err < 1e-6);
  }
}

TEST_CASE("dense -> LSTM -> dense and stacked LSTMs", "[train][gradient]") {
  Network net = make_net({{LayerType::kDense, 2, 4, Activation::kTanh, 0.0},
                          {LayerType::kLstm, 4, 3, Activation::kNone, 0.0},
                          {LayerType::kLstm, 3, 4, Activation::kNone, 0.0},
                          {LayerType::kDense, 4, 1, Activation::kSigmoid, 0.0}},
                         31);
  host::sim::GaussianRng rng(9, 2);
  const int T = 8, B = 2;
  const MatrixXd x = random_matrix(rng, 2, T * B), t = random_matrix(rng, 1, T * B);
  const VectorXd mask = half_mask(T * B);
  auto loss = [&](const MatrixXd& y, MatrixXd* dy) {
    return masked_loss(LossKind::kMse, y, t, mask, dy).loss;
  };
  double norm_err = 0.0;
  const double err = gradient_check(net, loss, x, T, B, &norm_err, 1e-3);
  std::printf("gradient check dense->lstm->lstm->dense: max rel err %.2e (vector %.2e)\n", err, norm_err);
  CHECK(err < 1e-6);
}

TEST_CASE("strapdown angle loss: integral, alignment and mask", "[train][gradient]") {
  for (LossKind kind : {LossKind::kMse, LossKind::kSse}) {
    Network net = make_net(
        {{LayerType::kLstm, 3, 4, Activation::kNone, 0.0}, {LayerType::kDense, 4, 1, Activation::kNone, 0.0}},
        41);
    host::sim::GaussianRng rng(13, 3);
    const int T = 20, B = 2;
    const MatrixXd x = random_matrix(rng, 3, T * B);
    VectorXd theta(T * B), dt(T * B), base(T * B);
    for (int k = 0; k < T * B; ++k) {
      theta(k) = 0.3 * rng.normal();
      dt(k) = 0.005 * (1.0 + 0.1 * rng.uniform_open());
      base(k) = rng.normal();
    }
    const VectorXd mask = half_mask(T * B);
    const double out_std = 0.7, out_mean = 0.05;
    auto loss = [&](const MatrixXd& y, MatrixXd* dy) {
      const VectorXd rate = base + (out_mean + out_std * y.row(0).transpose().array()).matrix();
      VectorXd dr;
      const double l = angle_loss(kind, rate, dt, theta, mask, T, B, dy ? &dr : nullptr).loss;
      if (dy) *dy = (out_std * dr).transpose();
      return l;
    };
    const double err = gradient_check(net, loss, x, T, B);
    std::printf("gradient check strapdown angle %s: max rel err %.2e\n",
                kind == LossKind::kMse ? "mse" : "sse", err);
    CHECK(err < 1e-6);
  }
}

TEST_CASE("strapdown integral: trapezoid of a constant rate, aligned at the window start", "[train]") {
  const int T = 5, B = 1;
  VectorXd rate = VectorXd::Constant(T, 2.0), dt = VectorXd::Constant(T, 0.1), theta(T);
  theta << 1.0, 0, 0, 0, 0;
  const VectorXd a = integrate_aligned(rate, dt, theta, T, B);
  for (int t = 0; t < T; ++t) CHECK(a(t) == Approx(1.0 + 0.2 * t));
}

TEST_CASE("Levenberg-Marquardt Jacobian rows match finite differences", "[train][gradient]") {
  Network net = make_net(
      {{LayerType::kDense, 3, 5, Activation::kTanh, 0.0}, {LayerType::kDense, 5, 2, Activation::kRelu, 0.0}},
      51);
  host::sim::GaussianRng rng(17, 4);
  const int N = 10;
  const MatrixXd x = random_matrix(rng, 3, N);
  double worst = 0.0;
  for (int k = 0; k < 2; ++k) {
    net.forward(x, 1, N);
    MatrixXd J;
    net.output_jacobian(k, J);
    for (Eigen::Index p = 0; p < net.params.size(); ++p) {
      const double w = net.params(p), h = 1e-6;
      net.params(p) = w + h;
      const VectorXd yp = net.forward(x, 1, N).row(k).transpose();
      net.params(p) = w - h;
      const VectorXd ym = net.forward(x, 1, N).row(k).transpose();
      net.params(p) = w;
      for (int n = 0; n < N; ++n) {
        const double num = (yp(n) - ym(n)) / (2 * h);
        worst = std::max(worst, std::abs(J(n, p) - num) / std::max(std::abs(J(n, p)) + std::abs(num), 1e-7));
      }
    }
  }
  std::printf("jacobian check dense tanh->relu: max rel err %.2e\n", worst);
  CHECK(worst < 1e-6);
}

TEST_CASE("stateful LSTM: two carried windows equal one long window; gradient with an initial state",
          "[train][gradient]") {
  Network net = make_net(
      {{LayerType::kLstm, 3, 4, Activation::kNone, 0.0}, {LayerType::kDense, 4, 2, Activation::kNone, 0.0}},
      61);
  host::sim::GaussianRng rng(19, 5);
  const int T = 10;
  const MatrixXd x = random_matrix(rng, 3, 2 * T);
  const MatrixXd whole = net.forward(x, 2 * T, 1);
  const MatrixXd first = net.forward(x.leftCols(T), T, 1);
  std::vector<MatrixXd> h, c;
  net.final_state(h, c);
  net.set_initial_state(h, c);
  const MatrixXd second = net.forward(x.rightCols(T), T, 1);
  CHECK((first - whole.leftCols(T)).cwiseAbs().maxCoeff() < 1e-15);
  CHECK((second - whole.rightCols(T)).cwiseAbs().maxCoeff() < 1e-14);
  // Gradient w.r.t. the weights with a non-zero initial state (the state itself is a constant).
  const int B = 2;
  std::vector<MatrixXd> h0(2), c0(2);
  h0[0] = 0.5 * random_matrix(rng, 4, B);
  c0[0] = random_matrix(rng, 4, B);
  net.set_initial_state(h0, c0);
  const MatrixXd xb = random_matrix(rng, 3, T * B), t = random_matrix(rng, 2, T * B);
  const VectorXd mask = half_mask(T * B);
  auto loss = [&](const MatrixXd& y, MatrixXd* dy) {
    return masked_loss(LossKind::kMse, y, t, mask, dy).loss;
  };
  const double err = gradient_check(net, loss, xb, T, B);
  std::printf("gradient check stateful lstm (initial state): max rel err %.2e\n", err);
  CHECK(err < 1e-6);
  net.clear_initial_state();
}
