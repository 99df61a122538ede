// Allan-family deviations from phase data; the equations are in deviation.hpp.
#include "noise/deviation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/worker_threads.hpp"

namespace imucal::host::noise {
namespace {

using ld = long double;

// Sum over i in [0, n) of term(i)^2: the terms are formed in double from the stored doubles
// (phase values are doubles already, so wider differences would not add information), squared
// and added in double within blocks of 4096 in four interleaved partial sums (so the compiler
// can vectorise), and the block sums added in long double: the rounding error stays near
// 4096 eps relative instead of growing with N.
template <class Term>
ld sum_squares(std::size_t n, Term term) {
  constexpr std::size_t kBlock = 4096;
  ld total = 0.0L;
  for (std::size_t b = 0; b < n; b += kBlock) {
    const std::size_t e = std::min(n, b + kBlock);
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    std::size_t i = b;
    for (; i + 4 <= e; i += 4) {
      const double d0 = term(i), d1 = term(i + 1), d2 = term(i + 2), d3 = term(i + 3);
      s0 += d0 * d0;
      s1 += d1 * d1;
      s2 += d2 * d2;
      s3 += d3 * d3;
    }
    for (; i < e; ++i) {
      const double d = term(i);
      s0 += d * d;
    }
    total += (static_cast<ld>(s0) + s1) + (static_cast<ld>(s2) + s3);
  }
  return total;
}

DevPoint finish(ld sum_sq, ld denom, std::size_t n) {
  DevPoint p;
  p.n = n;
  p.value = static_cast<double>(std::sqrt(sum_sq / denom));
  return p;
}

DevPoint oadev(const std::vector<double>& x, ld tau, std::size_t m, std::size_t n) {
  const double* a = x.data();
  const double* b = a + m;
  const double* c = a + 2 * m;
  const ld s = sum_squares(n, [&](std::size_t i) { return (c[i] - 2.0 * b[i]) + a[i]; });
  return finish(s, 2.0L * tau * tau * n, n);
}

// OADEV at many factors in one sweep: x is walked in stretches of kSweep terms and every factor's
// terms of a stretch are summed before the next stretch, so the stretch of x[i] stays in cache for
// all factors (before: one full pass over x per factor, three streams from memory each). Within a
// stretch each factor's terms go through the same 4096-term blocks, the same four partial sums
// (now the four lanes of one vector: lane j holds s_j of sum_squares) and the same long double
// block total as sum_squares, so every value is bit for bit compute()'s. Four blocks run side by
// side (independent sums: the order of the additions in each is unchanged), which keeps four
// chains of additions in flight instead of one. GCC on x86-64 also builds an AVX2 copy of the two
// kernels (no FMA: the same roundings) picked at load time for CPUs that have it. compute_at runs
// the factors on the worker threads, every T-th on one (io/worker_threads.hpp): a factor's sums do
// not depend on which others share its sweep. (Tried: parts of 1024 terms of four blocks, in L1,
// each factor's lanes carried between parts: the same time as these 256 KiB stretches, measured
// in one run with bench/allan_bench.)
using v4 = double __attribute__((vector_size(32)));
constexpr std::size_t kBlock = 4096;

// Unaligned loads of four doubles (the way the x86 intrinsics headers define __m256d_u); no vector
// is passed or returned by value, so no -Wpsabi ABI question. A typedef, not `using`: clang ignores
// aligned() in an alias declaration (alignof 32, so a load at x.data() + m was misaligned: UB, and
// an aligned move that faults), gcc honours both.
typedef double v4u __attribute__((vector_size(32), aligned(8), may_alias));
static_assert(alignof(v4u) == alignof(double), "v4u must load from any double's address");
#define IMUCAL_LOAD4(p) (*reinterpret_cast<const v4u*>(p))

inline ld block_total(const v4& s) { return (static_cast<ld>(s[0]) + s[1]) + (static_cast<ld>(s[2]) + s[3]); }

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define IMUCAL_OADEV_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define IMUCAL_OADEV_CLONES
#endif

// Block sums of four full blocks starting at i0, i0 + kBlock, ... (i0 a multiple of 4).
IMUCAL_OADEV_CLONES
void oadev_four_blocks(const double* a, const double* b, const double* c, std::size_t i0, ld* t) {
  v4 s0 = {0.0, 0.0, 0.0, 0.0}, s1 = s0, s2 = s0, s3 = s0;
  for (std::size_t i = i0; i < i0 + kBlock; i += 4) {
    const v4 d0 = (IMUCAL_LOAD4(c + i) - 2.0 * IMUCAL_LOAD4(b + i)) + IMUCAL_LOAD4(a + i);
    const v4 d1 =
        (IMUCAL_LOAD4(c + i + kBlock) - 2.0 * IMUCAL_LOAD4(b + i + kBlock)) + IMUCAL_LOAD4(a + i + kBlock);
    const v4 d2 = (IMUCAL_LOAD4(c + i + 2 * kBlock) - 2.0 * IMUCAL_LOAD4(b + i + 2 * kBlock)) +
                  IMUCAL_LOAD4(a + i + 2 * kBlock);
    const v4 d3 = (IMUCAL_LOAD4(c + i + 3 * kBlock) - 2.0 * IMUCAL_LOAD4(b + i + 3 * kBlock)) +
                  IMUCAL_LOAD4(a + i + 3 * kBlock);
    s0 += d0 * d0;
    s1 += d1 * d1;
    s2 += d2 * d2;
    s3 += d3 * d3;
  }
  *t += block_total(s0);
  *t += block_total(s1);
  *t += block_total(s2);
  *t += block_total(s3);
}

// Block sum of terms [i0, e) (i0 a multiple of 4, e - i0 <= kBlock).
IMUCAL_OADEV_CLONES
void oadev_one_block(const double* a, const double* b, const double* c, std::size_t i0, std::size_t e,
                     ld* t) {
  v4 s = {0.0, 0.0, 0.0, 0.0};
  std::size_t i = i0;
  for (; i + 4 <= e; i += 4) {
    const v4 d = (IMUCAL_LOAD4(c + i) - 2.0 * IMUCAL_LOAD4(b + i)) + IMUCAL_LOAD4(a + i);
    s += d * d;
  }
  for (; i < e; ++i) {
    const double d = (c[i] - 2.0 * b[i]) + a[i];
    s[0] += d * d;
  }
  *t += block_total(s);
}

void oadev_sweep(const std::vector<double>& x, double tau0, const std::vector<std::size_t>& ms,
                 const std::vector<std::size_t>& ns, std::vector<DevPoint>& out) {
  constexpr std::size_t kSweep = 8 * kBlock;  // 256 KiB of x[i]: stays in L2 while every factor runs
  std::vector<ld> total(ms.size(), 0.0L);
  std::size_t n_max = 0;
  for (std::size_t n : ns) n_max = std::max(n_max, n);
  const double* p = x.data();
  for (std::size_t s = 0; s < n_max; s += kSweep) {
    for (std::size_t k = 0; k < ms.size(); ++k) {
      const std::size_t n = ns[k];
      if (s >= n) continue;
      const double* b = p + ms[k];
      const double* c = p + 2 * ms[k];
      const std::size_t stop = std::min(n, s + kSweep);
      std::size_t bb = s;
      for (; bb + 4 * kBlock <= stop; bb += 4 * kBlock) oadev_four_blocks(p, b, c, bb, &total[k]);
      for (; bb < stop; bb += kBlock) oadev_one_block(p, b, c, bb, std::min(stop, bb + kBlock), &total[k]);
    }
  }
  for (std::size_t k = 0; k < ms.size(); ++k) {
    if (ns[k] == 0) continue;
    const ld tau = static_cast<ld>(tau0) * static_cast<ld>(ms[k]);
    out[k] = finish(total[k], 2.0L * tau * tau * ns[k], ns[k]);
  }
}

DevPoint adev(const std::vector<double>& x, ld tau, std::size_t m, std::size_t n) {
  const double* p = x.data();
  const ld s = sum_squares(n, [&](std::size_t k) {
    const std::size_t i = k * m;
    return (p[i + 2 * m] - 2.0 * p[i + m]) + p[i];
  });
  return finish(s, 2.0L * tau * tau * n, n);
}

DevPoint ohdev(const std::vector<double>& x, ld tau, std::size_t m, std::size_t n) {
  const double* a = x.data();
  const double* b = a + m;
  const double* c = a + 2 * m;
  const double* d = a + 3 * m;
  const ld s = sum_squares(n, [&](std::size_t i) { return (d[i] - 3.0 * c[i]) + (3.0 * b[i] - a[i]); });
  return finish(s, 6.0L * tau * tau * n, n);
}

DevPoint hdev(const std::vector<double>& x, ld tau, std::size_t m, std::size_t n) {
  const double* p = x.data();
  const ld s = sum_squares(n, [&](std::size_t k) {
    const std::size_t i = k * m;
    return (p[i + 3 * m] - 3.0 * p[i + 2 * m]) + (3.0 * p[i + m] - p[i]);
  });
  return finish(s, 6.0L * tau * tau * n, n);
}

// The inner sum over a window of m second differences slides by one per step:
// W(j+1) = W(j) + d(j+m) - d(j), d(i) = x[i+2m] - 2 x[i+m] + x[i]. W is carried in long double
// (64-bit mantissa): after N updates its rounding error is ~ sqrt(N) 5e-20 relative, negligible.
DevPoint mdev(const std::vector<double>& x, ld tau, std::size_t m, std::size_t n) {
  const double* p = x.data();
  auto d = [&](std::size_t i) { return static_cast<ld>((p[i + 2 * m] - 2.0 * p[i + m]) + p[i]); };
  ld w = 0.0L;
  for (std::size_t i = 0; i < m; ++i) w += d(i);
  ld total = 0.0L;
  double block = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    if (j > 0) w += d(j + m - 1) - d(j - 1);
    const double wd = static_cast<double>(w);
    block += wd * wd;
    if ((j & 4095) == 4095) {
      total += block;
      block = 0.0;
    }
  }
  total += block;
  const ld mm = static_cast<ld>(m);
  return finish(total, 2.0L * mm * mm * tau * tau * n, n);
}

// TOTDEV over x* without building it: the middle range (no reflection needed) is a plain
// second-difference sum; the two ends use the reflection of deviation.hpp.
DevPoint totdev(const std::vector<double>& x, ld tau, std::size_t m, std::size_t n) {
  const double* p = x.data();
  const auto N = static_cast<std::ptrdiff_t>(x.size());
  const auto mm = static_cast<std::ptrdiff_t>(m);
  auto xs = [&](std::ptrdiff_t k) -> double {
    if (k < 0) return 2.0 * p[0] - p[-k];
    if (k >= N) return 2.0 * p[N - 1] - p[2 * (N - 1) - k];
    return p[k];
  };
  // i in [1, N-2]; the middle needs i - m >= 0 and i + m <= N - 1.
  const std::ptrdiff_t lo = std::max<std::ptrdiff_t>(1, mm);
  const std::ptrdiff_t hi = std::min<std::ptrdiff_t>(N - 2, N - 1 - mm);
  ld s = 0.0L;
  auto edge = [&](std::ptrdiff_t i) {
    const double v = (xs(i - mm) - 2.0 * xs(i)) + xs(i + mm);
    s += static_cast<ld>(v) * v;
  };
  if (lo <= hi) {
    for (std::ptrdiff_t i = 1; i < lo; ++i) edge(i);
    const double* a = p + lo - mm;
    const double* b = p + lo;
    const double* c = p + lo + mm;
    s += sum_squares(static_cast<std::size_t>(hi - lo + 1),
                     [&](std::size_t i) { return (a[i] - 2.0 * b[i]) + c[i]; });
    for (std::ptrdiff_t i = hi + 1; i <= N - 2; ++i) edge(i);
  } else {
    for (std::ptrdiff_t i = 1; i <= N - 2; ++i) edge(i);
  }
  return finish(s, 2.0L * tau * tau * n, n);
}

}  // namespace

