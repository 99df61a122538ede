// Training time per epoch (printed, not a timed test; docs/training.md):
//   1. LSTM 3->16 + dense 16->3 (Adam, BPTT over 1000-sample windows, mini-batches of 32) on the
//      step-rates scenario (thesis 5.3.4), full length by default;
//   2. the thesis's 60-neuron FNN 3->60->3 (tanh) with Levenberg-Marquardt (5.3.3) on step-rates
//      shortened to about the thesis's 24000 training points.
// Build: cmake --build build --target train_bench; run: build/bin/train_bench [duration_scale 1] [epochs 2]
//
// `build/bin/train_bench lstm7 [epochs 4]`: the PyTorch pair row (bench/train_peer.py does the same
// work in torch): the example network of docs/training.md, LSTM 7->16 + dense 16->3, on the first
// 265,000 samples of step-rates (265 windows of 1000 samples, batches of 32: 8 x 32 + 9), MSE, Adam,
// shuffled, split [1] (no validation pass: the epoch is the training pass only). The first epoch is a
// warm-up; prints the median and best wall-clock seconds per epoch of the others, the same in CPU
// seconds (std::clock: the trainer is one thread), and the lines "lstm7_seconds_per_epoch S" and
// "lstm7_cpu_seconds_per_epoch S" (the medians) for the pair script.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <nlohmann/json.hpp>
#include <utility>

#include "sim/simulate.hpp"
#include "train/trainer.hpp"

using namespace imucal::host;
using nlohmann::json;

