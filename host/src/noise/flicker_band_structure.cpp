// g(u) of the band-limited flicker; see flicker_band_structure.hpp.
#include "noise/flicker_band_structure.hpp"

#include <array>
#include <cmath>
#include <cstddef>

namespace imucal::host::noise {
namespace {

constexpr double kEulerGamma = 0.57721566490153286061;

// Q(u) of the header: q_0 = 3/2, q_j = 2 (-1)^(j+1) / (j (j + 2)!), each rounded once.
constexpr std::size_t kSeriesTerms = 17;
constexpr std::array<double, kSeriesTerms> series_coefficients() {
  std::array<double, kSeriesTerms> q{};
  q[0] = 1.5;
  double factorial = 2.0;  // (j + 2)! at j = 0
  for (std::size_t j = 1; j < kSeriesTerms; ++j) {
    factorial *= static_cast<double>(j + 2);
    q[j] = (j % 2 == 1 ? 2.0 : -2.0) / (static_cast<double>(j) * factorial);
  }
  return q;
}
constexpr std::array<double, kSeriesTerms> kQ = series_coefficients();

// f(u) = u e^u E1(u) on [a, 2 a), a = 1, 2, 4, 8, 16: power coefficients in s = 4 a / u - 3.
struct Octave {
  const double* c;
  int n;
};
constexpr double kF1[] = {0.65081285372306819,     -0.061743330673497507,   0.0084361358351328769,
                          -0.0013629599822417545,  0.0002434886680847649,   -4.6584639591423728e-05,
                          9.3738577440046292e-06,  -1.9613975717903865e-06, 4.2349333383464992e-07,
                          -9.3838753159316973e-08, 2.1250748863550988e-08,  -4.9037252776332667e-09,
                          1.1530857234219312e-09,  -2.7458138661798044e-10, 6.3331861081865972e-11,
                          -1.5319954650710939e-11, 5.2894750539033306e-12,  -1.3432951296876565e-12};
constexpr double kF2[] = {0.76875218904824505,     -0.050697119947854981,   0.0051721583369605337,
                          -0.00065057043905208576, 9.3057436711735717e-05,  -1.4549522847555665e-05,
                          2.430430618549884e-06,   -4.2750963419676717e-07, 7.8402697196681715e-08,
                          -1.4884700038828329e-08, 2.9098967945911713e-09,  -5.838905392877989e-10,
                          1.1970351002606292e-10,  -2.4492077237499973e-11, 5.1848320160145044e-12,
                          -1.4176070287980755e-12, 3.1609923841809934e-13};
constexpr double kF4[] = {0.85925030024644333,     -0.036195078298047176,   0.0025348142891519808,
                          -0.0002292254210216516,  2.435826973248927e-05,   -2.9000869999492215e-06,
                          3.7616507298559491e-07,  -5.2199255297312993e-08, 7.6527993863293048e-09,
                          -1.1747643260729204e-09, 1.8749994352130574e-10,  -3.0757259250975807e-11,
                          5.2203997074072583e-12,  -1.0399206194493184e-12, 1.8834452742787809e-13};
constexpr double kF8[] = {0.92017065424944566,    -0.022885877636733144,   0.0010083516031452518,
                          -6.002852127376954e-05, 4.3460227229675052e-06,  -3.6225011425087591e-07,
                          3.3632301562920554e-08, -3.4030911690537039e-09, 3.6958278846460694e-10,
                          -4.254695158104733e-11, 5.1580611616731197e-12,  -6.9495295397784893e-13,
                          9.2428356753735968e-14};
constexpr double kF16[] = {0.95699606336341259,     -0.013192916149848972,   0.00033815642086459935,
                           -1.2167590689040238e-05, 5.4933183240695109e-07,  -2.9307422456989665e-08,
                           1.7807568066620936e-09,  -1.2021160132275911e-10, 8.8560358048414896e-12,
                           -7.0290560957400052e-13, 6.1052390147457769e-14,  -5.4940051981970288e-15};
constexpr Octave kOctaves[] = {{kF1, 18}, {kF2, 17}, {kF4, 15}, {kF8, 13}, {kF16, 12}};

double horner(const double* c, int n, double x) {
  double r = c[n - 1];
  for (int i = n - 2; i >= 0; --i) r = r * x + c[i];
  return r;
}

}  // namespace

double flicker_band_structure(double u) {
  u = std::abs(u);
  if (u == 0.0) return 0.0;
  if (u < 1.0)
    return u * u / 2.0 * (horner(kQ.data(), static_cast<int>(kSeriesTerms), u) - kEulerGamma - std::log(u));
  double tail;  // u (f - 1) + 1
  if (u < 32.0) {
    int exponent = 0;
    const double mantissa = std::frexp(u, &exponent);  // u = mantissa 2^exponent, a = 2^(exponent - 1)
    const Octave& o = kOctaves[exponent - 1];
    tail = u * (horner(o.c, o.n, 2.0 / mantissa - 3.0) - 1.0) + 1.0;
  } else {
    tail = 2.0 / u - 6.0 / (u * u);
  }
  return u - 0.5 + std::exp(-u) * tail / 2.0;
}

}  // namespace imucal::host::noise
