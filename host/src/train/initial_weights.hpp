// The weights a training run starts from: the network of model.layers (dropout: the layer's own,
// else training.dropout on hidden layers) with Glorot-uniform weights drawn from GaussianRng stream
// 1 of training.seed (network.hpp); a residual net ending in a dense layer starts near the classical
// correction (that layer's weights x 0.1, bias 0). training.init_from replaces the weights and the
// normalisation by those of a model JSON with the same network and mode.
#pragma once

#include "train/config.hpp"
#include "train/dataset.hpp"
#include "train/network.hpp"

namespace imucal::host::train {

Network initial_network(const TrainConfig& cfg);

// Throws InputError when the file is not a model JSON of the same network and mode.
void load_init_from(const TrainConfig& cfg, Network& net, Normalisation& z);

}  // namespace imucal::host::train
