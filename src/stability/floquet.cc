// Hill's method for the vibrated two-layer system; see floquet.h for the
// formulation.
#include <granular/core/errors.h>
#include <granular/stability/floquet.h>
#include <granular/stability/root_finding.h>

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <sstream>

namespace granular::stability
{
  namespace
  {
    using Complex = std::complex<double>;

    // det of the Hill matrix with every row scaled to O(1) (same zeros),
    // real part (the imaginary part is rounding, floquet.h).
    double hill_determinant(const LayeredProblem &p, double K, double omega, double c, unsigned int J,
                            bool subharmonic, double mu)
    {
      const int       n = subharmonic ? int(2 * J) : int(2 * J + 1);
      const double    offset = subharmonic ? 0.5 - double(J) : -double(J);
      const Complex   coupling = c / Complex(0.0, 2.0); // c/(2i)
      Eigen::MatrixXcd M = Eigen::MatrixXcd::Zero(n, n);
      for (int r = 0; r < n; ++r)
        {
          const Complex s(mu, (offset + r) * omega);
          M(r, r) = layered_residual(p, K, s);
          if (r > 0)
            M(r, r - 1) = -coupling;
          if (r + 1 < n)
            M(r, r + 1) = coupling;
          M.row(r) /= std::abs(M(r, r)) + std::abs(c);
        }
      return M.partialPivLu().determinant().real();
    }

    // The largest μ in [1e-4 hi, hi] at which the determinant changes sign
    // (a scan down in steps of 10 %, then Brent); 0 if none.
    double largest_root(const std::function<double(double)> &f, double hi)
    {
      const int    n_scan = 100;
      const double lo     = hi * 1e-4;
      double       x1 = hi, f1 = f(hi);
      for (int i = 1; i <= n_scan; ++i)
        {
          const double x0 = hi * std::pow(lo / hi, double(i) / n_scan), f0 = f(x0);
          if ((f0 > 0) != (f1 > 0) || f0 == 0)
            return find_root(f, x0, x1, 1e-12).root;
          x1 = x0, f1 = f0;
        }
      return 0.0;
    }
  } // namespace

  FloquetResult floquet_exponent(const LayeredProblem &p, double K, const Vibration &v, unsigned int J)
  {
    if (!(v.amplitude >= 0) || !std::isfinite(v.amplitude))
      throw InputError("vibration amplitude must be >= 0 and finite (got " + std::to_string(v.amplitude) + " m)");
    if (v.amplitude > 0 && (!(v.frequency > 0) || !std::isfinite(v.frequency)))
      throw InputError("vibration frequency must be > 0 and finite (got " + std::to_string(v.frequency) + " Hz)");
    if (J == 0)
      throw InputError("Floquet analysis needs at least one harmonic");
    FloquetResult r;
    r.harmonics  = J;
    r.unvibrated = growth_rate_layered(p, K);
    if (v.amplitude == 0)
      {
        r.exponent = r.unvibrated;
        return r;
      }
    const double omega = 2 * M_PI * v.frequency;
    const double c     = p.media.density_difference() * v.amplitude * omega * omega;
    // No solution grows faster than the mode under the largest driving
    // weight Δw₀ + c held fixed (a comparison bound); 1 % above it.
    LayeredProblem strongest = p;
    strongest.media.g        = p.media.g + c / p.media.density_difference();
    const double hi          = 1.01 * growth_rate_layered(strongest, K);
    if (!(hi > 0))
      return r;
    for (const bool sub : {false, true})
      {
        const double mu = largest_root(
          [&](double m) { return hill_determinant(p, K, omega, c, J, sub, m); }, hi);
        if (mu > r.exponent)
          r.exponent = mu, r.subharmonic = sub;
      }
    return r;
  }
} // namespace granular::stability
