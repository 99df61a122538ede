#include "calib/session_flicker.hpp"

#include <algorithm>
#include <cmath>

#include "calib/flicker_kernel.hpp"
#include "io/channels.hpp"

namespace imucal::host::calib {
namespace {

struct WindowMean {
  double mean = 0.0, white = 0.0;  // the window's mean and its white variance d^2 / n
  double t_start = 0.0, t_end = 0.0;
  std::size_t begin = 0, end = 0;  // its samples [begin, end)
};

// One adjacent block pair: d = mean of a minus mean of b.
struct Piece {
  double d2, white, f;  // d^2, its white part w_a + w_b, its flicker factor F_ab
  WindowMean a, b;
};

// Mean and d^2 / n of x[begin, end) (d^2 = sum (x_k+1 - x_k)^2 / (2 (n - 1))), times from t.
WindowMean window_mean(const std::vector<double>& x, const std::vector<double>& t, std::size_t begin,
                       std::size_t end, double d2) {
  WindowMean w;
  double s = 0.0;
  for (std::size_t k = begin; k < end; ++k) s += x[k];
  const double n = double(end - begin);
  w.mean = s / n;
  w.white = d2 / n;
  w.t_start = t[begin];
  w.t_end = t[end - 1];
  w.begin = begin;
  w.end = end;
  return w;
}

double one_sample_allan(const std::vector<double>& x, std::size_t begin, std::size_t end) {
  if (end < begin + 2) return 0.0;
  double d2 = 0.0;
  for (std::size_t k = begin; k + 1 < end; ++k) d2 += (x[k + 1] - x[k]) * (x[k + 1] - x[k]);
  return d2 / (2.0 * double(end - begin - 1));
}

double pair_factor(const WindowMean& a, const WindowMean& b) {
  const double kaa = flicker_window_kernel(a.t_start, a.t_end, a.t_start, a.t_end);
  const double kbb = flicker_window_kernel(b.t_start, b.t_end, b.t_start, b.t_end);
  const double kab = flicker_window_kernel(a.t_start, a.t_end, b.t_start, b.t_end);
  return (kaa - 2.0 * kab + kbb) / (2.0 * std::log(2.0));
}

// cov(mean_x, mean_y) of the model, up to the flicker's additive constant (which cancels in the
// differences it is used for): white d2 |x n y| / (n_x n_y) + h k(x, y), h = c / (2 ln 2).
double mean_cov(const WindowMean& x, const WindowMean& y, double d2, double h) {
  const std::size_t lo = std::max(x.begin, y.begin), hi = std::min(x.end, y.end);
  const double overlap = hi > lo ? double(hi - lo) : 0.0;
  const double white = d2 * overlap / (double(x.end - x.begin) * double(y.end - y.begin));
  return white + h * flicker_window_kernel(x.t_start, x.t_end, y.t_start, y.t_end);
}

// cov(d_p, d_q) of two pieces' differences under the model (white d2 per sample, flicker c).
double piece_cov(const Piece& p, const Piece& q, double d2, double c) {
  const double h = c / (2.0 * std::log(2.0));
  return mean_cov(p.a, q.a, d2, h) - mean_cov(p.a, q.b, d2, h) - mean_cov(p.b, q.a, d2, h) +
         mean_cov(p.b, q.b, d2, h);
}

}  // namespace

double session_flicker_factor(double t0, double t1, double t_end) {
  if (!(t1 > t0) || !(t_end > t1)) return 0.0;
  const double krr = flicker_window_kernel(t0, t1, t0, t1);
  const double kss = flicker_window_kernel(t1, t_end, t1, t_end);
  const double krs = flicker_window_kernel(t0, t1, t1, t_end);
  return std::max(0.0, (krr - 2.0 * krs + kss) / (2.0 * std::log(2.0)));
}

SessionFlicker session_flicker(const Recording& rec, const std::vector<StaticPose>& poses) {
  SessionFlicker out;
  if (poses.empty() || poses.front().samples() < 40) return out;
  const auto& t = rec.col("t");
  const StaticPose& rest = poses.front();
  out.f_session = session_flicker_factor(t[rest.begin], t[rest.end - 1], t[poses.back().end - 1]);
  for (int i = 0; i < 3; ++i) {
    const auto& x = rec.col(kGyroColumns[std::size_t(i)]);
    std::vector<Piece> pieces;
    auto add = [&](const WindowMean& a, const WindowMean& b) {
      const double d = a.mean - b.mean;
      pieces.push_back({d * d, a.white + b.white, pair_factor(a, b), a, b});
    };
    // The rest cut into 4, 8 and 16 equal blocks (4: block_excess.hpp's cut, alone c is that
    // function's A - d^2 / b), every adjacent pair one piece.
    const double d2_rest = one_sample_allan(x, rest.begin, rest.end);
    double c_rest = 0.0;
    for (std::size_t nb : {std::size_t(4), std::size_t(8), std::size_t(16)}) {
      const std::size_t b = rest.samples() / nb;
      if (b < 10) break;
      std::vector<WindowMean> block;
      for (std::size_t j = 0; j < nb; ++j) {
        block.push_back(window_mean(x, t, rest.begin + j * b, rest.begin + (j + 1) * b, d2_rest));
      }
      for (std::size_t j = 0; j + 1 < nb; ++j) add(block[j], block[j + 1]);
      if (nb == 4) {
        for (const auto& p : pieces) c_rest += (p.d2 - p.white) / (3.0 * p.f);
      }
    }
    // Weighted least squares, var((m_j - m_l)^2) = 2 v^2, v = w_j + w_l + c F: a few fixed-point steps
    // from the 4-block estimate (pieces dominated by white noise weigh little).
    double c = std::max(0.0, c_rest);
    for (int iter = 0; iter < 5; ++iter) {
      double num = 0.0, den = 0.0;
      for (const auto& p : pieces) {
        const double v = p.white + c * p.f;
        if (!(v > 0.0) || !(p.f > 0.0)) continue;
        num += (p.d2 - p.white) * p.f / (v * v);
        den += p.f * p.f / (v * v);
      }
      c = den > 0.0 ? std::max(0.0, num / den) : 0.0;
    }
    // var(c) of the last step's weights u_p = F_p / v_p^2 / den, the pieces correlated (nested
    // scales, shared blocks): var(sum u_p d_p^2) = sum_p sum_q u_p u_q 2 cov(d_p, d_q)^2 (Gaussian d),
    // the covariances those of the model at the estimate (plug-in).
    double den = 0.0;
    std::vector<double> u(pieces.size(), 0.0);
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      const double v = pieces[p].white + c * pieces[p].f;
      if (!(v > 0.0) || !(pieces[p].f > 0.0)) continue;
      u[p] = pieces[p].f / (v * v);
      den += pieces[p].f * u[p];
    }
    double var_c = 0.0;
    if (den > 0.0) {
      for (std::size_t p = 0; p < pieces.size(); ++p) {
        if (u[p] == 0.0) continue;
        for (std::size_t q = 0; q < pieces.size(); ++q) {
          if (u[q] == 0.0) continue;
          const double s = piece_cov(pieces[p], pieces[q], d2_rest, c);
          var_c += u[p] * u[q] * 2.0 * s * s;
        }
      }
      var_c /= den * den;
    }
    // The prior's excess: c F_s plus c's own scatter (flicker_kernel.hpp), W = var / n the white part.
    const double white = rest.gyro_var(i) / double(rest.samples());
    const double c_sigma = std::sqrt(std::max(0.0, var_c));
    out.prior(i) = flicker_excess_with_level_error(white, c, c_sigma, out.f_session);
    out.c(i) = c;
    out.c_sigma(i) = c_sigma;
    out.c_dof(i) = var_c > 0.0 ? 2.0 * c * c / var_c : 0.0;
    out.differences = pieces.size();
  }
  return out;
}

}  // namespace imucal::host::calib
