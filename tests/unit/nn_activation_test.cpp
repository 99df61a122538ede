// The activations' error against libm. Exact policy: std::tanh / 1/(1+std::exp(-x)) in float,
// within a few ulp of the double values. Fast policy (IMUCAL_FAST_ACTIVATIONS): the bounds stated
// in common/include/imucal/nn/activations.hpp, over a strided sweep of every float bit pattern
// (one in 1021, both signs, subnormals to the largest float) plus every float of the intervals
// where the exhaustive sweep finds the largest errors, the cut-overs, and the special values.
// `nn_bench --activations` sweeps all 2^32 patterns (not a test: minutes).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "imucal/nn/activations.hpp"

using namespace imucal::nn;

namespace {

struct Worst {
  double tanh_abs = 0, tanh_rel = 0, sig_abs = 0;
  double exact_tanh_rel = 0, exact_sig_abs = 0;
  long out_of_range = 0;  // fast results outside [-1, 1] / [0, 1]
};

void check_one(float x, Worst& w) {
  const double xd = static_cast<double>(x);
  const double t = std::tanh(xd);
  const double s = 1.0 / (1.0 + std::exp(-xd));
  const double tf = static_cast<double>(static_cast<float>(t));
  const double sf = static_cast<double>(static_cast<float>(s));
  const double ft = static_cast<double>(fast_tanh(x));
  const double fs = static_cast<double>(fast_sigmoid(x));
  w.tanh_abs = std::max(w.tanh_abs, std::abs(ft - tf));
  if (std::abs(xd) <= 7.9 && tf != 0) w.tanh_rel = std::max(w.tanh_rel, std::abs(ft - tf) / std::abs(tf));
  w.sig_abs = std::max(w.sig_abs, std::abs(fs - sf));
  const double et = static_cast<double>(ExactActivations::tanh(x));
  const double es = static_cast<double>(ExactActivations::sigmoid(x));
  if (t != 0) w.exact_tanh_rel = std::max(w.exact_tanh_rel, std::abs(et - t) / std::abs(t));
  w.exact_sig_abs = std::max(w.exact_sig_abs, std::abs(es - s));
  if (!(ft >= -1.0 && ft <= 1.0 && fs >= 0.0 && fs <= 1.0)) ++w.out_of_range;
}

}  // namespace

TEST_CASE("fast activations stay within their stated bound of libm", "[nn][activations]") {
  Worst w;
  for (std::uint64_t u = 0; u < 0x7F800000ull; u += 1021) {  // every 1021st positive finite pattern
    float x;
    const auto bits = static_cast<std::uint32_t>(u);
    std::memcpy(&x, &bits, 4);
    check_one(x, w);
    check_one(-x, w);
  }
  // Every float where the exhaustive sweep (x86, with and without -mfma) finds the largest errors,
  // and around the cut-overs |x| = 7.75 (tanh) and 15.5 (sigmoid).
  for (float lo : {0.70f, 2.85f, 3.45f, 3.78f, 7.6f, 15.3f}) {
    const float hi = lo + (lo < 1.0f ? 0.1f : 0.2f);
    for (float x = lo; x <= hi; x = std::nextafter(x, 100.0f)) {
      check_one(x, w);
      check_one(-x, w);
    }
  }
  for (float x : {0.0f, -0.0f, 7.75f, -7.75f, 15.5f, -15.5f, 7.9f, 8.0f, 88.0f, -88.0f, -104.0f,
                  std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
                  std::numeric_limits<float>::denorm_min()}) {
    check_one(x, w);
  }
  WARN("fast tanh: max abs " << w.tanh_abs << ", max rel (|x| <= 7.9) " << w.tanh_rel
                             << "; fast sigmoid: max abs " << w.sig_abs << "; exact (libm float) tanh rel "
                             << w.exact_tanh_rel << ", sigmoid abs " << w.exact_sig_abs);
  CHECK(w.out_of_range == 0);
  CHECK(w.tanh_abs <= 5e-7);
  CHECK(w.tanh_rel <= 5e-7);
  CHECK(w.sig_abs <= 2.5e-7);
  CHECK(w.exact_tanh_rel <= 2.4e-7);  // two float ulp
  CHECK(w.exact_sig_abs <= 1.2e-7);
}

TEST_CASE("activations at the ends of the float range and NaN", "[nn][activations]") {
  const float inf = std::numeric_limits<float>::infinity();
  CHECK(fast_tanh(inf) == 1.0f);
  CHECK(fast_tanh(-inf) == -1.0f);
  CHECK(fast_sigmoid(inf) == 1.0f);
  CHECK(fast_sigmoid(-inf) == 0.0f);
  CHECK(ExactActivations::sigmoid(-inf) == 0.0f);
  CHECK(ExactActivations::sigmoid(-200.0f) == 0.0f);
  CHECK(ExactActivations::sigmoid(200.0f) == 1.0f);
  CHECK(fast_tanh(0.0f) == 0.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  CHECK(std::isnan(fast_tanh(nan)));
  CHECK(std::isnan(fast_sigmoid(nan)));
  CHECK(std::isnan(ExactActivations::tanh(nan)));
  CHECK(std::isnan(ExactActivations::sigmoid(nan)));
}

TEST_CASE("fast activations: odd / symmetric, tiny x, and the policy switch", "[nn][activations]") {
  // tanh(-x) == -tanh(x) and sigmoid(x) + sigmoid(-x) == 1 up to one rounding of 1/2 + ...
  for (float x = 1e-3f; x < 20.0f; x *= 1.01f) {
    CHECK(fast_tanh(-x) == -fast_tanh(x));
    CHECK(std::abs(static_cast<double>(fast_sigmoid(x)) + static_cast<double>(fast_sigmoid(-x)) - 1.0) <=
          1.2e-7);
  }
  // P(0) == Q(0): below |x| ~ 1e-19 (x^2 underflows) tanh returns x itself, subnormals included.
  for (float x :
       {1e-20f, -3e-25f, std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::min()}) {
    CHECK(fast_tanh(x) == x);
  }
  CHECK(fast_sigmoid(0.0f) == 0.5f);
  CHECK(fast_tanh(-0.0f) == 0.0f);
  CHECK(std::signbit(fast_tanh(-0.0f)));
  CHECK(kFastActivations == (IMUCAL_NN_FAST_ACTIVATIONS != 0));
}