const char* name(Deviation d) {
  switch (d) {
    case Deviation::oadev: return "oadev";
    case Deviation::adev: return "adev";
    case Deviation::mdev: return "mdev";
    case Deviation::hdev: return "hdev";
    case Deviation::ohdev: return "ohdev";
    case Deviation::tdev: return "tdev";
    case Deviation::totdev: return "totdev";
  }
  return "?";
}

const std::vector<Deviation>& all_deviations() {
  static const std::vector<Deviation> all = {Deviation::oadev, Deviation::adev,  Deviation::mdev,
                                             Deviation::hdev,  Deviation::ohdev, Deviation::tdev,
                                             Deviation::totdev};
  return all;
}

std::optional<Deviation> parse_deviation(const std::string& s) {
  for (Deviation d : all_deviations()) {
    if (s == name(d)) return d;
  }
  return std::nullopt;
}

std::size_t term_count(Deviation d, std::size_t N, std::size_t m) {
  if (m == 0 || N < 2) return 0;
  auto positive = [](long long v) { return v > 0 ? static_cast<std::size_t>(v) : std::size_t{0}; };
  const auto n = static_cast<long long>(N);
  const auto mm = static_cast<long long>(m);
  switch (d) {
    case Deviation::oadev: return positive(n - 2 * mm);
    case Deviation::adev: return positive((n - 1) / mm - 1);
    case Deviation::mdev:
    case Deviation::tdev: return positive(n - 3 * mm + 1);
    case Deviation::ohdev: return positive(n - 3 * mm);
    case Deviation::hdev: return positive((n - 1) / mm - 2);
    // The reflected sequence reaches x*[i -/+ m] for i in [1, N-2] only while m <= N-1.
    case Deviation::totdev: return mm <= n - 1 && n > 2 ? positive(n - 2) : 0;
  }
  return 0;
}

