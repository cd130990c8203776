#include <granular/core/errors.h>
#include <granular/stability/closed_form.h>
#include <granular/stability/inversion.h>
#include <granular/stability/root_finding.h>

#include <Eigen/Dense>

#include <cmath>
#include <string>

namespace granular::stability
{
  double viscosity_from_wavelength(const TwoMedia &m, double lambda_c)
  {
    if (!(lambda_c > 0) || !std::isfinite(lambda_c))
      throw InputError("characteristic wavelength must be positive and finite");
    if (!(m.rho_H > m.rho_L) || !(m.g > 0))
      throw InputError("the viscosity inversion needs rho_H > rho_L and g > 0");
    // Eq. 6.12: (λ/2π)³ = 8 (2η)² / (φ²(ρ_H² − ρ_L²) g)
    const double l = lambda_c / (2.0 * M_PI);
    return 0.5 * std::sqrt(l * l * l * m.phi * m.phi *
                           (m.rho_H * m.rho_H - m.rho_L * m.rho_L) * m.g / 8.0);
  }

  FastestMode fastest_mode_closed_form(const TwoMedia &m)
  {
    m.validate();
    if (!(m.eta_H + m.eta_L > 0))
      throw InputError("inviscid media have no fastest-growing mode (n grows as sqrt(A g K))");
    // Eq. 6.12 is a good first guess; the exact maximum lies within a
    // factor of a few of it, so search two decades around it.
    const double K0  = characteristic_wavenumber_simplified(m);
    const auto   max = maximise_log([&](double K) { return growth_rate_closed_form(m, K); },
                                    K0 / 30.0, K0 * 30.0, 1e-11);
    return {max.argmax, max.value};
  }

  Calibration calibrate_viscosity_and_gravity(const TwoMedia &media, double lambda_c, double n_c)
  {
    if (!(lambda_c > 0) || !(n_c > 0) || !std::isfinite(lambda_c) || !std::isfinite(n_c))
      throw InputError("calibration needs a positive wavelength and growth rate");
    if (!(media.rho_H > media.rho_L))
      throw InputError("calibration needs rho_H > rho_L (an unstable stratification)");
    // Reference problem in units where φρ_H = 1, η_H = 1, g = 1.
    const double ratio = media.eta_H > 0 ? media.eta_L / media.eta_H : 1.0;
    TwoMedia     ref   = media;
    ref.rho_H = 1.0 / media.phi;
    ref.rho_L = media.rho_L / media.rho_H / media.phi;
    ref.eta_H = 1.0;
    ref.eta_L = ratio;
    ref.g     = 1.0;
    const FastestMode unit = fastest_mode_closed_form(ref);

    // K_c = K̃ (ρ² g/η²)^{1/3}, n_c = ñ (ρ g²/η)^{1/3}, ρ = φρ_H: solve for g, η.
    const double K_c = 2.0 * M_PI / lambda_c;
    const double rho = media.bulk_density_H();
    Calibration  c;
    c.g_eff = unit.K * n_c * n_c / (unit.n * unit.n * K_c);
    c.eta   = std::pow(unit.n / n_c, 3) * rho * c.g_eff * c.g_eff;

    TwoMedia fitted = media;
    fitted.eta_H = c.eta;
    fitted.eta_L = c.eta * ratio;
    fitted.g     = c.g_eff;
    c.check      = fastest_mode_closed_form(fitted);
    return c;
  }
} // namespace granular::stability

namespace granular::stability
{
  namespace
  {
    // n(K) of the box: growth rate, or the Floquet exponent when vibrated.
    double box_rate(const LayeredProblem &p, double K, const Vibration &v)
    {
      return v.amplitude > 0 && p.inertia == Inertia::included ? floquet_exponent(p, K, v).exponent :
                                                                 growth_rate_layered(p, K);
    }

    LayeredProblem with(const LayeredProblem &p, double eta, double g)
    {
      const double   ratio = p.media.eta_H > 0 ? p.media.eta_L / p.media.eta_H : 1.0;
      LayeredProblem q     = p;
      q.media.eta_H = eta, q.media.eta_L = eta * ratio, q.media.g = g;
      return q;
    }
  } // namespace

  BoxCalibration calibrate_box(const LayeredProblem &p, double lambda_c, double n_c, const Vibration &v,
                               Calibration guess)
  {
    if (!(lambda_c > 0) || !(n_c > 0) || !std::isfinite(lambda_c) || !std::isfinite(n_c))
      throw InputError("calibration needs a positive wavelength and growth rate");
    if (!(guess.eta > 0) || !(guess.g_eff > 0))
      guess = calibrate_viscosity_and_gravity(p.media, lambda_c, n_c);
    const double K_c = 2 * M_PI / lambda_c, h = 1e-3; // h: the step in ln K
    // F(x) = (ln n(K_c) − ln n_c, ∂ln n/∂ln K at K_c), x = (ln η, ln g).
    const auto F = [&](const Eigen::Vector2d &x) {
      const LayeredProblem q = with(p, std::exp(x[0]), std::exp(x[1]));
      const double n0 = box_rate(q, K_c, v), np = box_rate(q, K_c * std::exp(h), v),
                   nm = box_rate(q, K_c * std::exp(-h), v);
      if (!(n0 > 0 && np > 0 && nm > 0))
        throw NumericalFailure("box calibration: the mode does not grow at eta = " + std::to_string(q.media.eta_H) +
                               " Pa s, g = " + std::to_string(q.media.g) + " m/s^2");
      return Eigen::Vector3d(std::log(n0 / n_c), (np - nm) / (2 * h * n0), (np - 2 * n0 + nm) / (h * h));
    };
    Eigen::Vector2d x(std::log(guess.eta), std::log(guess.g_eff));
    BoxCalibration  r;
    for (r.iterations = 1; r.iterations <= 40; ++r.iterations)
      {
        const Eigen::Vector3d f = F(x);
        if (std::abs(f[0]) < 1e-10 && std::abs(f[1]) < 1e-8)
          {
            r.eta = std::exp(x[0]), r.g_eff = std::exp(x[1]);
            r.n_c = n_c * std::exp(f[0]), r.curvature = f[2] * r.n_c;
            if (!(r.curvature < 0))
              throw NumericalFailure("box calibration: the fitted K_c is not a maximum of n(K)");
            return r;
          }
        // Jacobian by differences (steps of 1e-4 in ln η and ln g).
        Eigen::Matrix2d J;
        for (int k = 0; k < 2; ++k)
          {
            Eigen::Vector2d dx = Eigen::Vector2d::Zero();
            dx[k]              = 1e-4;
            J.col(k)           = (F(x + dx).head<2>() - f.head<2>()) / 1e-4;
          }
        Eigen::Vector2d step = -J.fullPivLu().solve(f.head<2>());
        const double    size = step.cwiseAbs().maxCoeff();
        if (size > 1.0) // at most a factor e per iteration
          step /= size;
        x += step;
      }
    throw NumericalFailure("box calibration: Newton did not converge in 40 iterations");
  }
} // namespace granular::stability
