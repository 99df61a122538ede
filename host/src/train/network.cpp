#include "train/network.hpp"

#include <cmath>
#include <stdexcept>

#include "train/vector_activations.hpp"

namespace imucal::host::train {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using MapM = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
using MapV = Eigen::Map<VectorXd>;

std::size_t layer_param_count(const LayerSpec& s) {
  return layer_weight_count(s.type, static_cast<std::size_t>(s.in), static_cast<std::size_t>(s.out));
}

double apply_activation(Activation a, double z) {
  switch (a) {
    case Activation::kTanh: return std::tanh(z);
    case Activation::kSigmoid: return 1.0 / (1.0 + std::exp(-z));
    case Activation::kRelu: return z > 0 ? z : 0.0;
    default: return z;
  }
}

double activation_derivative_from_output(Activation a, double y) {
  switch (a) {
    case Activation::kTanh: return 1.0 - y * y;
    case Activation::kSigmoid: return y * (1.0 - y);
    case Activation::kRelu: return y > 0 ? 1.0 : 0.0;
    default: return 1.0;
  }
}

Network::Network(std::vector<LayerSpec> layers) : layers_(std::move(layers)) {
  if (layers_.empty()) throw std::invalid_argument("network without layers");
  std::size_t n = 0;
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    if (l > 0 && layers_[l].in != layers_[l - 1].out)
      throw std::invalid_argument("layer widths do not chain");
    offsets_.push_back(n);
    n += layer_param_count(layers_[l]);
  }
  params = VectorXd::Zero(static_cast<Eigen::Index>(n));
  cache_.resize(layers_.size());
}

bool Network::has_lstm() const {
  for (const auto& s : layers_) {
    if (s.type == LayerType::kLstm) return true;
  }
  return false;
}

void Network::initialise(sim::GaussianRng& rng) {
  auto glorot = [&](double* w, std::size_t count, int fan_in, int fan_out) {
    const double a = std::sqrt(6.0 / (fan_in + fan_out));
    for (std::size_t k = 0; k < count; ++k) w[k] = a * (2.0 * rng.uniform_open() - 1.0);
  };
  params.setZero();
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const LayerSpec& s = layers_[l];
    double* w = params.data() + offsets_[l];
    if (s.type == LayerType::kDense) {
      glorot(w, static_cast<std::size_t>(s.out * s.in), s.in, s.out);
    } else {
      const int H = s.out;
      glorot(w, static_cast<std::size_t>(4 * H * s.in), s.in, 4 * H);
      glorot(w + 4 * H * s.in, static_cast<std::size_t>(4 * H * H), H, 4 * H);
      double* b_ih = w + 4 * H * (s.in + H);
      for (int k = H; k < 2 * H; ++k) b_ih[k] = 1.0;  // forget gate
    }
  }
}

const MatrixXd& Network::forward(const MatrixXd& x, int T, int B, sim::GaussianRng* dropout_rng) {
  if (x.rows() != n_inputs() || x.cols() != static_cast<Eigen::Index>(T) * B) {
    throw std::invalid_argument("network input has the wrong shape");
  }
  T_ = T;
  B_ = B;
  const MatrixXd* in = &x;
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const LayerSpec& s = layers_[l];
    Cache& c = cache_[l];
    c.in = *in;
    if (s.type == LayerType::kDense) {
      const double* w = params.data() + offsets_[l];
      MapM W(const_cast<double*>(w), s.out, s.in);
      MapV b(const_cast<double*>(w) + s.out * s.in, s.out);
      c.out.noalias() = W * c.in;
      c.out.colwise() += b;
      if (s.activation != Activation::kNone) {
        c.out = c.out.unaryExpr([a = s.activation](double z) { return apply_activation(a, z); });
      }
    } else {
      lstm_forward(l, c, T, B);
    }
    if (dropout_rng != nullptr && s.dropout > 0.0) {
      const double keep = 1.0 - s.dropout;
      c.drop.resize(c.out.rows(), c.out.cols());
      for (Eigen::Index k = 0; k < c.drop.size(); ++k) {
        c.drop.data()[k] = dropout_rng->uniform_open() < keep ? 1.0 / keep : 0.0;
      }
      c.dropped = c.out.cwiseProduct(c.drop);
      in = &c.dropped;
    } else {
      c.drop.resize(0, 0);
      in = &c.out;
    }
  }
  return *in;
}

