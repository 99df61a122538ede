// The chi-squared distribution with nu (real, > 0) degrees of freedom, for the confidence
// intervals of variance estimates (NIST SP 1065 section 5.3.2): an estimate s^2 with nu
// equivalent degrees of freedom has nu s^2 / sigma^2 ~ chi^2(nu), so the interval of the true
// sigma^2 at confidence c is [nu s^2 / chi2_quantile((1+c)/2, nu), nu s^2 / chi2_quantile((1-c)/2, nu)].
//   CDF: P(nu/2, x/2), the regularised lower incomplete gamma function, by its series for
//        x < a + 1 and by its continued fraction (modified Lentz) otherwise (Numerical Recipes 6.2),
//        relative accuracy ~1e-14.
//   quantile: the x with CDF(x) = p, by bracketing and bisection on the CDF (to 1e-12 relative).
#pragma once

namespace imucal::host::noise {

// P(a, x) = gamma(a, x) / Gamma(a), a > 0, x >= 0.
double regularized_gamma_p(double a, double x);

// CDF of chi^2(nu) at x >= 0.
double chi2_cdf(double x, double nu);

// Quantile of chi^2(nu), 0 < p < 1, nu > 0.
double chi2_quantile(double p, double nu);

}  // namespace imucal::host::noise
