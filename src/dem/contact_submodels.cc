// Concrete contact sub-models. They are registered by keyword in
// contact_registry.cc; nothing else refers to these classes by name.
#include "contact_submodels_impl.h"

#include <granular/core/errors.h>

#include <cmath>

namespace granular::dem
{
  namespace
  {
    // Numerical constant of the elastic Hertz contact time:
    // 2 ∫0^1 dξ / sqrt(1 - ξ^5/2) · (15/16)^2/5 = 2.9432 · 0.97452.
    constexpr double hertz_time_constant = 2.8683;

    // sqrt(5/6): LIGGGHTS' factor between the linear and Hertz damping forms.
    const double liggghts_factor = -2.0 * std::sqrt(5.0 / 6.0);
  } // namespace

  // ---- normal ---------------------------------------------------------------
  double HookeNormal::energy(const ContactGeometry &g, const PairCoefficients &c) const
  {
    return 0.5 * c.springs.k_n * g.overlap * g.overlap;
  }
  double HookeNormal::contact_time(double m_eff, double, const PairCoefficients &c, double) const
  {
    return M_PI * std::sqrt(m_eff / c.springs.k_n);
  }

  double HertzNormal::energy(const ContactGeometry &g, const PairCoefficients &c) const
  {
    return 0.4 * prefactor(g, c) * g.overlap * g.overlap * std::sqrt(g.overlap);
  }
  double HertzNormal::contact_time(double m_eff, double r_eff, const PairCoefficients &c,
                                   double v) const
  {
    ContactGeometry g;
    g.r_eff = r_eff;
    // Write K = 4/3 Y sqrt(R) so that both keywords use the textbook formula.
    const double K = prefactor(g, c);
    const double r_y2 = 9.0 * K * K / 16.0; // R* Y*²
    return hertz_time_constant * std::pow(m_eff * m_eff / (r_y2 * v), 0.2);
  }

  // ---- damping --------------------------------------------------------------
  void RestitutionDamping::prepare(PairCoefficients &c) const
  {
    c.damping_prefactor = -2.0 * restitution_beta(c.restitution);
  }

  void HertzLiggghtsDamping::prepare(PairCoefficients &c) const
  {
    c.damping_prefactor = liggghts_factor * restitution_beta(c.restitution);
  }

  // ---- tangential -----------------------------------------------------------
  void MindlinTangential::prepare(PairCoefficients &c) const
  {
    c.tangential_prefactor = liggghts_factor * restitution_beta(c.restitution);
  }

  // ---- Hertz restitution mapping --------------------------------------------
  namespace
  {
    /// Rate of (x, v) for x'' = -x^3/2 - α sqrt(1.5) x^1/4 x' (m = K = 1).
    void hertz_rate(double alpha, double x, double v, double &dx, double &dv)
    {
      const double xp = x > 0.0 ? x : 0.0;
      dx = v;
      dv = -xp * std::sqrt(xp) - alpha * std::sqrt(1.5 * std::sqrt(xp)) * v;
    }
  } // namespace

  double hertz_restitution_for_damping(double alpha)
  {
    // RK4 from first touch with unit speed until the overlap closes again.
    // Steps are 100x finer while x < 0.01 (x_max ≈ 1.09 here), where x^1/4
    // is not smooth; that keeps the error in e below ~1e-7.
    const double base = 3.3 / 20000.0;
    double       x = 0.0, v = 1.0;
    for (int guard = 0; guard < 20000000; ++guard)
      {
        const double h = x < 0.01 ? base / 100.0 : base;
        double k1x, k1v, k2x, k2v, k3x, k3v, k4x, k4v;
        hertz_rate(alpha, x, v, k1x, k1v);
        hertz_rate(alpha, x + 0.5 * h * k1x, v + 0.5 * h * k1v, k2x, k2v);
        hertz_rate(alpha, x + 0.5 * h * k2x, v + 0.5 * h * k2v, k3x, k3v);
        hertz_rate(alpha, x + h * k3x, v + h * k3v, k4x, k4v);
        const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
        const double vn = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
        if (xn <= 0.0 && guard > 0)
          {
            // Linear interpolation of v to the crossing x = 0.
            const double s = x / (x - xn);
            return -(v + s * (vn - v));
          }
        x = xn;
        v = vn;
      }
    // Overdamped: the overlap creeps back towards zero without a rebound
    // within ~1000 contact times; count it as no rebound.
    return 0.0;
  }

  double hertz_damping_for_restitution(double e)
  {
    if (!(e > 0.0 && e <= 1.0))
      throw InputError("Restitution: coefficient of restitution " + std::to_string(e) +
                       " outside the allowed range (0, 1]");
    if (e == 1.0)
      return 0.0;
    // e(α) decreases monotonically: bracket, then bisect.
    double lo = 0.0, hi = 0.25;
    while (hertz_restitution_for_damping(hi) > e && hi < 64.0)
      lo = hi, hi *= 2.0;
    for (int it = 0; it < 50; ++it)
      {
        const double mid = 0.5 * (lo + hi);
        (hertz_restitution_for_damping(mid) > e ? lo : hi) = mid;
      }
    return 0.5 * (lo + hi);
  }
} // namespace granular::dem
