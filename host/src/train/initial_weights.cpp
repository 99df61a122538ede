// The starting weights of a training run: see initial_weights.hpp.
#include "train/initial_weights.hpp"

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "imucal/model.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "model/model_json.hpp"
#include "sim/gaussian_rng.hpp"

namespace imucal::host::train {

using Eigen::Index;

namespace {

std::vector<LayerSpec> layer_specs(const TrainConfig& cfg) {
  std::vector<LayerSpec> specs;
  int width = static_cast<int>(cfg.inputs.size());
  for (std::size_t l = 0; l < cfg.layers.size(); ++l) {
    const LayerConfig& c = cfg.layers[l];
    const bool last = l + 1 == cfg.layers.size();
    const double p = c.dropout >= 0 ? c.dropout : (last ? 0.0 : cfg.dropout);
    specs.push_back({c.type, width, c.size, c.activation, p});
    width = c.size;
  }
  return specs;
}

}  // namespace

Network initial_network(const TrainConfig& cfg) {
  Network net(layer_specs(cfg));
  sim::GaussianRng init_rng(cfg.seed, 1);
  net.initialise(init_rng);
  if (cfg.mode == NnMode::kResidual && cfg.layers.back().type == LayerType::kDense) {
    // Start at the classical correction: the last layer's weights are small, its bias zero.
    const std::size_t off = net.offset(net.layers().size() - 1);
    const auto& last = net.layers().back();
    net.params.segment(static_cast<Index>(off), last.in * last.out + last.out) *= 0.1;
  }
  return net;
}

void load_init_from(const TrainConfig& cfg, Network& net, Normalisation& z) {
  const std::string path = resolve_path(cfg, cfg.init_from);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range (a number beyond a double)
    throw InputError(path + ": not valid JSON (" + e.what() + ")");
  }
  const auto m = std::make_unique<Model>(model_from_json(j, path));
  const NnSection& nn = m->nn;
  const auto& layers = net.layers();
  bool same = nn.mode != NnMode::kNone && nn.n_layers == layers.size() &&
              nn.n_inputs == static_cast<std::uint32_t>(net.n_inputs()) &&
              nn.n_outputs == static_cast<std::uint32_t>(net.n_outputs());
  for (std::size_t l = 0; same && l < layers.size(); ++l) {
    const NnLayerDesc& d = nn.layers[l];
    same = d.type == layers[l].type && d.in == static_cast<std::uint32_t>(layers[l].in) &&
           d.out == static_cast<std::uint32_t>(layers[l].out) &&
           (d.type == LayerType::kLstm || d.activation == layers[l].activation);
  }
  if (!same)
    throw InputError(cfg.source + ": 'training.init_from' " + path +
                     " has a different network than model.layers");
  if ((nn.mode == NnMode::kResidual) != (cfg.mode == NnMode::kResidual)) {
    throw InputError(cfg.source + ": 'training.init_from' " + path + " has a different model.mode");
  }
  for (std::size_t i = 0; i < net.n_params(); ++i) net.params(static_cast<Index>(i)) = nn.weights[i];
  for (std::uint32_t i = 0; i < nn.n_inputs; ++i) {
    z.in_mean(i) = nn.input_mean[i];
    z.in_std(i) = nn.input_std[i];
  }
  for (std::uint32_t i = 0; i < nn.n_outputs; ++i) {
    z.out_mean(i) = nn.output_mean[i];
    z.out_std(i) = nn.output_std[i];
  }
}

}  // namespace imucal::host::train