void Network::lstm_forward(std::size_t l, Cache& c, int T, int B) const {
  const LayerSpec& s = layers_[l];
  const int H = s.out, I = s.in;
  const double* w = params.data() + offsets_[l];
  MapM Wih(const_cast<double*>(w), 4 * H, I);
  MapM Whh(const_cast<double*>(w) + 4 * H * I, 4 * H, H);
  const VectorXd bias = MapV(const_cast<double*>(w) + 4 * H * (I + H), 4 * H) +
                        MapV(const_cast<double*>(w) + 4 * H * (I + H) + 4 * H, 4 * H);
  const Eigen::Index n = static_cast<Eigen::Index>(T) * B;
  c.gates.noalias() = Wih * c.in;  // input part of z for every step at once
  c.gates.colwise() += bias;
  c.cell.resize(H, n);
  c.cell_tanh.resize(H, n);
  c.out.resize(H, n);
  const bool has0 = h0_.size() > l && h0_[l].cols() == B;
  // Step t on all B windows at once: z_t += W_hh h_{t-1} (one H x B product), the gates and the
  // cell as (H x B) blocks; block rows 0..H-1 = i, H.. = f, 2H.. = g, 3H.. = o.
  for (int t = 0; t < T; ++t) {
    const Eigen::Index c0 = static_cast<Eigen::Index>(t) * B;
    auto z = c.gates.middleCols(c0, B);
    if (t > 0) {
      z.noalias() += Whh * c.out.middleCols(c0 - B, B);
    } else if (has0) {
      z.noalias() += Whh * h0_[l];
    }
    sigmoid_in_place(z.topRows(2 * H));
    tanh_in_place(z.middleRows(2 * H, H));
    sigmoid_in_place(z.bottomRows(H));
    const auto i = z.topRows(H).array(), f = z.middleRows(H, H).array(), g = z.middleRows(2 * H, H).array();
    auto cell = c.cell.middleCols(c0, B).array();
    if (t > 0) {
      cell = f * c.cell.middleCols(c0 - B, B).array() + i * g;
    } else if (has0) {
      cell = f * c0_[l].array() + i * g;
    } else {
      cell = i * g;
    }
    tanh_into(c.cell.middleCols(c0, B), c.cell_tanh.middleCols(c0, B));
    c.out.middleCols(c0, B).array() = z.bottomRows(H).array() * c.cell_tanh.middleCols(c0, B).array();
  }
}

void Network::backward(const MatrixXd& dy_in, VectorXd& grad) {
  if (grad.size() != params.size()) grad = VectorXd::Zero(params.size());
  MatrixXd& dy = dy_;
  MatrixXd& dx = dx_;
  dy = dy_in;
  for (std::size_t li = layers_.size(); li-- > 0;) {
    const LayerSpec& s = layers_[li];
    Cache& c = cache_[li];
    if (c.drop.size() > 0) dy.array() *= c.drop.array();
    if (s.type == LayerType::kDense) {
      double* w = params.data() + offsets_[li];
      double* g = grad.data() + offsets_[li];
      MapM W(w, s.out, s.in);
      MapM gW(g, s.out, s.in);
      MapV gb(g + s.out * s.in, s.out);
      if (s.activation != Activation::kNone) {
        for (Eigen::Index k = 0; k < dy.size(); ++k) {
          dy.data()[k] *= activation_derivative_from_output(s.activation, c.out.data()[k]);
        }
      }
      gW.noalias() += dy * c.in.transpose();
      gb += dy.rowwise().sum();
      if (li > 0) dx.noalias() = W.transpose() * dy;
    } else {
      lstm_backward(li, c, dy, dx, grad);
    }
    if (li > 0) dy.swap(dx);
  }
}

