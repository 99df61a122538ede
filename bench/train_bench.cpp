// Training time per epoch (printed, not a timed test; docs/training.md):
//   1. LSTM 3->16 + dense 16->3 (Adam, BPTT over 1000-sample windows, mini-batches of 32) on the
//      step-rates scenario (thesis 5.3.4), full length by default;
//   2. the thesis's 60-neuron FNN 3->60->3 (tanh) with Levenberg-Marquardt (5.3.3) on step-rates
//      shortened to about the thesis's 24000 training points.
// Build: cmake --build build --target train_bench; run: build/bin/train_bench [duration_scale 1] [epochs 2]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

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

}  // namespace

int main(int argc, char** argv) {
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
