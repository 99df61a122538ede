// The dense and LSTM kernels (common/include/imucal/nn/kernels.hpp) against a naive long-double
// transcription of PyTorch's nn.Linear / nn.LSTM equations, for every width 1..32 (the row blocks
// of 8, 4 and 1 and the dot-product tail all get exercised), in double (tight) and float; and the
// panel-layout kernels (pack_panels, what the target runtime runs) against the row-major ones,
// equal bit for bit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "imucal/nn/activations.hpp"
#include "imucal/nn/kernels.hpp"

using namespace imucal;
using LD = long double;

namespace {

LD ref_act(Activation a, LD v) {
  switch (a) {
    case Activation::kTanh: return std::tanh(v);
    case Activation::kSigmoid: return 1.0L / (1.0L + std::exp(-v));
    case Activation::kRelu: return v > 0 ? v : 0;
    default: return v;
  }
}

template <typename T>
std::vector<T> random_vec(std::mt19937& rng, std::size_t n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  std::vector<T> v(n);
  for (auto& x : v) x = static_cast<T>(u(rng));
  return v;
}

template <typename T>
double dense_worst(std::uint32_t in, std::uint32_t out, Activation act, std::mt19937& rng) {
  const auto w = random_vec<T>(rng, std::size_t{out} * in, 0.5);
  const auto b = random_vec<T>(rng, out, 0.5);
  const auto x = random_vec<T>(rng, in, 2.0);
  std::vector<T> y(out);
  nn::dense_forward<T, nn::ExactActivations>(w.data(), b.data(), in, out, act, x.data(), y.data());
  double worst = 0;
  for (std::uint32_t r = 0; r < out; ++r) {
    LD z = b[r];
    for (std::uint32_t k = 0; k < in; ++k) z += static_cast<LD>(w[r * in + k]) * static_cast<LD>(x[k]);
    const LD ref = ref_act(act, z);
    worst = std::max(worst,
                     static_cast<double>(std::fabs(static_cast<LD>(y[r]) - ref) / (1.0L + std::fabs(ref))));
  }
  return worst;
}

// One step of torch.nn.LSTM, straight from its documentation, in long double.
void ref_lstm(const std::vector<LD>& wih, const std::vector<LD>& whh, const std::vector<LD>& bih,
              const std::vector<LD>& bhh, std::uint32_t I, std::uint32_t H, const std::vector<LD>& x,
              std::vector<LD>& h, std::vector<LD>& c) {
  std::vector<LD> z(4 * H);
  for (std::uint32_t r = 0; r < 4 * H; ++r) {
    z[r] = bih[r] + bhh[r];
    for (std::uint32_t k = 0; k < I; ++k) z[r] += wih[r * I + k] * x[k];
    for (std::uint32_t k = 0; k < H; ++k) z[r] += whh[r * H + k] * h[k];
  }
  auto sig = [](LD v) { return 1.0L / (1.0L + std::exp(-v)); };
  for (std::uint32_t j = 0; j < H; ++j) {
    const LD i = sig(z[j]), f = sig(z[H + j]), g = std::tanh(z[2 * H + j]), o = sig(z[3 * H + j]);
    c[j] = f * c[j] + i * g;
    h[j] = o * std::tanh(c[j]);
  }
}

template <typename T>
double lstm_worst(std::uint32_t I, std::uint32_t H, int steps, std::mt19937& rng) {
  const auto wih = random_vec<T>(rng, 4u * H * I, 0.4), whh = random_vec<T>(rng, 4u * H * H, 0.4);
  const auto bih = random_vec<T>(rng, 4u * H, 0.3), bhh = random_vec<T>(rng, 4u * H, 0.3);
  std::vector<T> bias(4 * H);
  for (std::uint32_t r = 0; r < 4 * H; ++r) bias[r] = bih[r] + bhh[r];
  std::vector<LD> Lwih(wih.begin(), wih.end()), Lwhh(whh.begin(), whh.end());
  std::vector<LD> Lbih(bih.begin(), bih.end()), Lbhh(bhh.begin(), bhh.end());
  std::vector<T> h(H, T(0)), c(H, T(0)), h2(H), c2(H), gates(4 * H);
  std::vector<LD> rh(H, 0), rc(H, 0);
  double worst = 0;
  for (int s = 0; s < steps; ++s) {
    const auto x = random_vec<T>(rng, I, 2.0);
    nn::lstm_forward<T, nn::ExactActivations>(wih.data(), whh.data(), bias.data(), I, H, x.data(), h.data(),
                                              c.data(), h2.data(), c2.data(), gates.data());
    h.swap(h2);
    c.swap(c2);
    ref_lstm(Lwih, Lwhh, Lbih, Lbhh, I, H, std::vector<LD>(x.begin(), x.end()), rh, rc);
    for (std::uint32_t j = 0; j < H; ++j) {
      worst = std::max(worst, static_cast<double>(std::fabs(static_cast<LD>(h[j]) - rh[j])));
      worst = std::max(
          worst, static_cast<double>(std::fabs(static_cast<LD>(c[j]) - rc[j]) / (1.0L + std::fabs(rc[j]))));
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("dense kernel equals nn.Linear for every width and activation", "[nn][kernels]") {
  std::mt19937 rng(11);
  double worst_d = 0, worst_f = 0;
  for (Activation act : {Activation::kNone, Activation::kTanh, Activation::kSigmoid, Activation::kRelu}) {
    for (std::uint32_t in = 1; in <= 32; ++in) {
      for (std::uint32_t out : {1u, 2u, 3u, 4u, 5u, 7u, 8u, 9u, 12u, 13u, 16u, 31u, 32u}) {
        worst_d = std::max(worst_d, dense_worst<double>(in, out, act, rng));
        worst_f = std::max(worst_f, dense_worst<float>(in, out, act, rng));
      }
    }
  }
  INFO("double " << worst_d << " float " << worst_f);
  CHECK(worst_d < 1e-14);
  CHECK(worst_f < 2e-6);
}

TEST_CASE("LSTM kernel equals one nn.LSTM step, state carried", "[nn][kernels]") {
  std::mt19937 rng(12);
  double worst_d = 0, worst_f = 0;
  for (std::uint32_t I : {1u, 3u, 6u, 7u, 32u}) {
    for (std::uint32_t H : {1u, 2u, 3u, 5u, 16u, 32u}) {
      worst_d = std::max(worst_d, lstm_worst<double>(I, H, 50, rng));
      worst_f = std::max(worst_f, lstm_worst<float>(I, H, 50, rng));
    }
  }
  INFO("double " << worst_d << " float " << worst_f);
  CHECK(worst_d < 1e-13);
  CHECK(worst_f < 5e-6);
}

TEST_CASE("gemv_acc adds to what y holds", "[nn][kernels]") {
  const float w[6] = {1, 2, 3, 4, 5, 6};  // 2 x 3
  const float x[3] = {1, -1, 2};
  float y[2] = {10, 20};
  nn::gemv_acc(w, 3, 2, x, y);
  CHECK(y[0] == 10 + 1 - 2 + 6);
  CHECK(y[1] == 20 + 4 - 5 + 12);
}

namespace {

template <typename T>
std::vector<T> packed(std::vector<T> w, std::uint32_t rows, std::uint32_t n) {
  std::vector<T> scratch(nn::kPanelScratch);
  nn::pack_panels(w.data(), rows, n, scratch.data());
  return w;
}

template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

template <typename T>
void check_dense_panels(std::uint32_t in, std::uint32_t out, Activation act, std::mt19937& rng) {
  const auto w = random_vec<T>(rng, std::size_t{out} * in, 0.5);
  const auto b = random_vec<T>(rng, out, 0.5);
  const auto x = random_vec<T>(rng, in, 2.0);
  const auto wp = packed(w, out, in);
  std::vector<T> y(out), yp(out);
  nn::dense_forward<T, nn::FastActivations>(w.data(), b.data(), in, out, act, x.data(), y.data());
  nn::dense_forward_panels<T, nn::FastActivations>(wp.data(), b.data(), in, out, act, x.data(), yp.data());
  INFO("dense " << in << " -> " << out);
  CHECK(same_bits(y, yp));
}

// kInterleaved: the gate rows unit-interleaved as well (interleave_gate_rows; the M4F's layout,
// pack_network where kInterleavedGates), so that x86 runs the layout the firmware does.
template <typename T, typename Act = nn::FastActivations, bool kInterleaved = false>
void check_lstm_panels(std::uint32_t I, std::uint32_t H, std::mt19937& rng) {
  const auto wih = random_vec<T>(rng, 4u * H * I, 0.4), whh = random_vec<T>(rng, 4u * H * H, 0.4);
  const auto bias = random_vec<T>(rng, 4u * H, 0.3);
  // The panel path's layout: sigmoid-gate rows halved (as pack_network does), then packed.
  auto wihh = wih, whhh = whh, biash = bias;
  nn::halve_sigmoid_gate_rows(wihh.data(), H, I);
  nn::halve_sigmoid_gate_rows(whhh.data(), H, H);
  nn::halve_sigmoid_gate_rows(biash.data(), H, 1);
  nn::halve_all(whhh.data(), 4u * H * H);  // W_hh reads the panel path's 2 h
  std::vector<T> scratch(nn::kPanelScratch);
  if (kInterleaved) {
    nn::interleave_gate_rows(wihh.data(), H, I, scratch.data());
    nn::interleave_gate_rows(whhh.data(), H, H, scratch.data());
    nn::interleave_gate_rows(biash.data(), H, 1u, scratch.data());
  }
  // [W_ih | W_hh] packed as one matrix, as pack_network does: W_hh right after W_ih.
  std::vector<T> wp(wihh);
  wp.insert(wp.end(), whhh.begin(), whhh.end());
  nn::pack_lstm_panels(wp.data(), 4 * H, I, H, scratch.data());
  std::vector<T> h(H, T(0)), c(H, T(0)), cp(H, T(0)), h2(H), c2(H), gates(4 * H);
  std::vector<T> xh(I + H, T(0));  // [x; h] of the panel path
  for (int s = 0; s < 20; ++s) {
    const auto x = random_vec<T>(rng, I, 2.0);
    nn::lstm_forward<T, Act>(wih.data(), whh.data(), bias.data(), I, H, x.data(), h.data(), c.data(),
                             h2.data(), c2.data(), gates.data());
    h.swap(h2);
    c.swap(c2);
    std::copy(x.begin(), x.end(), xh.begin());
    nn::lstm_forward_panels<T, Act, kInterleaved>(wp.data(), biash.data(), I, H, xh.data(), cp.data(),
                                                  h2.data(), c2.data(), gates.data());
    std::copy(h2.begin(), h2.end(), xh.begin() + I);
    cp.swap(c2);
  }
  std::vector<T> hp(xh.begin() + I, xh.end());  // 2 h
  for (T& v : hp) v *= T(0.5);
  INFO("lstm " << I << " -> " << H << (kInterleaved ? ", gate rows interleaved" : ""));
  CHECK(same_bits(h, hp));
  CHECK(same_bits(c, cp));
}

}  // namespace

TEST_CASE("pack_panels: blocks of 8, 4, then the rest, each column-major in place", "[nn][kernels]") {
  // 15 x 3: rows 0-7 (block of 8), 8-11 (block of 4), 12-14 (block of 3).
  std::vector<float> w(45);
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = static_cast<float>(i);  // w[r][k] = 3 r + k
  const auto p = packed(w, 15, 3);
  auto at = [](std::uint32_t r, std::uint32_t k) { return static_cast<float>(3 * r + k); };
  for (std::uint32_t k = 0; k < 3; ++k) {
    for (std::uint32_t j = 0; j < 8; ++j) CHECK(p[k * 8 + j] == at(j, k));
    for (std::uint32_t j = 0; j < 4; ++j) CHECK(p[24 + k * 4 + j] == at(8 + j, k));
    for (std::uint32_t j = 0; j < 3; ++j) CHECK(p[36 + k * 3 + j] == at(12 + j, k));
  }
  CHECK(nn::panel_rows(13) == 8);
  CHECK(nn::panel_rows(7) == 4);
  CHECK(nn::panel_rows(3) == 3);
}

TEST_CASE("pack_lstm_panels: [W_ih | W_hh] in blocks of 8, then 4, each column-major in place",
          "[nn][kernels]") {
  // H = 3: 12 rows (a block of 8, one of 4); W_ih 12 x 2 then W_hh 12 x 3 as one array.
  const std::uint32_t rows = 12, I = 2, H = 3, n = I + H;
  std::vector<float> w(rows * n);
  auto ih = [](std::uint32_t r, std::uint32_t k) { return static_cast<float>(100 + 10 * r + k); };
  auto hh = [](std::uint32_t r, std::uint32_t k) { return static_cast<float>(1000 + 10 * r + k); };
  for (std::uint32_t r = 0; r < rows; ++r) {
    for (std::uint32_t k = 0; k < I; ++k) w[r * I + k] = ih(r, k);
    for (std::uint32_t k = 0; k < H; ++k) w[rows * I + r * H + k] = hh(r, k);
  }
  std::vector<float> scratch(nn::kPanelScratch);
  nn::pack_lstm_panels(w.data(), rows, I, H, scratch.data());
  for (std::uint32_t r0 : {0u, 8u}) {
    const std::uint32_t b = r0 == 0 ? 8 : 4;
    for (std::uint32_t j = 0; j < b; ++j) {
      for (std::uint32_t k = 0; k < n; ++k) {
        const float want = k < I ? ih(r0 + j, k) : hh(r0 + j, k - I);
        INFO("row " << r0 + j << " column " << k);
        CHECK(w[r0 * n + k * b + j] == want);
      }
    }
  }
}

TEST_CASE("interleave_gate_rows: row 4 j + q takes gate q's row j", "[nn][kernels]") {
  for (std::uint32_t H : {1u, 2u, 3u, 5u, 16u, 60u}) {
    const std::uint32_t n = 3;
    std::vector<float> w(4 * H * n);
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = static_cast<float>(i);  // w[r][k] = 3 r + k
    std::vector<float> scratch(n);
    nn::interleave_gate_rows(w.data(), H, n, scratch.data());
    for (std::uint32_t j = 0; j < H; ++j) {
      for (std::uint32_t q = 0; q < 4; ++q) {
        for (std::uint32_t k = 0; k < n; ++k) {
          INFO("H " << H << " unit " << j << " gate " << q << " column " << k);
          CHECK(w[(4 * j + q) * n + k] == static_cast<float>(3 * (q * H + j) + k));
        }
      }
    }
  }
}

TEST_CASE("panel kernels equal the row-major kernels bit for bit", "[nn][kernels]") {
  std::mt19937 rng(13);
  for (Activation act : {Activation::kNone, Activation::kTanh, Activation::kSigmoid, Activation::kRelu}) {
    for (std::uint32_t in = 1; in <= 32; ++in) {
      for (std::uint32_t out : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u, 9u, 11u, 12u, 13u, 16u, 31u, 32u}) {
        check_dense_panels<double>(in, out, act, rng);
        check_dense_panels<float>(in, out, act, rng);
      }
    }
  }
  for (std::uint32_t I : {1u, 2u, 3u, 6u, 7u, 32u}) {
    for (std::uint32_t H : {1u, 2u, 3u, 5u, 16u, 32u}) {
      check_lstm_panels<double>(I, H, rng);
      check_lstm_panels<float>(I, H, rng);
      check_lstm_panels<float, nn::ExactActivations>(I, H, rng);  // the halved gates doubled back
      check_lstm_panels<double, nn::FastActivations, true>(I, H, rng);
      check_lstm_panels<float, nn::FastActivations, true>(I, H, rng);
      check_lstm_panels<float, nn::ExactActivations, true>(I, H, rng);
    }
  }
}

TEST_CASE("panel_gemv_block accumulates in place and from a separate y_in", "[nn][kernels]") {
  // 8 rows x 3 columns, column-major: p[k * 8 + j] = j + 10 k.
  float p[24];
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < 8; ++j) p[k * 8 + j] = static_cast<float>(j + 10 * k);
  }
  const float x[3] = {1, -1, 2};
  float y_in[8], y[8];
  for (int j = 0; j < 8; ++j) y_in[j] = static_cast<float>(100 * j);
  nn::panel_gemv_block<8>(p, 3, x, y_in, y);
  for (int j = 0; j < 8; ++j) CHECK(y[j] == static_cast<float>(100 * j + j - (j + 10) + 2 * (j + 20)));
  nn::panel_gemv_block<8>(p, 3, x, y, y);
  for (int j = 0; j < 8; ++j) CHECK(y[j] == static_cast<float>(100 * j + 2 * (j - (j + 10) + 2 * (j + 20))));
}
