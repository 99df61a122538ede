#include "train/dataset.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>

#include "io/channels.hpp"
#include "io/errors.hpp"
#include "model/classical_params.hpp"

namespace imucal::host::train {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

int channel_index(const std::string& name, const std::string& src, const std::string& key) {
  if (const std::optional<Channel> c = channel_from_name(name)) return static_cast<int>(*c);
  throw InputError(src + ": '" + key + "': unknown channel '" + name + "' (expected gx gy gz ax ay az temp)");
}

double finite_or_zero(double v, double& mask) {
  if (std::isfinite(v)) return v;
  mask = 0.0;
  return 0.0;
}

}  // namespace

Series build_series(const Recording& rec, const Calibration& cal, const TrainConfig& cfg) {
  rec.require(column_list(kSensorColumns));
  const Index N = static_cast<Index>(rec.rows());
  std::vector<int> in_idx, out_idx;
  for (const auto& s : cfg.inputs) in_idx.push_back(channel_index(s, cfg.source, "model.inputs"));
  for (const auto& s : cfg.outputs) {
    out_idx.push_back(channel_index(s, cfg.source, "model.outputs"));
    if (out_idx.back() == 6) throw InputError(cfg.source + ": 'model.outputs': temp cannot be an output");
  }
  const bool need_temp = std::find(in_idx.begin(), in_idx.end(), 6) != in_idx.end();
  const bool cal_temp = cal.temperature.degree > 0;  // the runtime's temperature terms read temp
  if (need_temp || cal_temp) rec.require({"temp"});
  Series s;
  s.source = rec.source;
  s.x.resize(static_cast<Index>(in_idx.size()), N);
  s.base.resize(static_cast<Index>(out_idx.size()), N);
  s.target.resize(static_cast<Index>(out_idx.size()), N);
  s.mask = VectorXd::Ones(N);
  s.dt = VectorXd::Zero(N);
  if (rec.has("t")) {
    const auto& t = rec.col("t");
    for (Index k = 1; k < N; ++k) s.dt(k) = t[k] - t[k - 1];
  } else {
    const double rate = cfg.rate_hz > 0
                            ? cfg.rate_hz
                            : (rec.metadata.count("rate_hz") ? std::stod(rec.metadata.at("rate_hz")) : 0.0);
    if (!(rate > 0)) throw InputError(rec.source + ": no 't' column and no rate_hz (set training.rate_hz)");
    s.dt.tail(N - 1).setConstant(1.0 / rate);
  }
  const auto col = [&](const char* c) -> const std::vector<double>& { return rec.col(c); };
  const auto &gx = col("gx"), &gy = col("gy"), &gz = col("gz"), &ax = col("ax"), &ay = col("ay"),
             &az = col("az");
  const std::vector<double>* temp = need_temp ? &rec.col("temp") : nullptr;
  std::vector<const std::vector<double>*> tcols;
  if (cfg.target == TargetKind::kRate) {
    for (const auto& c : cfg.target_columns) {
      if (!rec.has(c)) throw InputError(rec.source + ": target column '" + c + "' is missing");
      tcols.push_back(&rec.col(c));
    }
  } else {
    if (!rec.has(cfg.angle_column))
      throw InputError(rec.source + ": target column '" + cfg.angle_column + "' is missing");
    s.theta.resize(N);
  }
  const CorrectionParams<double> classical = correction_params(cal);
  for (Index k = 0; k < N; ++k) {
    double& m = s.mask(k);
    double g[3] = {finite_or_zero(gx[k], m), finite_or_zero(gy[k], m), finite_or_zero(gz[k], m)};
    double a[3] = {finite_or_zero(ax[k], m), finite_or_zero(ay[k], m), finite_or_zero(az[k], m)};
    if (cal_temp) {
      correct_classical(classical, g, a, rec.col("temp")[static_cast<std::size_t>(k)], g, a);
    } else {
      correct_classical(classical, g, a, g, a);  // Eq. 2.13 then 2.14, in place
    }
    double v[7] = {g[0], g[1], g[2], a[0], a[1], a[2], temp ? finite_or_zero((*temp)[k], m) : 0.0};
    for (std::size_t i = 0; i < in_idx.size(); ++i) s.x(static_cast<Index>(i), k) = v[in_idx[i]];
    for (std::size_t i = 0; i < out_idx.size(); ++i) s.base(static_cast<Index>(i), k) = v[out_idx[i]];
    if (cfg.target == TargetKind::kRate) {
      for (std::size_t i = 0; i < tcols.size(); ++i)
        s.target(static_cast<Index>(i), k) = finite_or_zero((*tcols[i])[k], m);
    } else {
      s.theta(k) = finite_or_zero(rec.col(cfg.angle_column)[k], m);
    }
  }
  if (cfg.target == TargetKind::kAngle) {
    // Derived rate (for the output statistics) and the held-angle mask.
    VectorXd rate(N);
    for (Index k = 0; k < N; ++k) {
      const Index a = std::max<Index>(k - 1, 0), b = std::min<Index>(k + 1, N - 1);
      const double span = (s.dt.segment(a + 1, b - a)).sum();
      rate(k) = span > 0 ? (s.theta(b) - s.theta(a)) / span : 0.0;
    }
    s.target.row(0) = rate.transpose();
    std::string mode = cfg.mask;
    if (mode == "auto") mode = rec.text.count("label") ? "label" : "still";
    VectorXd held = VectorXd::Ones(N);
    if (mode == "label") {
      if (!rec.text.count("label"))
        throw InputError(rec.source + ": target.mask 'label' needs a label column");
      const auto& lab = rec.text.at("label");
      for (Index k = 0; k < N; ++k) held(k) = lab[k].empty() ? 0.0 : 1.0;
    } else if (mode == "still") {
      for (Index k = 0; k < N; ++k) held(k) = std::abs(rate(k)) < cfg.still_threshold ? 1.0 : 0.0;
    }
    if (cfg.mask_margin > 0) {  // erode every held segment by the margin
      VectorXd e = held;
      for (Index k = 0; k < N; ++k) {
        if (held(k) == 0.0) continue;
        const Index a = std::max<Index>(k - cfg.mask_margin, 0),
                    b = std::min<Index>(k + cfg.mask_margin, N - 1);
        if (held.segment(a, b - a + 1).minCoeff() == 0.0 || k - cfg.mask_margin < 0 ||
            k + cfg.mask_margin > N - 1)
          e(k) = 0.0;
      }
      held = e;
    }
    s.mask = s.mask.cwiseProduct(held);
  }
  return s;
}

