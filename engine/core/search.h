#pragma once
// One-dimensional searches on an interval: a bracketed root and the maximum of a unimodal function.
#include <algorithm>
#include <cmath>

namespace aeroform {

/// A root of a continuous f with f(lo), f(hi) of opposite signs, by bisection: at most
/// `iterations` halvings, stopping early once hi − lo ≤ rel_tol·max(1, |hi|).
template <class F>
double Bisect(F&& f, double lo, double hi, int iterations = 80, double rel_tol = 1e-12) {
  double f_lo = f(lo);
  for (int i = 0; i < iterations && hi - lo > rel_tol * std::max(1.0, std::abs(hi)); ++i) {
    const double mid = 0.5 * (lo + hi);
    const double f_mid = f(mid);
    if ((f_mid < 0.0) == (f_lo < 0.0)) {
      lo = mid, f_lo = f_mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

/// The argmax of f on [lo, hi] by golden section (f unimodal there): at most `iterations`
/// steps, stopping once hi − lo ≤ tol.
template <class F>
double GoldenMax(F&& f, double lo, double hi, int iterations = 80, double tol = 1e-14) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < iterations && hi - lo > tol; ++i) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (f(a) > f(b)) hi = b; else lo = a;
  }
  return 0.5 * (lo + hi);
}

}  // namespace aeroform