DevPoint compute(Deviation d, const std::vector<double>& x, double tau0, std::size_t m) {
  const std::size_t n = term_count(d, x.size(), m);
  if (n == 0) return {std::numeric_limits<double>::quiet_NaN(), 0};
  const ld tau = static_cast<ld>(tau0) * static_cast<ld>(m);
  switch (d) {
    case Deviation::oadev: return oadev(x, tau, m, n);
    case Deviation::adev: return adev(x, tau, m, n);
    case Deviation::mdev: return mdev(x, tau, m, n);
    case Deviation::tdev: {
      DevPoint p = mdev(x, tau, m, n);
      p.value = static_cast<double>(tau / std::sqrt(3.0L) * p.value);
      return p;
    }
    case Deviation::ohdev: return ohdev(x, tau, m, n);
    case Deviation::hdev: return hdev(x, tau, m, n);
    case Deviation::totdev: return totdev(x, tau, m, n);
  }
  return {std::numeric_limits<double>::quiet_NaN(), 0};
}

std::vector<DevPoint> compute_at(Deviation d, const std::vector<double>& x, double tau0,
                                 const std::vector<std::size_t>& ms) {
  std::vector<DevPoint> out(ms.size(), DevPoint{std::numeric_limits<double>::quiet_NaN(), 0});
  if (d != Deviation::oadev) {
    for (std::size_t k = 0; k < ms.size(); ++k) out[k] = compute(d, x, tau0, ms[k]);
    return out;
  }
  // Each distinct factor once (the octave and fit grids share 1, 2, 4, 8, 16, 32), in ascending order.
  std::vector<std::size_t> distinct = ms;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  std::vector<std::size_t> ns(distinct.size());
  for (std::size_t k = 0; k < distinct.size(); ++k) ns[k] = term_count(d, x.size(), distinct[k]);
  std::vector<DevPoint> values(distinct.size(), DevPoint{std::numeric_limits<double>::quiet_NaN(), 0});
  // On several threads, each sweeps x for every T-th factor (the factors ascend, so the shares cost
  // about the same); a factor's sum is the same whatever else its sweep carries, so the values
  // are those of one sweep bit for bit. Short work stays on this thread (a thread costs ~50 us).
  std::size_t terms = 0;
  for (std::size_t n : ns) terms += n;
  const std::size_t shares = terms < (std::size_t{1} << 22) ? 1 : std::min(worker_threads(), distinct.size());
  if (shares <= 1) {
    oadev_sweep(x, tau0, distinct, ns, values);
  } else {
    run_on_workers(shares, [&](std::size_t t) {
      std::vector<std::size_t> ms_t, ns_t;
      for (std::size_t k = t; k < distinct.size(); k += shares) {
        ms_t.push_back(distinct[k]);
        ns_t.push_back(ns[k]);
      }
      std::vector<DevPoint> v_t(ms_t.size());
      oadev_sweep(x, tau0, ms_t, ns_t, v_t);
      for (std::size_t j = 0; j < ms_t.size(); ++j) values[t + j * shares] = v_t[j];
    });
  }
  for (std::size_t k = 0; k < ms.size(); ++k)
    out[k] = values[static_cast<std::size_t>(std::lower_bound(distinct.begin(), distinct.end(), ms[k]) -
                                             distinct.begin())];
  return out;
}

}  // namespace imucal::host::noise