Windows split_windows(const std::vector<Series>& series, const std::vector<double>& split, int L,
                      int blocks) {
  Windows w;
  for (std::size_t si = 0; si < series.size(); ++si) {
    const Index N = series[si].x.cols();
    for (int c = 0; c < blocks; ++c) {
      const Index c0 = N * c / blocks, c1 = N * (c + 1) / blocks;
      Index start = c0;
      double acc = 0.0;
      for (std::size_t p = 0; p < split.size(); ++p) {
        acc += split[p];
        const Index end = p + 1 == split.size()
                              ? c1
                              : c0 + static_cast<Index>(std::llround(acc * static_cast<double>(c1 - c0)));
        for (Index a = start; a < end; a += L) w.part[p].push_back({si, a, std::min<Index>(L, end - a)});
        start = end;
      }
    }
  }
  return w;
}

Normalisation fit_normalisation(const std::vector<Series>& series, const std::vector<Window>& train,
                                const TrainConfig& cfg) {
  const Index I = series.front().x.rows(), K = series.front().base.rows();
  VectorXd s1 = VectorXd::Zero(I), s2 = VectorXd::Zero(I), o1 = VectorXd::Zero(K), o2 = VectorXd::Zero(K);
  double n = 0.0, no = 0.0;
  for (const Window& w : train) {
    const Series& s = series[w.series];
    for (Index k = w.start; k < w.start + w.len; ++k) {
      if (!std::isfinite(s.x.col(k).sum())) continue;
      s1 += s.x.col(k);
      s2 += s.x.col(k).cwiseAbs2();
      n += 1.0;
      if (s.mask(k) == 0.0 && cfg.target == TargetKind::kRate) continue;
      VectorXd y = s.target.col(k);
      if (cfg.mode == NnMode::kResidual) y -= s.base.col(k);
      o1 += y;
      o2 += y.cwiseAbs2();
      no += 1.0;
    }
  }
  if (n < 2 || no < 2) throw InputError(cfg.source + ": the training part has too few samples");
  Normalisation z;
  z.in_mean = s1 / n;
  z.in_std = (s2 / n - z.in_mean.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
  z.out_mean = o1 / no;
  z.out_std = (o2 / no - z.out_mean.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
  // A constant channel (e.g. a fixed temperature) gets std 1 rather than a division by ~0.
  for (Index i = 0; i < I; ++i) {
    if (!(z.in_std(i) > 1e-12 * std::max(1.0, std::abs(z.in_mean(i))))) z.in_std(i) = 1.0;
  }
  for (Index k = 0; k < K; ++k) {
    if (!(z.out_std(k) > 1e-15)) z.out_std(k) = 1.0;
  }
  return z;
}

Batch make_batch(const std::vector<Series>& series, const std::vector<Window>& windows, std::size_t first,
                 std::size_t count, int T, const Normalisation& z, const TrainConfig& cfg) {
  const Index I = series.front().x.rows(), K = series.front().base.rows();
  Batch b;
  b.T = T;
  b.B = static_cast<int>(count);
  const Index n = static_cast<Index>(T) * b.B;
  b.x = MatrixXd::Zero(I, n);
  b.target = MatrixXd::Zero(K, n);
  b.base = MatrixXd::Zero(K, n);
  b.theta = VectorXd::Zero(n);
  b.dt = VectorXd::Zero(n);
  b.mask = VectorXd::Zero(n);
  const VectorXd inv_in = z.in_std.cwiseInverse(), inv_out = z.out_std.cwiseInverse();
  for (int j = 0; j < b.B; ++j) {
    const Window& w = windows[first + static_cast<std::size_t>(j)];
    const Series& s = series[w.series];
    for (Index t = 0; t < w.len; ++t) {
      const Index src = w.start + t, col = t * b.B + j;
      b.x.col(col) = (s.x.col(src) - z.in_mean).cwiseProduct(inv_in);
      b.base.col(col) = s.base.col(src);
      if (cfg.mode == NnMode::kResidual) {
        b.target.col(col) = (s.target.col(src) - s.base.col(src) - z.out_mean).cwiseProduct(inv_out);
      } else {
        b.target.col(col) = (s.target.col(src) - z.out_mean).cwiseProduct(inv_out);
      }
      if (s.theta.size() > 0) b.theta(col) = s.theta(src);
      b.dt(col) = t > 0 ? s.dt(src) : 0.0;
      b.mask(col) = t >= cfg.warmup ? s.mask(src) : 0.0;
    }
  }
  return b;
}

}  // namespace imucal::host::train
