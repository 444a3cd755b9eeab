#pragma once
// Bracketed scalar root finding (safeguarded Newton–bisection on a sign change).
#include <cmath>
#include <stdexcept>
#include <string>

namespace madem::numerics {

/// Finds x in [lo, hi] with f(x) = 0, given f(lo) and f(hi) of opposite sign.
/// Uses the secant step where it stays inside the bracket, bisection otherwise (Illinois variant).
template <class F>
double find_root(F&& f, double lo, double hi, double x_tolerance = 0.0, int max_iterations = 200) {
  double f_lo = f(lo), f_hi = f(hi);
  if (f_lo == 0.0) return lo;
  if (f_hi == 0.0) return hi;
  if ((f_lo > 0.0) == (f_hi > 0.0))
    throw std::runtime_error("find_root: no sign change in [" + std::to_string(lo) + ", " +
                             std::to_string(hi) + "]");
  int side = 0;
  for (int it = 0; it < max_iterations; ++it) {
    double x = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);  // regula falsi
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    const double fx = f(x);
    if (fx == 0.0) return x;
    if ((fx > 0.0) == (f_lo > 0.0)) {
      lo = x; f_lo = fx;
      if (side == -1) f_hi *= 0.5;  // Illinois: halve the stale end
      side = -1;
    } else {
      hi = x; f_hi = fx;
      if (side == +1) f_lo *= 0.5;
      side = +1;
    }
    const double tol = x_tolerance > 0.0 ? x_tolerance : 4e-16 * std::max(std::fabs(lo), std::fabs(hi));
    if (hi - lo <= tol) return 0.5 * (lo + hi);
  }
  return 0.5 * (lo + hi);
}

}  // namespace madem::numerics
