// A trained network as the runtime's model and as the model JSON: see model_export.hpp.
#include "train/model_export.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "imucal/capacity.hpp"
#include "io/channels.hpp"
#include "io/errors.hpp"
#include "model/calibration.hpp"
#include "model/model_json.hpp"

namespace imucal::host::train {

using Eigen::Index;

bool fits_runtime(const TrainResult& r, const TrainConfig& cfg, std::string* why) {
  const auto& L = r.net.layers();
  const NnDims dims{L.size(), cfg.inputs.size(), cfg.outputs.size(), 0};
  CapacityFault f;
  if (check_nn_capacity(dims, L.data(), L.size(), &f) == IMUCAL_OK) return true;
  if (why) {
    const std::string cap = std::to_string(f.capacity);
    switch (f.limit) {
      case CapacityLimit::kLayers: *why = std::to_string(f.value) + " layers > " + cap; break;
      case CapacityLimit::kInputs: *why = "more than " + cap + " inputs"; break;
      case CapacityLimit::kOutputs: *why = "more than " + cap + " outputs"; break;
      case CapacityLimit::kWidth: *why = "a layer of width " + std::to_string(f.value) + " > " + cap; break;
      default: *why = std::to_string(r.net.n_params()) + " weights > " + cap; break;
    }
  }
  return false;
}

Model to_model(const TrainResult& r, const TrainConfig& cfg) {
  std::string why;
  if (!fits_runtime(r, cfg, &why))
    throw InputError(cfg.source + ": the network exceeds the runtime's capacity: " + why);
  Model m = calibration_to_model(r.calibration);
  NnSection& nn = m.nn;
  nn.mode = cfg.mode;
  nn.n_inputs = static_cast<std::uint32_t>(cfg.inputs.size());
  nn.n_outputs = static_cast<std::uint32_t>(cfg.outputs.size());
  auto channel = [&](const std::string& s) {
    if (const std::optional<Channel> c = channel_from_name(s)) return *c;
    throw InputError(cfg.source + ": unknown channel '" + s + "'");
  };
  for (std::uint32_t i = 0; i < nn.n_inputs; ++i) {
    nn.input_channel[i] = channel(cfg.inputs[i]);
    nn.input_mean[i] = static_cast<float>(r.norm.in_mean(i));
    nn.input_std[i] = static_cast<float>(r.norm.in_std(i));
  }
  for (std::uint32_t i = 0; i < nn.n_outputs; ++i) {
    nn.output_channel[i] = channel(cfg.outputs[i]);
    nn.output_mean[i] = static_cast<float>(r.norm.out_mean(i));
    nn.output_std[i] = static_cast<float>(r.norm.out_std(i));
  }
  const auto& L = r.net.layers();
  nn.n_layers = static_cast<std::uint32_t>(L.size());
  for (std::size_t l = 0; l < L.size(); ++l) {
    nn.layers[l].type = L[l].type;
    nn.layers[l].in = static_cast<std::uint32_t>(L[l].in);
    nn.layers[l].out = static_cast<std::uint32_t>(L[l].out);
    nn.layers[l].activation = L[l].type == LayerType::kDense ? L[l].activation : Activation::kNone;
    nn.layers[l].weight_offset = static_cast<std::uint32_t>(r.net.offset(l));
  }
  nn.n_weights = static_cast<std::uint32_t>(r.net.n_params());
  for (std::size_t i = 0; i < r.net.n_params(); ++i)
    nn.weights[i] = static_cast<float>(r.net.params(static_cast<Index>(i)));
  std::snprintf(m.sensor_id, sizeof m.sensor_id, "%s", r.sensor_id.c_str());
  m.sample_rate_hz = static_cast<float>(r.rate_hz);
  return m;
}

namespace {

double json_number(double v) { return std::isfinite(v) ? v : 0.0; }

// The "nn" section of a network beyond the runtime's capacity, from the double weights.
nlohmann::json nn_json_beyond_capacity(const TrainResult& r, const TrainConfig& cfg) {
  nlohmann::json n;
  n["mode"] = nn_mode_name(cfg.mode);
  n["inputs"] = cfg.inputs;
  n["input_mean"] = numbers_json(r.norm.in_mean.data(), static_cast<std::size_t>(r.norm.in_mean.size()));
  n["input_std"] = numbers_json(r.norm.in_std.data(), static_cast<std::size_t>(r.norm.in_std.size()));
  n["outputs"] = cfg.outputs;
  n["output_mean"] = numbers_json(r.norm.out_mean.data(), static_cast<std::size_t>(r.norm.out_mean.size()));
  n["output_std"] = numbers_json(r.norm.out_std.data(), static_cast<std::size_t>(r.norm.out_std.size()));
  n["layers"] = nlohmann::json::array();
  for (std::size_t l = 0; l < r.net.layers().size(); ++l) {
    const LayerSpec& s = r.net.layers()[l];
    const auto in = static_cast<std::uint32_t>(s.in), out = static_cast<std::uint32_t>(s.out);
    n["layers"].push_back(layer_json(s.type, in, out, s.activation, r.net.params.data() + r.net.offset(l)));
  }
  return n;
}

// The "training" object: epochs, best epoch, stop reason, options, sample counts and scores.
nlohmann::json training_summary(const TrainResult& r, const TrainConfig& cfg) {
  const EpochLog last = r.history.empty() ? EpochLog{} : r.history.back();
  nlohmann::json t;
  t["epochs"] = r.history.size();
  t["best_epoch"] = r.best_epoch;
  t["stop_reason"] = r.stop_reason;
  t["optimizer"] = cfg.optimizer == Optimizer::kAdam ? "adam" : "lm";
  t["loss"] = cfg.loss == LossKind::kMse ? "mse" : "sse";
  t["target"] = cfg.target == TargetKind::kRate ? "rate" : "angle";
  t["rmse_units"] = cfg.target == TargetKind::kRate ? "output units (rad/s, m/s2)" : "rad";
  t["seed"] = cfg.seed;
  t["samples"] = {{"train", r.train_samples}, {"validation", r.validation_samples}, {"test", r.test_samples}};
  t["final_train_loss"] = json_number(last.train_loss);
  t["final_train_rmse"] = json_number(last.train_rmse);
  if (r.best_epoch > 0 && r.best_epoch <= static_cast<int>(r.history.size())) {
    const EpochLog& b = r.history[static_cast<std::size_t>(r.best_epoch - 1)];
    if (std::isfinite(b.validation_loss)) {
      t["validation_loss"] = b.validation_loss;
      t["validation_rmse"] = b.validation_rmse;
    }
  }
  if (std::isfinite(r.test_loss)) {
    t["test_loss"] = r.test_loss;
    t["test_rmse"] = r.test_rmse;
  }
  return t;
}

}  // namespace

nlohmann::json to_model_json(const TrainResult& r, const TrainConfig& cfg) {
  nlohmann::json j;
  if (fits_runtime(r, cfg)) {
    j = model_to_json(std::make_unique<Model>(to_model(r, cfg)).operator*());
  } else {
    // Same keys from the double weights; the runtime cannot load it, `imucal export` refuses it.
    auto calib_only = std::make_unique<Model>(calibration_to_model(r.calibration));
    std::snprintf(calib_only->sensor_id, sizeof calib_only->sensor_id, "%s", r.sensor_id.c_str());
    calib_only->sample_rate_hz = static_cast<float>(r.rate_hz);
    j = model_to_json(*calib_only);
    j["nn"] = nn_json_beyond_capacity(r, cfg);
  }
  j["training"] = training_summary(r, cfg);
  return j;
}

}  // namespace imucal::host::train
