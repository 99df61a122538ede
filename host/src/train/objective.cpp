// The training objective (batches, loss, residuals, evaluation): see objective.hpp.
#include "train/objective.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/errors.hpp"
#include "train/batch_order.hpp"

namespace imucal::host::train {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kAngleWindowsPerLmBatch = 16;

std::size_t samples_of(const std::vector<Window>& w) {
  std::size_t n = 0;
  for (const auto& x : w) n += static_cast<std::size_t>(x.len);
  return n;
}

}  // namespace

TrainingObjective::TrainingObjective(const TrainConfig& cfg, const std::vector<Recording>& recs,
                                     const Calibration& cal, const Network& net)
    : cfg_(cfg) {
  for (const auto& rec : recs) series_.push_back(build_series(rec, cal, cfg));
  const bool sequential = net.has_lstm() || cfg.target == TargetKind::kAngle;
  T_ = sequential ? cfg.sequence_length : 1;
  stateful_ = cfg.stateful && net.has_lstm();
  windows_ = split_windows(series_, cfg.split, T_, cfg.split_blocks);
  if (cfg.sample_stride > 1) {
    // Dense-only, rate target (config.cpp checks): windows are single samples, so thinning them
    // thins the data; neighbouring samples at 200 Hz carry nearly the same deterministic error.
    for (auto& part : windows_.part) {
      std::vector<Window> kept;
      for (std::size_t k = 0; k < part.size(); k += static_cast<std::size_t>(cfg.sample_stride))
        kept.push_back(part[k]);
      part = std::move(kept);
    }
  }
  if (windows_.part[0].empty()) throw InputError(cfg.source + ": the training part is empty");
  norm_ = fit_normalisation(series_, windows_.part[0], cfg);
  order_ = windows_.part[0];
}

std::size_t TrainingObjective::samples(Part p) const {
  return samples_of(windows_.part[static_cast<int>(p)]);
}

void TrainingObjective::shuffle(sim::GaussianRng& rng) {
  for (std::size_t i = order_.size(); i > 1; --i) {
    const std::size_t j = static_cast<std::size_t>(rng.uniform_open() * static_cast<double>(i));
    std::swap(order_[i - 1], order_[std::min(j, i - 1)]);
  }
}

void TrainingObjective::for_each_batch(Network& net, const std::vector<Window>& w, std::size_t B,
                                       const BatchVisitor& visit) const {
  net.clear_initial_state();
  if (stateful_) {
    const Streams st = make_streams(w, B);
    for (std::size_t k = 0; k < st.batches.size(); ++k) {
      if (k > 0) carry_state(net, st.reset[k]);
      const std::vector<Window>& windows = st.batches[k];
      visit(k, st.batches.size(), make_batch(series_, windows, 0, windows.size(), T_, norm_, cfg_));
    }
  } else {
    const std::size_t n = (w.size() + B - 1) / B;
    for (std::size_t k = 0; k < n; ++k) {
      visit(k, n, make_batch(series_, w, k * B, std::min(B, w.size() - k * B), T_, norm_, cfg_));
    }
  }
  net.clear_initial_state();
}

void TrainingObjective::for_each_training_batch(Network& net, std::size_t windows_per_batch,
                                                const BatchVisitor& visit) {
  for_each_batch(net, order_, windows_per_batch, visit);
}

// Forward a batch; loss (in z units, or rad for the angle), physical squared error; optional dy.
LossValue TrainingObjective::batch_loss(Network& net, const Batch& b, sim::GaussianRng* dropout, MatrixXd* dy,
                                        double* phys_sq, VectorXd* phys_sq_outputs) const {
  const MatrixXd& y = net.forward(b.x, b.T, b.B, dropout);
  if (cfg_.target == TargetKind::kRate) {
    const LossValue v = masked_loss(cfg_.loss, y, b.target, b.mask, dy);
    const MatrixXd e = ((y - b.target).array().colwise() * norm_.out_std.array()).matrix();
    const VectorXd rows = (e.array().square().rowwise() * b.mask.transpose().array()).rowwise().sum();
    *phys_sq = rows.sum();
    if (phys_sq_outputs) *phys_sq_outputs = rows;
    return v;
  }
  const bool residual = cfg_.mode == NnMode::kResidual;
  const VectorXd rate = physical_rate(y, b, norm_.out_mean(0), norm_.out_std(0), residual);
  VectorXd dr;
  const LossValue v = angle_loss(cfg_.loss, rate, b.dt, b.theta, b.mask, b.T, b.B, dy ? &dr : nullptr);
  if (dy) {
    *dy = MatrixXd::Zero(y.rows(), y.cols());
    dy->row(0) = norm_.out_std(0) * dr.transpose();
  }
  *phys_sq = v.sum_sq;
  if (phys_sq_outputs) *phys_sq_outputs = VectorXd::Constant(1, v.sum_sq);  // the one output (angle)
  return v;
}

