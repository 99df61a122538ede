// Benchmark of the target runtime's per-sample path on x86 for the reference model
// (models/golden/reference_model.json: Eq. 2.13/2.14 on both sensors + LSTM 6->16 + dense 16->3):
// ns per sample of imucal::Runtime::correct() (this build's activation policy), of the same path
// with libm and with the fast activations side by side, of the calibration-only path, and of the
// host's double forward pass. Not a ctest test: timings depend on the machine.
//   nn_bench [samples, default 2e6]
//   nn_bench --activations    exhaustive max error of the fast activations over every float
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "imucal/correction.hpp"
#include "imucal/runtime.hpp"
#include "model/blob_file.hpp"
#include "model/host_runtime.hpp"
#include "model/model_json.hpp"
#include "reference/forward_pass.hpp"

using namespace imucal;

namespace {

volatile float g_sink = 0;

struct Stream {
  std::vector<ImuSample> s;
  explicit Stream(std::size_t n) : s(4096) {
    std::uint32_t x = 12345;
    auto next = [&x] {
      x ^= x << 13;
      x ^= x >> 17;
      x ^= x << 5;
      return static_cast<float>(x) * (1.0f / 4294967296.0f) - 0.5f;
    };
    float g[3] = {0, 0, 0}, a[3] = {0, 0, 9.8f};
    for (auto& v : s) {
      for (int k = 0; k < 3; ++k) {
        g[k] += 0.05f * next();
        a[k] += 0.2f * next();
        v.gyro[k] = g[k];
        v.accel[k] = a[k];
      }
      v.temp = 22.0f;
    }
    (void)n;
  }
};

template <typename F>
double ns_per_sample(std::size_t n, const Stream& st, F&& step) {
  for (std::size_t i = 0; i < 20000; ++i) step(st.s[i & 4095]);  // warm up
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < n; ++i) step(st.s[i & 4095]);
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(n);
}

// The runtime's float path with a chosen activation policy (what Runtime::load prepares: folded
// biases, panel layout).
template <typename Act>
struct FloatPath {
  CorrectionParams<float> cal{};
  SampleLimits<float> lim{};
  nn::NetworkParams<float> net{};
  std::unique_ptr<Model> m;
  std::unique_ptr<nn::NetworkState<float>> state = std::make_unique<nn::NetworkState<float>>();
  explicit FloatPath(const Model& model) : m(std::make_unique<Model>(model)) {
    make_correction_params(m->accel.matrix, m->accel.bias, m->gyro.matrix, m->gyro.bias,
                           m->gyro_g_sensitivity, cal);
    nn::make_network_params(m->nn, net);
    nn::fold_lstm_biases(net, m->nn.weights);
    nn::pack_network(net, m->nn.weights, state->load_scratch(), net.output_std);  // as Runtime::load
    state->reset();
  }
  void operator()(const ImuSample& s) {
    float g[3], a[3];
    correct_sample<float, Act>(cal, lim, net, m->nn.weights, *state, s.gyro, s.accel, s.temp, g, a);
    g_sink = g_sink + g[2];
  }
};

int activation_sweep() {
  double t_abs = 0, t_rel = 0, s_abs = 0, t_at = 0, s_at = 0;
  for (std::uint64_t u = 0; u <= 0xFFFFFFFFull; ++u) {
    float x;
    const auto bits = static_cast<std::uint32_t>(u);
    std::memcpy(&x, &bits, 4);
    if (!std::isfinite(x)) continue;
    const double xd = static_cast<double>(x);
    const double t = static_cast<double>(static_cast<float>(std::tanh(xd)));
    const double s = static_cast<double>(static_cast<float>(1.0 / (1.0 + std::exp(-xd))));
    const double ft = static_cast<double>(nn::fast_tanh(x));
    const double fs = static_cast<double>(nn::fast_sigmoid(x));
    const double et = std::abs(ft - t), es = std::abs(fs - s);
    if (et > t_abs) {
      t_abs = et;
      t_at = xd;
    }
    if (std::abs(xd) <= 7.9 && t != 0 && et / std::abs(t) > t_rel) t_rel = et / std::abs(t);
    if (es > s_abs) {
      s_abs = es;
      s_at = xd;
    }
  }
  std::printf("fast_tanh    max |err| %.3g (at x = %.9g), max rel err (|x| <= 7.9) %.3g\n", t_abs, t_at,
              t_rel);
  std::printf("fast_sigmoid max |err| %.3g (at x = %.9g)\n", s_abs, s_at);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--activations") return activation_sweep();
  const std::size_t n = argc > 1 ? static_cast<std::size_t>(std::atof(argv[1])) : 2000000;
  const std::string path = std::string(IMUCAL_SOURCE_DIR) + "/models/golden/reference_model.json";
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "%s: cannot open\n", path.c_str());
    return 1;
  }
  const auto model = std::make_unique<Model>(host::model_from_json(nlohmann::json::parse(in), path));
  const std::vector<std::uint8_t> blob = host::encode_blob(*model);
  auto rt = std::make_unique<host::HostRuntime>();
  if (rt->load(blob.data(), blob.size()) != IMUCAL_OK) return 1;
  auto cal_only = std::make_unique<Model>(*model);
  cal_only->nn = NnSection{};
  const std::vector<std::uint8_t> cal_blob = host::encode_blob(*cal_only);
  auto rt_cal = std::make_unique<host::HostRuntime>();
  if (rt_cal->load(cal_blob.data(), cal_blob.size()) != IMUCAL_OK) return 1;

  const Stream st(n);
  std::printf("nn_bench: reference model (Eq. 2.13/2.14 + LSTM 6->16 + dense 16->3), %zu samples\n", n);
  CorrectedSample out{};
  const double t_rt = ns_per_sample(n, st, [&](const ImuSample& s) {
    rt->correct(s, out);
    g_sink = g_sink + out.gyro[2];
  });
  std::printf("  Runtime::correct (float, %s activations)  %8.1f ns/sample\n",
              nn::kFastActivations ? "fast" : "libm", t_rt);
  FloatPath<nn::ExactActivations> exact(*model);
  FloatPath<nn::FastActivations> fast(*model);
  std::printf("  float path, libm activations             %8.1f ns/sample\n", ns_per_sample(n, st, exact));
  std::printf("  float path, fast activations             %8.1f ns/sample\n", ns_per_sample(n, st, fast));
  const double t_cal = ns_per_sample(n, st, [&](const ImuSample& s) {
    rt_cal->correct(s, out);
    g_sink = g_sink + out.gyro[2];
  });
  std::printf("  calibration only (Eq. 2.13/2.14)         %8.1f ns/sample\n", t_cal);
  host::ForwardPass fwd(*model);
  const double t_host = ns_per_sample(n / 4, st, [&](const ImuSample& s) {
    host::Sample7 hs{{s.gyro[0], s.gyro[1], s.gyro[2]}, {s.accel[0], s.accel[1], s.accel[2]}, s.temp};
    double g[3], a[3];
    fwd.correct(hs, g, a);
    g_sink = g_sink + static_cast<float>(g[2]);
  });
  std::printf("  host double forward pass (libm)          %8.1f ns/sample\n", t_host);
  return 0;
}