namespace {

void bench(const char* name, const json& cfg_json, const Recording& rec) {
  const train::TrainConfig cfg = train::parse_train_config(cfg_json, "bench");
  std::vector<double> seconds;
  auto last = std::chrono::steady_clock::now();
  train::TrainHooks hooks;
  hooks.on_epoch = [&](const train::EpochLog&) {
    const auto now = std::chrono::steady_clock::now();
    seconds.push_back(std::chrono::duration<double>(now - last).count());
    last = now;
  };
  const train::TrainResult r = train::train_network(cfg, {rec}, hooks);
  double best = 1e300, sum = 0;
  for (double s : seconds) {
    best = std::min(best, s);
    sum += s;
  }
  std::printf(
      "%-34s %8zu train samples, %zu params: %.3f s/epoch (mean of %zu, best %.3f; incl. validation pass), "
      "last train loss %.4g\n",
      name, r.train_samples, r.net.n_params(), sum / static_cast<double>(seconds.size()), seconds.size(),
      best, r.history.back().train_loss);
}

// The first n samples of rec (every column, the line numbers).
Recording first_samples(Recording rec, std::size_t n) {
  for (auto& [name, v] : rec.numeric) v.resize(std::min(n, v.size()));
  for (auto& [name, v] : rec.text) v.resize(std::min(n, v.size()));
  if (rec.line.size() > n) {
    RowLines kept;
    for (std::size_t i = 0; i < n; ++i) kept.push_back(rec.line[i]);
    rec.line = kept;
  }
  return rec;
}

int lstm7_row(int epochs) {
  constexpr std::size_t kSamples = 265000;
  sim::ScenarioOptions o;
  o.duration_scale = 0.25;  // ~330,000 samples at 200 Hz; the first 265,000 are kept
  const Recording full = sim::simulate(sim::xsens_mti_g710(), "step-rates", 1, o);
  if (full.rows() < kSamples) {
    std::fprintf(stderr, "train_bench: step-rates at scale 0.25 has %zu samples, fewer than %zu\n",
                 full.rows(), kSamples);
    return 1;
  }
  const Recording rec = first_samples(full, kSamples);
  const json c = {
      {"data", {{"train", {"step-rates"}}}},
      {"calibration", "none"},
      {"target", {{"kind", "rate"}, {"columns", {"true_gx", "true_gy", "true_gz"}}}},
      {"model",
       {{"inputs", {"gx", "gy", "gz", "ax", "ay", "az", "temp"}},
        {"outputs", {"gx", "gy", "gz"}},
        {"mode", "residual"},
        {"layers", json::array({{{"type", "lstm"}, {"hidden_size", 16}}, {{"type", "dense"}, {"out", 3}}})}}},
      {"training",
       {{"optimizer", "adam"},
        {"max_epochs", std::max(epochs, 2)},
        {"mini_batch_size", 32},
        {"sequence_length", 1000},
        {"initial_learn_rate", 0.003},
        {"split", {1.0}},
        {"validation_patience", 0},
        {"seed", 1}}}};
  const train::TrainConfig cfg = train::parse_train_config(c, "bench");
  std::vector<double> wall, cpu;
  auto last = std::chrono::steady_clock::now();
  std::clock_t last_cpu = std::clock();
  train::TrainHooks hooks;
  hooks.on_epoch = [&](const train::EpochLog&) {
    const auto now = std::chrono::steady_clock::now();
    const std::clock_t now_cpu = std::clock();
    wall.push_back(std::chrono::duration<double>(now - last).count());
    cpu.push_back(static_cast<double>(now_cpu - last_cpu) / CLOCKS_PER_SEC);
    last = now;
    last_cpu = now_cpu;
  };
  const train::TrainResult r = train::train_network(cfg, {rec}, hooks);
  const auto median_after_warmup = [](std::vector<double> v) {  // the first epoch warms up
    v.erase(v.begin());
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return std::pair<double, double>{v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]), v.front()};
  };
  const auto [median, best] = median_after_warmup(wall);
  const auto [cpu_median, cpu_best] = median_after_warmup(cpu);
  std::printf(
      "lstm 7->16->3 adam, 265 windows     %8zu train samples, %zu params: %.3f s/epoch (median of %zu after "
      "a "
      "warm-up epoch, best %.3f; training pass only; CPU %.3f s/epoch, best %.3f), last train loss %.4g\n",
      r.train_samples, r.net.n_params(), median, wall.size() - 1, best, cpu_median, cpu_best,
      r.history.back().train_loss);
  std::printf("lstm7_seconds_per_epoch %.6f\nlstm7_cpu_seconds_per_epoch %.6f\n", median, cpu_median);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "lstm7") == 0) return lstm7_row(argc > 2 ? std::atoi(argv[2]) : 4);
  const double scale = argc > 1 ? std::atof(argv[1]) : 1.0;
  const int epochs = argc > 2 ? std::atoi(argv[2]) : 2;
  const json base = {{"data", {{"train", {"step-rates"}}}},
                     {"calibration", "none"},
                     {"target", {{"kind", "rate"}, {"columns", {"true_gx", "true_gy", "true_gz"}}}}};
  {
    sim::ScenarioOptions o;
    o.duration_scale = scale;
    const Recording rec = sim::simulate(sim::xsens_mti_g710(), "step-rates", 1, o);
    json c = base;
    c["model"] = {
        {"inputs", {"gx", "gy", "gz"}},
        {"outputs", {"gx", "gy", "gz"}},
        {"mode", "replace"},
        {"layers", json::array({{{"type", "lstm"}, {"hidden_size", 16}}, {{"type", "dense"}, {"out", 3}}})}};
    c["training"] = {{"optimizer", "adam"},         {"max_epochs", epochs},
                     {"mini_batch_size", 32},       {"sequence_length", 1000},
                     {"initial_learn_rate", 0.003}, {"split", {0.8, 0.2}},
                     {"validation_patience", 0},    {"seed", 1}};
    bench("lstm 3->16->3 adam, step-rates", c, rec);
  }
  {
    sim::ScenarioOptions o;
    o.duration_scale = 0.025 * scale;  // 60 holds of 3 s: ~40000 samples, 60 % train ~ 24000
    const Recording rec = sim::simulate(sim::xsens_mti_g710(), "step-rates", 1, o);
    json c = base;
    c["model"] = {{"inputs", {"gx", "gy", "gz"}},
                  {"outputs", {"gx", "gy", "gz"}},
                  {"mode", "replace"},
                  {"layers", json::array({{{"type", "dense"}, {"out", 60}, {"activation", "tanh"}},
                                          {{"type", "dense"}, {"out", 3}}})}};
    c["training"] = {{"optimizer", "lm"},
                     {"max_epochs", epochs},
                     {"split", {0.6, 0.2, 0.2}},
                     {"validation_patience", 0},
                     {"seed", 1}};
    bench("fnn 3->60->3 levenberg-marquardt", c, rec);
  }
  return 0;
}
