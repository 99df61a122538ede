#include "train/trainer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

#include "imucal/capacity.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "model/model_json.hpp"
#include "train/adam.hpp"
#include "train/levenberg_marquardt.hpp"

namespace imucal::host::train {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Accum {
  double loss_sum = 0.0, sq = 0.0, weight = 0.0;
  int batches = 0;
};

// Forward a batch; loss (in z units, or rad for the angle), physical squared error; optional dy.
LossValue batch_loss(Network& net, const Batch& b, const Normalisation& z, const TrainConfig& cfg,
                     sim::GaussianRng* dropout, MatrixXd* dy, double* phys_sq) {
  const MatrixXd& y = net.forward(b.x, b.T, b.B, dropout);
  if (cfg.target == TargetKind::kRate) {
    const LossValue v = masked_loss(cfg.loss, y, b.target, b.mask, dy);
    const MatrixXd e = ((y - b.target).array().colwise() * z.out_std.array()).matrix();
    *phys_sq = (e.array().square().rowwise() * b.mask.transpose().array()).sum();
    return v;
  }
  VectorXd rate = (z.out_mean(0) + z.out_std(0) * y.row(0).array()).matrix().transpose();
  if (cfg.mode == NnMode::kResidual) rate += b.base.row(0).transpose();
  VectorXd dr;
  const LossValue v = angle_loss(cfg.loss, rate, b.dt, b.theta, b.mask, b.T, b.B, dy ? &dr : nullptr);
  if (dy) {
    *dy = MatrixXd::Zero(y.rows(), y.cols());
    dy->row(0) = z.out_std(0) * dr.transpose();
  }
  *phys_sq = v.sum_sq;
  return v;
}

// Stateful order: the windows (in time order) dealt into B contiguous streams; batch k holds the
// k-th window of every stream (an empty window where a stream is shorter). reset[k][j]: stream j's
// state starts from zero at batch k (first batch, or its window does not continue the previous).
struct Streams {
  std::vector<std::vector<Window>> batches;
  std::vector<std::vector<bool>> reset;
};

Streams make_streams(const std::vector<Window>& w, std::size_t B) {
  Streams s;
  B = std::max<std::size_t>(1, std::min(B, w.size()));
  const std::size_t n = w.size(), steps = (n + B - 1) / B;
  for (std::size_t k = 0; k < steps; ++k) {
    std::vector<Window> batch(B);
    std::vector<bool> reset(B, true);
    for (std::size_t j = 0; j < B; ++j) {
      const std::size_t a = j * n / B, e = (j + 1) * n / B;
      if (a + k >= e) {
        batch[j] = Window{w.front().series, 0, 0};
        continue;
      }
      batch[j] = w[a + k];
      if (k > 0 && a + k - 1 < e) {
        const Window& p = w[a + k - 1];
        reset[j] = !(p.series == batch[j].series && p.start + p.len == batch[j].start);
      }
    }
    s.batches.push_back(std::move(batch));
    s.reset.push_back(std::move(reset));
  }
  return s;
}

// Carries the network's final state into the next batch, zeroing the columns that reset.
void carry_state(Network& net, const std::vector<bool>& reset) {
  std::vector<MatrixXd> h, c;
  net.final_state(h, c);
  for (std::size_t l = 0; l < h.size(); ++l) {
    for (std::size_t j = 0; j < reset.size(); ++j) {
      if (reset[j] && h[l].size() > 0) {
        h[l].col(static_cast<Index>(j)).setZero();
        c[l].col(static_cast<Index>(j)).setZero();
      }
    }
  }
  net.set_initial_state(std::move(h), std::move(c));
}

// Loss and RMSE over windows (no dropout), in batches.
std::pair<double, double> evaluate(Network& net, const std::vector<Series>& series, const std::vector<Window>& w,
                                   int T, const Normalisation& z, const TrainConfig& cfg) {
  if (w.empty()) return {kNaN, kNaN};
  double sq = 0.0, phys = 0.0, weight = 0.0;
  if (cfg.stateful && net.has_lstm()) {
    const Streams st = make_streams(w, static_cast<std::size_t>(std::max(cfg.mini_batch_size, 1)));
    net.clear_initial_state();
    for (std::size_t k = 0; k < st.batches.size(); ++k) {
      if (k > 0) carry_state(net, st.reset[k]);
      const Batch b = make_batch(series, st.batches[k], 0, st.batches[k].size(), T, z, cfg);
      double p = 0.0;
      const LossValue v = batch_loss(net, b, z, cfg, nullptr, nullptr, &p);
      sq += v.sum_sq;
      weight += v.weight;
      phys += p;
    }
    net.clear_initial_state();
    const double loss = cfg.loss == LossKind::kMse ? (weight > 0 ? sq / weight : kNaN) : sq;
    return {loss, weight > 0 ? std::sqrt(phys / weight) : kNaN};
  }
  const std::size_t step = T == 1 ? 8192 : static_cast<std::size_t>(std::max(cfg.mini_batch_size, 16));
  for (std::size_t k = 0; k < w.size(); k += step) {
    const std::size_t n = std::min(step, w.size() - k);
    const Batch b = make_batch(series, w, k, n, T, z, cfg);
    double p = 0.0;
    const LossValue v = batch_loss(net, b, z, cfg, nullptr, nullptr, &p);
    sq += v.sum_sq;
    weight += v.weight;
    phys += p;
  }
  const double loss = cfg.loss == LossKind::kMse ? (weight > 0 ? sq / weight : kNaN) : sq;
  return {loss, weight > 0 ? std::sqrt(phys / weight) : kNaN};
}

std::size_t samples_of(const std::vector<Window>& w) {
  std::size_t n = 0;
  for (const auto& x : w) n += static_cast<std::size_t>(x.len);
  return n;
}

void draw_progress(std::FILE* f, int epoch, int max_epochs, std::size_t done, std::size_t total, double loss) {
  if (f == nullptr) return;
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  std::fprintf(f, "\repoch %*d/%d [", static_cast<int>(std::to_string(max_epochs).size()), epoch, max_epochs);
  for (int i = 0; i < width; ++i) std::fputc(i < filled ? '#' : '.', f);
  std::fprintf(f, "] loss %.4g ", loss);
  std::fflush(f);
}

void load_initial(const TrainConfig& cfg, Network& net, Normalisation& z) {
  const std::string path = resolve_path(cfg, cfg.init_from);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::parse_error& e) {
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
  if (!same) throw InputError(cfg.source + ": 'training.init_from' " + path + " has a different network than model.layers");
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

TrainResult train_network(const TrainConfig& cfg, const std::vector<Recording>& recs, const TrainHooks& hooks) {
  if (recs.empty()) throw InputError(cfg.source + ": 'data.train' names no recordings");
  TrainResult r;
  // Calibration.
  if (cfg.calibration == "none") {
    r.calibration = Calibration{};
  } else if (cfg.calibration == "fit") {
    r.calibration = fit_truth_calibration(recs, cfg.source);
  } else {
    r.calibration = read_calibration(resolve_path(cfg, cfg.calibration));
  }
  const auto& meta = recs.front().metadata;
  if (meta.count("sensor_id")) r.sensor_id = meta.at("sensor_id");
  else r.sensor_id = r.calibration.sensor_id;
  if (cfg.rate_hz > 0) r.rate_hz = cfg.rate_hz;
  else if (meta.count("rate_hz")) r.rate_hz = std::stod(meta.at("rate_hz"));
  r.calibration.sensor_id = r.sensor_id;
  r.calibration.rate_hz = r.rate_hz;

  std::vector<Series> series;
  for (const auto& rec : recs) series.push_back(build_series(rec, r.calibration, cfg));
  if (r.rate_hz <= 0) {
    const VectorXd& dt = series.front().dt;
    if (dt.size() > 1) r.rate_hz = (dt.size() - 1) / dt.tail(dt.size() - 1).sum();
  }

  r.net = Network(layer_specs(cfg));
  const bool sequential = r.net.has_lstm() || cfg.target == TargetKind::kAngle;
  const int T = sequential ? cfg.sequence_length : 1;
  Windows w = split_windows(series, cfg.split, T, cfg.split_blocks);
  if (cfg.sample_stride > 1) {
    // Dense-only, rate target (config.cpp checks): windows are single samples, so thinning them
    // thins the data; neighbouring samples at 200 Hz carry nearly the same deterministic error.
    for (auto& part : w.part) {
      std::vector<Window> kept;
      for (std::size_t k = 0; k < part.size(); k += static_cast<std::size_t>(cfg.sample_stride)) kept.push_back(part[k]);
      part = std::move(kept);
    }
  }
  if (w.part[0].empty()) throw InputError(cfg.source + ": the training part is empty");
  r.train_samples = samples_of(w.part[0]);
  r.validation_samples = samples_of(w.part[1]);
  r.test_samples = samples_of(w.part[2]);
  r.norm = fit_normalisation(series, w.part[0], cfg);

  sim::GaussianRng init_rng(cfg.seed, 1), shuffle_rng(cfg.seed, 2), dropout_rng(cfg.seed, 3);
  r.net.initialise(init_rng);
  if (cfg.mode == NnMode::kResidual && cfg.layers.back().type == LayerType::kDense) {
    // Start at the classical correction: the last layer's weights are small, its bias zero.
    const std::size_t off = r.net.offset(r.net.layers().size() - 1);
    const auto& last = r.net.layers().back();
    r.net.params.segment(static_cast<Index>(off), last.in * last.out + last.out) *= 0.1;
  }
  if (!cfg.init_from.empty()) load_initial(cfg, r.net, r.norm);

  const bool have_val = !w.part[1].empty();
  const bool early = have_val && cfg.validation_patience > 0;
  VectorXd best = r.net.params;
  double best_val = std::numeric_limits<double>::infinity();
  if (have_val) best_val = evaluate(r.net, series, w.part[1], T, r.norm, cfg).first;
  int fails = 0;
  r.stop_reason = "max_epochs";

  std::vector<Window> order = w.part[0];
  Adam adam(r.net.n_params(), AdamOptions{0.9, 0.999, 1e-8, cfg.l2_regularization, cfg.gradient_threshold});
  LevenbergMarquardt lm(LmOptions{cfg.mu, cfg.mu_dec, cfg.mu_inc, cfg.mu_max, 1024});
  Batch all;  // LM, rate target: the whole training part as one batch
  std::vector<Batch> angle_batches;  // LM, angle target: the windows in batches of 16
  if (cfg.optimizer == Optimizer::kLm && cfg.target == TargetKind::kRate) {
    all = make_batch(series, w.part[0], 0, w.part[0].size(), 1, r.norm, cfg);
  } else if (cfg.optimizer == Optimizer::kLm) {
    for (std::size_t k = 0; k < w.part[0].size(); k += 16) {
      angle_batches.push_back(make_batch(series, w.part[0], k, std::min<std::size_t>(16, w.part[0].size() - k), T, r.norm, cfg));
    }
  }

  VectorXd grad(static_cast<Index>(r.net.n_params()));
  MatrixXd dy;
  for (int epoch = 1; epoch <= cfg.max_epochs; ++epoch) {
    EpochLog log;
    log.epoch = epoch;
    if (cfg.optimizer == Optimizer::kAdam) {
      const double lr = cfg.initial_learn_rate *
                        (cfg.piecewise ? std::pow(cfg.learn_rate_drop_factor, (epoch - 1) / cfg.learn_rate_drop_period) : 1.0);
      log.learn_rate = lr;
      const bool stateful = cfg.stateful && r.net.has_lstm();
      if (cfg.shuffle && !stateful) {
        for (std::size_t i = order.size(); i > 1; --i) {
          const std::size_t j = static_cast<std::size_t>(shuffle_rng.uniform_open() * static_cast<double>(i));
          std::swap(order[i - 1], order[std::min(j, i - 1)]);
        }
      }
      Accum acc;
      const std::size_t mb = static_cast<std::size_t>(cfg.mini_batch_size);
      Streams st;
      if (stateful) st = make_streams(order, mb);
      const std::size_t n_batches = stateful ? st.batches.size() : (order.size() + mb - 1) / mb;
      r.net.clear_initial_state();
      for (std::size_t k = 0; k < n_batches; ++k) {
        Batch b;
        if (stateful) {
          if (k > 0) carry_state(r.net, st.reset[k]);
          b = make_batch(series, st.batches[k], 0, st.batches[k].size(), T, r.norm, cfg);
        } else {
          b = make_batch(series, order, k * mb, std::min(mb, order.size() - k * mb), T, r.norm, cfg);
        }
        double phys = 0.0;
        const LossValue v = batch_loss(r.net, b, r.norm, cfg, &dropout_rng, &dy, &phys);
        if (v.weight <= 0) continue;
        grad.setZero();
        r.net.backward(dy, grad);
        if (!grad.allFinite()) throw InputError(cfg.source + ": the gradient became non-finite at epoch " + std::to_string(epoch) + " (lower initial_learn_rate)");
        adam.step(r.net.params, grad, lr);
        acc.loss_sum += v.loss;
        acc.sq += phys;
        acc.weight += v.weight;
        ++acc.batches;
        if (hooks.progress && (acc.batches % 8 == 0 || k + 1 >= n_batches)) {
          draw_progress(hooks.progress, epoch, cfg.max_epochs, k + 1, n_batches, acc.loss_sum / acc.batches);
        }
      }
      r.net.clear_initial_state();
      log.train_loss = acc.batches ? acc.loss_sum / acc.batches : kNaN;
      log.train_rmse = acc.weight > 0 ? std::sqrt(acc.sq / acc.weight) : kNaN;
    } else {
      const bool rate = cfg.target == TargetKind::kRate;
      const double sse = rate ? lm.epoch(r.net, all.x, all.target, all.mask)
                              : lm.angle_epoch(r.net, angle_batches, r.norm.out_mean(0), r.norm.out_std(0),
                                               cfg.mode == NnMode::kResidual);
      log.learn_rate = lm.mu();
      double weight = 0.0;
      if (rate) weight = all.mask.sum() * static_cast<double>(all.target.rows());
      for (const Batch& b : angle_batches) weight += b.mask.sum();
      log.train_loss = cfg.loss == LossKind::kMse ? sse / weight : sse;
      const auto tr = evaluate(r.net, series, w.part[0], T, r.norm, cfg);
      log.train_rmse = tr.second;
      draw_progress(hooks.progress, epoch, cfg.max_epochs, 1, 1, log.train_loss);
    }
    if (have_val) {
      const auto v = evaluate(r.net, series, w.part[1], T, r.norm, cfg);
      log.validation_loss = v.first;
      log.validation_rmse = v.second;
    } else {
      log.validation_loss = log.validation_rmse = kNaN;
    }
    r.history.push_back(log);
    if (hooks.on_epoch) hooks.on_epoch(log);
    if (!std::isfinite(log.train_loss)) throw InputError(cfg.source + ": the training loss became non-finite at epoch " + std::to_string(epoch));
    if (have_val) {
      if (log.validation_loss < best_val) {
        best_val = log.validation_loss;
        best = r.net.params;
        r.best_epoch = epoch;
        fails = 0;
      } else if (early && ++fails >= cfg.validation_patience) {
        r.stop_reason = "validation_patience";
        break;
      }
    } else {
      best = r.net.params;
      r.best_epoch = epoch;
    }
    if (cfg.optimizer == Optimizer::kLm && lm.stalled()) {
      r.stop_reason = "mu_max";
      break;
    }
  }
  if (hooks.progress) std::fputc('\n', hooks.progress);
  r.net.params = best;
  const auto t = evaluate(r.net, series, w.part[2], T, r.norm, cfg);
  r.test_loss = t.first;
  r.test_rmse = t.second;
  return r;
}

TrainResult train_from_config(const TrainConfig& cfg, const TrainHooks& hooks) {
  std::vector<Recording> recs;
  for (const auto& f : cfg.train_files) recs.push_back(read_csv(resolve_path(cfg, f)));
  return train_network(cfg, recs, hooks);
}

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
  if (!fits_runtime(r, cfg, &why)) throw InputError(cfg.source + ": the network exceeds the runtime's capacity: " + why);
  Model m = calibration_to_model(r.calibration);
  NnSection& nn = m.nn;
  nn.mode = cfg.mode;
  nn.n_inputs = static_cast<std::uint32_t>(cfg.inputs.size());
  nn.n_outputs = static_cast<std::uint32_t>(cfg.outputs.size());
  const char* names[] = {"gx", "gy", "gz", "ax", "ay", "az", "temp"};
  auto channel = [&](const std::string& s) {
    for (std::uint32_t i = 0; i < 7; ++i) {
      if (s == names[i]) return static_cast<Channel>(i);
    }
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
  for (std::size_t i = 0; i < r.net.n_params(); ++i) nn.weights[i] = static_cast<float>(r.net.params(static_cast<Index>(i)));
  std::snprintf(m.sensor_id, sizeof m.sensor_id, "%s", r.sensor_id.c_str());
  m.sample_rate_hz = static_cast<float>(r.rate_hz);
  return m;
}

namespace {

nlohmann::json vec(const double* v, Index n) {
  nlohmann::json a = nlohmann::json::array();
  for (Index i = 0; i < n; ++i) a.push_back(v[i]);
  return a;
}
nlohmann::json mat(const double* v, Index rows, Index cols) {
  nlohmann::json a = nlohmann::json::array();
  for (Index r = 0; r < rows; ++r) a.push_back(vec(v + r * cols, cols));
  return a;
}
const char* act_name(Activation a) {
  switch (a) {
    case Activation::kTanh: return "tanh";
    case Activation::kSigmoid: return "sigmoid";
    case Activation::kRelu: return "relu";
    default: return "none";
  }
}
double json_number(double v) { return std::isfinite(v) ? v : 0.0; }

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
    nlohmann::json n;
    n["mode"] = cfg.mode == NnMode::kResidual ? "residual" : "replace";
    n["inputs"] = cfg.inputs;
    n["input_mean"] = vec(r.norm.in_mean.data(), r.norm.in_mean.size());
    n["input_std"] = vec(r.norm.in_std.data(), r.norm.in_std.size());
    n["outputs"] = cfg.outputs;
    n["output_mean"] = vec(r.norm.out_mean.data(), r.norm.out_mean.size());
    n["output_std"] = vec(r.norm.out_std.data(), r.norm.out_std.size());
    n["layers"] = nlohmann::json::array();
    for (std::size_t l = 0; l < r.net.layers().size(); ++l) {
      const LayerSpec& s = r.net.layers()[l];
      const double* w = r.net.params.data() + r.net.offset(l);
      nlohmann::json L;
      if (s.type == LayerType::kDense) {
        L = {{"type", "dense"}, {"in", s.in}, {"out", s.out}, {"activation", act_name(s.activation)}};
        L["weight"] = mat(w, s.out, s.in);
        L["bias"] = vec(w + s.out * s.in, s.out);
      } else {
        const Index h4 = 4 * s.out;
        L = {{"type", "lstm"}, {"input_size", s.in}, {"hidden_size", s.out}};
        L["weight_ih"] = mat(w, h4, s.in);
        L["weight_hh"] = mat(w + h4 * s.in, h4, s.out);
        L["bias_ih"] = vec(w + h4 * (s.in + s.out), h4);
        L["bias_hh"] = vec(w + h4 * (s.in + s.out) + h4, h4);
      }
      n["layers"].push_back(L);
    }
    j["nn"] = n;
  }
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
  j["training"] = t;
  return j;
}

}  // namespace imucal::host::train
