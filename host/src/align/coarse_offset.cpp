#include "align/coarse_offset.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>

#include "io/errors.hpp"

namespace imucal::host::align {
namespace {

double median_step(const std::vector<double>& t) {
  std::vector<double> d;
  for (std::size_t k = 1; k < t.size(); ++k) d.push_back(t[k] - t[k - 1]);
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

// Cell means on a grid of step h from 0, empty cells linearly interpolated, mean removed.
std::vector<double> cell_means(const std::vector<double>& t, const std::vector<double>& v, double h) {
  const std::size_t n = static_cast<std::size_t>(std::floor(t.back() / h)) + 1;
  std::vector<double> sum(n, 0.0), cnt(n, 0.0);
  for (std::size_t k = 0; k < t.size(); ++k) {
    const std::size_t j = std::min(n - 1, static_cast<std::size_t>(t[k] / h));
    sum[j] += v[k];
    cnt[j] += 1.0;
  }
  std::vector<double> out(n, 0.0);
  long last = -1;
  for (std::size_t j = 0; j < n; ++j) {
    if (cnt[j] == 0.0) continue;
    out[j] = sum[j] / cnt[j];
    if (last < 0) {
      for (std::size_t i = 0; i < j; ++i) out[i] = out[j];
    } else {
      for (std::size_t i = static_cast<std::size_t>(last) + 1; i < j; ++i) {
        const double u = double(i - last) / double(j - last);
        out[i] = out[last] + u * (out[j] - out[last]);
      }
    }
    last = static_cast<long>(j);
  }
  for (std::size_t i = static_cast<std::size_t>(last) + 1; i < n; ++i) out[i] = out[last];
  double m = 0.0;
  for (double x : out) m += x;
  m /= double(n);
  for (double& x : out) x -= m;
  return out;
}

// Linear interpolation of v(t) on the grid j h, j = 0 .. floor(t.back() / h).
std::vector<double> linear_grid(const std::vector<double>& t, const std::vector<double>& v, double h) {
  const std::size_t n = static_cast<std::size_t>(std::floor(t.back() / h)) + 1;
  std::vector<double> out(n);
  std::size_t k = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const double x = double(j) * h;
    while (k + 2 < t.size() && t[k + 1] < x) ++k;
    const double u = std::clamp((x - t[k]) / (t[k + 1] - t[k]), 0.0, 1.0);
    out[j] = v[k] + u * (v[k + 1] - v[k]);
  }
  return out;
}

// Pearson correlation of a_j and b_j+L over their overlap.
double pearson(const std::vector<double>& a, const std::vector<double>& b, long L) {
  const long na = static_cast<long>(a.size()), nb = static_cast<long>(b.size());
  const long j0 = std::max(0L, -L), j1 = std::min(na, nb - L);
  if (j1 - j0 < 3) return -2.0;
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (long j = j0; j < j1; ++j) {
    const double x = a[j], y = b[j + L];
    sa += x;
    sb += y;
    saa += x * x;
    sbb += y * y;
    sab += x * y;
  }
  const double n = double(j1 - j0);
  const double cov = sab - sa * sb / n, va = saa - sa * sa / n, vb = sbb - sb * sb / n;
  if (!(va > 0.0 && vb > 0.0)) return -2.0;
  return cov / std::sqrt(va * vb);
}

}  // namespace

CoarseResult coarse_offset(const std::vector<double>& t_imu, const std::vector<double>& n_imu,
                           const std::vector<double>& t_ref, const std::vector<double>& n_ref,
                           const CoarseOptions& opt) {
  CoarseResult r;
  const double T1 = t_imu.back(), T2 = t_ref.back();
  r.fine_step = std::min(median_step(t_imu), median_step(t_ref));
  r.coarse_step = std::max(r.fine_step, std::max(T1, T2) / opt.max_cells);
  const double h = r.coarse_step;
  const std::vector<double> a = cell_means(t_imu, n_imu, h), b = cell_means(t_ref, n_ref, h);
  const long na = static_cast<long>(a.size()), nb = static_cast<long>(b.size());
  std::size_t nfft = 1;
  while (nfft < std::size_t(na + nb)) nfft <<= 1;
  std::vector<double> pa(nfft, 0.0), pb(nfft, 0.0);
  std::copy(a.begin(), a.end(), pa.begin());
  std::copy(b.begin(), b.end(), pb.begin());
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> fa, fb;
  fft.fwd(fa, pa);
  fft.fwd(fb, pb);
  for (std::size_t k = 0; k < fa.size(); ++k) fa[k] = std::conj(fa[k]) * fb[k];
  std::vector<double> c;
  fft.inv(c, fa);
  // Lag L (cells): reference cell j + L against IMU cell j; c at index L mod nfft.
  const double min_overlap = opt.min_overlap * std::min(T1, T2);
  auto allowed = [&](long L) {
    const double lag = double(L) * h;
    const double overlap = std::min(T1, T2 - lag) - std::max(0.0, -lag);
    if (overlap < min_overlap) return false;
    if (opt.max_lag && std::abs(lag - opt.lag_centre.value_or(0.0)) > *opt.max_lag) return false;
    return true;
  };
  auto at = [&](long L) { return c[static_cast<std::size_t>((L % long(nfft) + long(nfft)) % long(nfft))]; };
  long best = 0;
  bool any = false;
  double peak = 0.0;
  for (long L = -(na - 1); L <= nb - 1; ++L) {
    if (!allowed(L)) continue;
    const double v = at(L);
    if (!any || v > peak) {
      peak = v;
      best = L;
      any = true;
    }
  }
  if (!any) {
    throw InputError(
        "no lag gives an overlap of " + std::to_string(opt.min_overlap * 100.0) +
        " % of the shorter recording within the search range: widen --max-offset or check the files");
  }
  if (!(peak > 0.0)) throw InputError("the rate norms do not correlate at any lag (no common motion)");
  // Candidates: the raw peak and the 8 highest other local maxima; the one with the highest
  // overlap-normalised (Pearson) correlation is the peak, and the ambiguity is the best Pearson of
  // the candidates outside its main lobe (twice the width where c first falls below half of c(L0))
  // over its own.
  std::vector<std::pair<double, long>> maxima;
  for (long L = -(na - 1); L <= nb - 1; ++L) {
    if (!allowed(L)) continue;
    const double v = at(L);
    if (v > 0.0 && v >= at(L - 1) && v >= at(L + 1)) maxima.emplace_back(v, L);
  }
  std::sort(maxima.begin(), maxima.end(), [](auto& x, auto& y) { return x.first > y.first; });
  if (maxima.size() > 9) maxima.resize(9);
  double best_rho = -2.0;
  for (const auto& m : maxima) {
    const double rho = pearson(a, b, m.second);
    if (rho > best_rho) {
      best_rho = rho;
      best = m.second;
    }
  }
  peak = at(best);
  long lo = best, hi = best;
  while (allowed(lo - 1) && at(lo - 1) > 0.5 * peak) --lo;
  while (allowed(hi + 1) && at(hi + 1) > 0.5 * peak) ++hi;
  const long half_width = std::max(3L, std::max(best - lo, hi - best));
  double second = 0.0;
  long second_at = best;
  for (const auto& m : maxima) {
    if (std::abs(m.second - best) <= 2 * half_width) continue;
    const double rho = pearson(a, b, m.second);
    if (rho > second) {
      second = rho;
      second_at = m.second;
    }
  }
  r.ambiguity = best_rho > 0.0 ? second / best_rho : 1.0;
  r.second_lag = double(second_at) * h;
  r.lag_coarse = double(best) * h;

  // Fine: Pearson at integer lags of the fine grid around the coarse peak, then a parabola.
  const double hf = r.fine_step;
  const std::vector<double> fa2 = linear_grid(t_imu, n_imu, hf), fb2 = linear_grid(t_ref, n_ref, hf);
  const long centre = std::lround(r.lag_coarse / hf);
  const long span = std::lround(2.0 * h / hf) + 2;
  long fbest = centre;
  double fpeak = -3.0;
  std::vector<double> rho(2 * span + 1);
  for (long d = -span; d <= span; ++d) {
    rho[d + span] = pearson(fa2, fb2, centre + d);
    if (rho[d + span] > fpeak) {
      fpeak = rho[d + span];
      fbest = centre + d;
    }
  }
  r.pearson = fpeak;
  double frac = 0.0;
  const long i = fbest - centre + span;
  if (i > 0 && i < 2 * span) {
    const double ym = rho[i - 1], y0 = rho[i], yp = rho[i + 1];
    const double den = ym - 2.0 * y0 + yp;
    if (den < 0.0) frac = std::clamp(0.5 * (ym - yp) / den, -0.5, 0.5);
  }
  r.lag = (double(fbest) + frac) * hf;
  return r;
}

SkewStart chunk_skew(const std::vector<double>& t_imu, const std::vector<double>& n_imu,
                     const std::vector<double>& t_ref, const std::vector<double>& n_ref,
                     const CoarseResult& coarse, double chunk_s, double max_skew) {
  SkewStart out;
  out.lag_at_half = coarse.lag;
  const double T = t_imu.back();
  const int chunks = static_cast<int>(T / chunk_s);
  if (chunks < 3) return out;
  const double hf = coarse.fine_step;
  const std::vector<double> a = linear_grid(t_imu, n_imu, hf), b = linear_grid(t_ref, n_ref, hf);
  const long per = static_cast<long>(std::floor(chunk_s / hf));
  const long centre = std::lround(coarse.lag / hf);
  const long span = std::lround((max_skew * T + 2.0 * coarse.coarse_step) / hf) + 2;
  std::vector<double> tc, lc;
  for (int k = 0; k < chunks; ++k) {
    const long j0 = k * per;
    if (j0 + per > static_cast<long>(a.size())) break;
    const std::vector<double> piece(a.begin() + j0, a.begin() + j0 + per);
    double best = -3.0;
    long at = 0;
    std::vector<double> rho(2 * span + 1);
    for (long d = -span; d <= span; ++d) {
      // chunk cell i (IMU cell j0 + i) against reference cell j0 + i + L.
      rho[d + span] = pearson(piece, b, j0 + centre + d);
      if (rho[d + span] > best) {
        best = rho[d + span];
        at = d;
      }
    }
    if (best < 0.5) continue;
    double frac = 0.0;
    const long i = at + span;
    if (i > 0 && i < 2 * span) {
      const double den = rho[i - 1] - 2.0 * rho[i] + rho[i + 1];
      if (den < 0.0) frac = std::clamp(0.5 * (rho[i - 1] - rho[i + 1]) / den, -0.5, 0.5);
    }
    tc.push_back((double(j0) + 0.5 * double(per)) * hf);
    lc.push_back((double(centre + at) + frac) * hf);
  }
  if (tc.size() < 3) return out;
  // Median of the pairwise slopes (Theil-Sen): robust to a chunk locked on a wrong peak.
  std::vector<double> slopes;
  for (std::size_t i = 0; i < tc.size(); ++i)
    for (std::size_t j = i + 1; j < tc.size(); ++j) slopes.push_back((lc[j] - lc[i]) / (tc[j] - tc[i]));
  std::nth_element(slopes.begin(), slopes.begin() + slopes.size() / 2, slopes.end());
  out.skew = slopes[slopes.size() / 2];
  std::vector<double> at_half;
  for (std::size_t i = 0; i < tc.size(); ++i) at_half.push_back(lc[i] - out.skew * (tc[i] - 0.5 * T));
  std::nth_element(at_half.begin(), at_half.begin() + at_half.size() / 2, at_half.end());
  out.lag_at_half = at_half[at_half.size() / 2];
  out.chunks = static_cast<int>(tc.size());
  return out;
}

}  // namespace imucal::host::align