LossValue TrainingObjective::loss_and_gradient(Network& net, const Batch& b, sim::GaussianRng* dropout,
                                               VectorXd& grad, double* phys_sq, VectorXd* phys_sq_outputs) {
  const LossValue v = batch_loss(net, b, dropout, &dy_, phys_sq, phys_sq_outputs);
  if (v.weight <= 0) return v;
  grad.setZero();
  net.backward(dy_, grad);
  return v;
}

const std::vector<Batch>& TrainingObjective::fixed_batches() {
  if (!fixed_.empty()) return fixed_;
  const std::vector<Window>& w = windows_.part[0];
  if (cfg_.target == TargetKind::kRate) {
    fixed_.push_back(make_batch(series_, w, 0, w.size(), 1, norm_, cfg_));  // every sample in one batch
  } else {
    for (std::size_t k = 0; k < w.size(); k += kAngleWindowsPerLmBatch) {
      const std::size_t n = std::min(kAngleWindowsPerLmBatch, w.size() - k);
      fixed_.push_back(make_batch(series_, w, k, n, T_, norm_, cfg_));
    }
  }
  return fixed_;
}

void TrainingObjective::residuals(Network& net, Index block, const ResidualVisitor& visit) {
  const std::vector<Batch>& b = fixed_batches();
  if (cfg_.target == TargetKind::kRate) {
    rate_residuals(net, b.front().x, b.front().target, b.front().mask, block, visit);
  } else {
    angle_residuals(net, b, norm_.out_mean(0), norm_.out_std(0), cfg_.mode == NnMode::kResidual, visit);
  }
}

double TrainingObjective::sse(Network& net) {
  const std::vector<Batch>& b = fixed_batches();
  if (cfg_.target == TargetKind::kRate) {
    return network_sse(net, b.front().x, b.front().target, b.front().mask);
  }
  return angle_sse(net, b, norm_.out_mean(0), norm_.out_std(0), cfg_.mode == NnMode::kResidual);
}

double TrainingObjective::residual_weight() {
  const std::vector<Batch>& batches = fixed_batches();
  if (cfg_.target == TargetKind::kRate) {
    return batches.front().mask.sum() * static_cast<double>(batches.front().target.rows());
  }
  double weight = 0.0;
  for (const Batch& b : batches) weight += b.mask.sum();
  return weight;
}

std::pair<double, double> TrainingObjective::evaluate(Network& net, Part p,
                                                      std::vector<double>* rmse_outputs) {
  const std::vector<Window>& w = windows_.part[static_cast<int>(p)];
  if (rmse_outputs) rmse_outputs->clear();
  if (w.empty()) return {kNaN, kNaN};
  const std::size_t mb = static_cast<std::size_t>(cfg_.mini_batch_size);
  const std::size_t B = stateful_ ? std::max<std::size_t>(mb, 1)  // streams as in training
                        : T_ == 1 ? 8192                          // single samples
                                  : std::max<std::size_t>(mb, 16);
  double sq = 0.0, phys = 0.0, weight = 0.0, mask = 0.0;
  VectorXd rows, batch_rows;
  for_each_batch(net, w, B, [&](std::size_t, std::size_t, const Batch& b) {
    double p = 0.0;
    const LossValue v = batch_loss(net, b, nullptr, nullptr, &p, &batch_rows);
    sq += v.sum_sq;
    weight += v.weight;
    phys += p;
    mask += b.mask.sum();
    if (rows.size() == 0) rows = VectorXd::Zero(batch_rows.size());
    rows += batch_rows;
  });
  const double loss = cfg_.loss == LossKind::kMse ? (weight > 0 ? sq / weight : kNaN) : sq;
  if (rmse_outputs) {
    for (Index k = 0; k < rows.size(); ++k)
      rmse_outputs->push_back(mask > 0 ? std::sqrt(rows(k) / mask) : kNaN);
  }
  return {loss, weight > 0 ? std::sqrt(phys / weight) : kNaN};
}

}  // namespace imucal::host::train
