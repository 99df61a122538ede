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
    throw InputError("no lag gives an overlap of " + std::to_string(opt.min_overlap * 100.0) +
                     " % of the shorter recording within the search range: widen --max-offset or check the files");
  }
  if (!(peak > 0.0)) throw InputError("the rate norms do not correlate at any lag (no common motion)");
  // Main lobe: until c falls below half the peak on each side.
  long lo = best, hi = best;
  while (allowed(lo - 1) && at(lo - 1) > 0.5 * peak) --lo;
  while (allowed(hi + 1) && at(hi + 1) > 0.5 * peak) ++hi;
  const long half_width = std::max(3L, std::max(best - lo, hi - best));
  double second = 0.0;
  long second_at = best;
  for (long L = -(na - 1); L <= nb - 1; ++L) {
    if (std::abs(L - best) <= 2 * half_width || !allowed(L)) continue;
    const double v = at(L);
    if (v > second && v >= at(L - 1) && v >= at(L + 1)) {
      second = v;
      second_at = L;
    }
  }
  r.ambiguity = second / peak;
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

}  // namespace imucal::host::align
