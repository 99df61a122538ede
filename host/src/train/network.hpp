// The trainer's differentiable network, in double precision: layers in list order, forward and
// backward (backpropagation, and through time for LSTM layers, thesis 4.4.2), over a batch of B
// windows of T samples. A layer's activations are one matrix (features x T*B), column t*B + b for
// step t of window b, so a dense layer is one matrix product and an LSTM layer walks t.
//   dense (torch nn.Linear):   y = act(W x + b),  W out x in;  act in {none, tanh, sigmoid, relu}
//   lstm  (torch nn.LSTM, Eq. 4.1-4.6 with the tanh candidate of ERRATA):
//     z = W_ih x_t + W_hh h_{t-1} + b_ih + b_hh        (4H rows, gate order i, f, g, o)
//     i = sig(z_i), f = sig(z_f), g = tanh(z_g), o = sig(z_o)
//     c_t = f c_{t-1} + i g,  h_t = o tanh(c_t),       h_0 = c_0 = 0 at every window start
// An LSTM step runs on all B windows at once: one (4H x H)(H x B) product, the gates and the cell as
// (H x B) blocks with the vectorised activations of vector_activations.hpp (absolute error <= 4e-16
// against std::tanh); BPTT's dL/dW_hh is one product over all steps after the backward walk.
// Dropout (training only, inverted: kept units scaled by 1/(1-p)) on a layer's output.
// Parameters are one flat vector in the blob's order (blob_layout.hpp): per layer, dense W then b;
// lstm W_ih, W_hh, b_ih, b_hh; all row-major. Unitless (the network sees z-scored values).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "imucal/blob_layout.hpp"
#include "sim/gaussian_rng.hpp"

namespace imucal::host::train {

struct LayerSpec {
  LayerType type = LayerType::kDense;
  int in = 0;
  int out = 0;                                // dense: outputs; lstm: hidden size H
  Activation activation = Activation::kNone;  // dense only
  double dropout = 0.0;                       // probability of zeroing an output unit while training
};

std::size_t layer_param_count(const LayerSpec& s);

class Network {
 public:
  Network() = default;
  explicit Network(std::vector<LayerSpec> layers);

  const std::vector<LayerSpec>& layers() const { return layers_; }
  std::size_t n_params() const { return static_cast<std::size_t>(params.size()); }
  std::size_t offset(std::size_t layer) const { return offsets_[layer]; }
  int n_inputs() const { return layers_.front().in; }
  int n_outputs() const { return layers_.back().out; }
  bool has_lstm() const;

  // Glorot-uniform weights, zero biases, LSTM forget-gate bias 1 (MATLAB's defaults).
  void initialise(sim::GaussianRng& rng);

  // x: n_inputs x (T*B). Returns n_outputs x (T*B). With dropout_rng the layers' dropout is
  // applied (training); without, it is off (inference, validation, gradient checks).
  // Caches what backward() needs.
  const Eigen::MatrixXd& forward(const Eigen::MatrixXd& x, int T, int B,
                                 sim::GaussianRng* dropout_rng = nullptr);
  // dy: dL/dy of the last forward(), same shape. Adds dL/dparams to grad (size n_params()).
  void backward(const Eigen::MatrixXd& dy, Eigen::VectorXd& grad);
  // Dense-only networks, after forward() without dropout: J (N x n_params) with
  // J(n, p) = d y_k(n) / d params(p), each sample's own Jacobian row (for Levenberg-Marquardt).
  void output_jacobian(int k, Eigen::MatrixXd& J) const;

  // Stateful training (truncated BPTT across windows): the LSTM layers' (h, c) at the first step
  // of the next forward(), per layer H x B (layers that are not LSTM: empty). No gradient flows
  // into them. clear_initial_state(): zero state again.
  void set_initial_state(std::vector<Eigen::MatrixXd> h, std::vector<Eigen::MatrixXd> c);
  void clear_initial_state();
  // (h, c) after the last step of the last forward(), per layer (empty for dense layers).
  void final_state(std::vector<Eigen::MatrixXd>& h, std::vector<Eigen::MatrixXd>& c) const;

  Eigen::VectorXd params;

 private:
  struct Cache {
    Eigen::MatrixXd in;         // the layer's input (after the previous layer's dropout)
    Eigen::MatrixXd out;        // output before dropout
    Eigen::MatrixXd gates;      // lstm: activated gates i f g o (4H x T*B)
    Eigen::MatrixXd cell;       // lstm: c_t (H x T*B)
    Eigen::MatrixXd cell_tanh;  // lstm: tanh(c_t) (H x T*B)
    Eigen::MatrixXd dz;         // lstm, backward: dL/dz (4H x T*B), kept to reuse its memory
    Eigen::MatrixXd drop;       // dropout mask x 1/(1-p), empty when off
    Eigen::MatrixXd dropped;    // out with dropout applied (next layer's input)
  };
  void lstm_forward(std::size_t l, Cache& c, int T, int B) const;
  void lstm_backward(std::size_t l, Cache& c, const Eigen::MatrixXd& dh, Eigen::MatrixXd& dx,
                     Eigen::VectorXd& grad) const;

  std::vector<LayerSpec> layers_;
  std::vector<std::size_t> offsets_;
  std::vector<Cache> cache_;
  std::vector<Eigen::MatrixXd> h0_, c0_;
  Eigen::MatrixXd dy_, dx_;  // backward()'s buffers, kept to reuse their memory
  int T_ = 0, B_ = 0;
};

double apply_activation(Activation a, double z);
// Derivative expressed through the activation's output y = act(z).
double activation_derivative_from_output(Activation a, double y);

}  // namespace imucal::host::train