void Network::lstm_backward(std::size_t l, Cache& c, const MatrixXd& dh_out, MatrixXd& dx,
                            VectorXd& grad) const {
  const LayerSpec& s = layers_[l];
  const int H = s.out, I = s.in, T = T_, B = B_;
  const double* w = params.data() + offsets_[l];
  double* g = grad.data() + offsets_[l];
  MapM Wih(const_cast<double*>(w), 4 * H, I);
  MapM Whh(const_cast<double*>(w) + 4 * H * I, 4 * H, H);
  MapM gWih(g, 4 * H, I);
  MapM gWhh(g + 4 * H * I, 4 * H, H);
  MapV gbih(g + 4 * H * (I + H), 4 * H);
  MapV gbhh(g + 4 * H * (I + H) + 4 * H, 4 * H);
  const Eigen::Index n = static_cast<Eigen::Index>(T) * B;
  MatrixXd& dz = c.dz;
  dz.resize(4 * H, n);
  MatrixXd dh_next = MatrixXd::Zero(H, B);
  Eigen::ArrayXXd dc_next = Eigen::ArrayXXd::Zero(H, B), dh(H, B), dc(H, B);
  const bool has0 = h0_.size() > l && h0_[l].cols() == B;
  // Step t on all B windows at once, (H x B) blocks; dh_{t-1} = W_hh^T dz_t is one product per step.
  for (int t = T; t-- > 0;) {
    const Eigen::Index c0 = static_cast<Eigen::Index>(t) * B;
    const auto gates = c.gates.middleCols(c0, B);
    const auto i = gates.topRows(H).array(), f = gates.middleRows(H, H).array(),
               gg = gates.middleRows(2 * H, H).array(), o = gates.bottomRows(H).array();
    const auto tc = c.cell_tanh.middleCols(c0, B).array();
    dh = dh_out.middleCols(c0, B).array() + dh_next.array();
    dc = dh * o * (1.0 - tc * tc) + dc_next;
    auto dzt = dz.middleCols(c0, B);
    dzt.topRows(H).array() = dc * gg * i * (1.0 - i);
    if (t > 0) {
      dzt.middleRows(H, H).array() = dc * c.cell.middleCols(c0 - B, B).array() * f * (1.0 - f);
    } else if (has0) {
      dzt.middleRows(H, H).array() = dc * c0_[l].array() * f * (1.0 - f);
    } else {
      dzt.middleRows(H, H).setZero();  // c_0 = 0
    }
    dzt.middleRows(2 * H, H).array() = dc * i * (1.0 - gg * gg);
    dzt.bottomRows(H).array() = dh * tc * o * (1.0 - o);
    dc_next = dc * f;
    if (t > 0) dh_next.noalias() = Whh.transpose() * dzt;
  }
  // dL/dW_hh = sum_t dz_t h_{t-1}^T over every step at once (h_{-1} = h0 when carried, else 0).
  if (T > 1) gWhh.noalias() += dz.rightCols(n - B) * c.out.leftCols(n - B).transpose();
  if (has0) gWhh.noalias() += dz.leftCols(B) * h0_[l].transpose();
  gWih.noalias() += dz * c.in.transpose();
  const VectorXd db = dz.rowwise().sum();
  gbih += db;
  gbhh += db;
  if (l > 0) dx.noalias() = Wih.transpose() * dz;
}

}  // namespace imucal::host::train

namespace imucal::host::train {

void Network::set_initial_state(std::vector<MatrixXd> h, std::vector<MatrixXd> c) {
  h0_ = std::move(h);
  c0_ = std::move(c);
}

void Network::clear_initial_state() {
  h0_.clear();
  c0_.clear();
}

void Network::final_state(std::vector<MatrixXd>& h, std::vector<MatrixXd>& c) const {
  h.assign(layers_.size(), MatrixXd());
  c.assign(layers_.size(), MatrixXd());
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    if (layers_[l].type != LayerType::kLstm || cache_[l].cell.cols() < B_) continue;
    const Eigen::Index last = static_cast<Eigen::Index>(T_ - 1) * B_;
    h[l] = cache_[l].out.middleCols(last, B_);
    c[l] = cache_[l].cell.middleCols(last, B_);
  }
}

void Network::output_jacobian(int k, MatrixXd& J) const {
  if (has_lstm()) throw std::invalid_argument("output_jacobian: dense layers only");
  const Eigen::Index n = cache_.back().out.cols();
  J.setZero(n, static_cast<Eigen::Index>(params.size()));
  MatrixXd D = MatrixXd::Zero(layers_.back().out, n);
  D.row(k).setOnes();
  for (std::size_t li = layers_.size(); li-- > 0;) {
    const LayerSpec& s = layers_[li];
    const Cache& c = cache_[li];
    if (s.activation != Activation::kNone) {
      for (Eigen::Index q = 0; q < D.size(); ++q) {
        D.data()[q] *= activation_derivative_from_output(s.activation, c.out.data()[q]);
      }
    }
    const std::size_t off = offsets_[li];
    for (Eigen::Index col = 0; col < n; ++col) {
      for (int o = 0; o < s.out; ++o) {
        const double d = D(o, col);
        if (d == 0.0) continue;
        for (int i = 0; i < s.in; ++i) {
          J(col, static_cast<Eigen::Index>(off + o * s.in + i)) = d * c.in(i, col);
        }
        J(col, static_cast<Eigen::Index>(off + s.out * s.in + o)) = d;
      }
    }
    if (li > 0) {
      MapM W(const_cast<double*>(params.data()) + off, s.out, s.in);
      MatrixXd Dn = W.transpose() * D;
      D.swap(Dn);
    }
  }
}

}  // namespace imucal::host::train
