#ifndef granular_tests_continuum_root_and_quadrature_h
#define granular_tests_continuum_root_and_quadrature_h

// Small independent numerics for the rheology tests: root bracketing and
// adaptive quadrature, written here so that exact solutions are checked
// against a computation that shares no formula with them.

#include <cmath>
#include <functional>
#include <stdexcept>

namespace granular::continuum::testing
{
  /// Root of a monotone f on [lo, hi] by bisection (f(lo), f(hi) of opposite sign).
  inline double bisect(const std::function<double(double)> &f, double lo, double hi, double rel_tol = 1e-15)
  {
    double flo = f(lo);
    if (flo * f(hi) > 0.0)
      throw std::runtime_error("bisect: root not bracketed");
    for (int it = 0; it < 400 && hi - lo > rel_tol * std::abs(hi); ++it)
      {
        const double mid = 0.5 * (lo + hi), fm = f(mid);
        if ((fm < 0.0) == (flo < 0.0))
          lo = mid, flo = fm;
        else
          hi = mid;
      }
    return 0.5 * (lo + hi);
  }

  namespace detail
  {
    inline double simpson(const std::function<double(double)> &f, double a, double b, double fa, double fm,
                          double fb, double whole, double tol, int depth)
    {
      const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
      const double flm = f(lm), frm = f(rm);
      const double left = (m - a) / 6 * (fa + 4 * flm + fm), right = (b - m) / 6 * (fm + 4 * frm + fb);
      const double delta = left + right - whole;
      if (depth <= 0 || std::abs(delta) <= 15 * tol)
        return left + right + delta / 15; // Richardson-corrected
      return simpson(f, a, m, fa, flm, fm, left, tol / 2, depth - 1) +
             simpson(f, m, b, fm, frm, fb, right, tol / 2, depth - 1);
    }
  } // namespace detail

  /// ∫_a^b f by adaptive Simpson with absolute tolerance tol.
  inline double integrate(const std::function<double(double)> &f, double a, double b, double tol)
  {
    const double fa = f(a), fb = f(b), fm = f(0.5 * (a + b));
    return detail::simpson(f, a, b, fa, fm, fb, (b - a) / 6 * (fa + 4 * fm + fb), tol, 40);
  }
} // namespace granular::continuum::testing

#endif
