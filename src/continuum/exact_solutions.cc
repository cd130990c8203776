#include <granular/core/errors.h>
#include <granular/continuum/exact_solutions.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace granular::continuum
{
  using rheology::RegularizationType;

  namespace
  {
    void validate(const ChuteGeometry &g)
    {
      if (!(g.depth > 0.0 && std::isfinite(g.depth)))
        throw InputError("chute depth h must be > 0 [m], got " + std::to_string(g.depth));
      if (!(g.angle > 0.0 && g.angle < M_PI / 2))
        throw InputError("chute angle θ must lie in (0, π/2) [rad], got " + std::to_string(g.angle));
      if (!(g.solid_fraction > 0.0 && g.solid_fraction < 1.0))
        throw InputError("chute solid fraction φ must lie in (0, 1), got " + std::to_string(g.solid_fraction));
      if (!(g.gravity > 0.0 && std::isfinite(g.gravity)))
        throw InputError("gravity g must be > 0 [m/s^2], got " + std::to_string(g.gravity));
    }

    /// Position in [0, h]; outside (beyond round-off) is a caller error.
    double depth_coordinate(double z, double h)
    {
      if (z < -1e-12 * h || z > h * (1.0 + 1e-12))
        throw InputError("height z = " + std::to_string(z) + " m outside the layer [0, " +
                         std::to_string(h) + "]");
      return std::clamp(z, 0.0, h);
    }
  } // namespace

  BagnoldProfile::BagnoldProfile(const MuOfIParameters &law, const ChuteGeometry &geometry)
    : prm(law)
    , geo(geometry)
  {
    prm.validate();
    solve_for_inertial_number([this](double mu) { return prm.inverse_friction(mu); }, prm.mu_s);
  }

  BagnoldProfile::BagnoldProfile(const MuOfI &law, const ChuteGeometry &geometry)
    : prm(law.parameters())
    , geo(geometry)
  {
    const bool creeps = law.regularization().type == RegularizationType::barker_gray;
    solve_for_inertial_number([&law](double mu) { return law.inverse_friction(mu); }, creeps ? 0.0 : prm.mu_s);
  }

  template <typename Inverse>
  void BagnoldProfile::solve_for_inertial_number(const Inverse &inverse, double static_friction)
  {
    validate(geo);
    const double t = std::tan(geo.angle);
    if (t >= prm.mu_2)
      {
        std::ostringstream m;
        m << "no steady flow exists for tan θ = " << t << " ≥ μ_2 = " << prm.mu_2
          << " (θ = " << geo.angle * 180 / M_PI << "°): the layer accelerates indefinitely";
        throw NumericalFailure(m.str());
      }
    I = t <= static_friction ? 0.0 : inverse(t);
  }

  double BagnoldProfile::pressure(double z) const
  {
    const double zeta = geo.depth - depth_coordinate(z, geo.depth);
    return geo.solid_fraction * prm.grain_density * geo.gravity * std::cos(geo.angle) * zeta;
  }

  double BagnoldProfile::shear_stress(double z) const
  {
    return pressure(z) * std::tan(geo.angle);
  }

  double BagnoldProfile::shear_rate(double z) const
  {
    return I * std::sqrt(pressure(z) / prm.grain_density) / prm.grain_diameter;
  }

  double BagnoldProfile::velocity(double z) const
  {
    const double h = geo.depth;
    const double s = 1.0 - depth_coordinate(z, h) / h;
    return 2.0 / 3.0 * I * std::sqrt(geo.solid_fraction * geo.gravity * std::cos(geo.angle)) *
           std::pow(h, 1.5) / prm.grain_diameter * (1.0 - s * std::sqrt(s));
  }

  PlaneShearState plane_shear(const MuOfIParameters &law,
                              const LinearDilatancy &dilatancy,
                              double                 pressure,
                              double                 shear_rate)
  {
    law.validate();
    if (!(pressure > 0.0 && std::isfinite(pressure)))
      throw InputError("plane shear: normal stress must be > 0 [Pa], got " + std::to_string(pressure));
    if (!(shear_rate > 0.0 && std::isfinite(shear_rate)))
      throw InputError("plane shear: shear rate must be > 0 [1/s], got " + std::to_string(shear_rate));
    PlaneShearState st;
    st.inertial_number = shear_rate * law.grain_diameter / std::sqrt(pressure / law.grain_density);
    st.friction        = law.friction(st.inertial_number);
    st.shear_stress    = st.friction * pressure;
    st.viscosity       = st.shear_stress / shear_rate;
    st.solid_fraction  = dilatancy.solid_fraction(st.inertial_number);
    return st;
  }

  BinghamPoiseuille::BinghamPoiseuille(double half_width,
                                       double pressure_gradient,
                                       double yield_stress,
                                       double plastic_viscosity)
    : H(half_width)
    , G(pressure_gradient)
    , tau_y(yield_stress)
    , mu_p(plastic_viscosity)
  {
    if (!(H > 0.0) || !(G > 0.0) || !(tau_y >= 0.0) || !(mu_p > 0.0))
      throw InputError("Bingham Poiseuille: need half width H > 0 [m], pressure gradient G > 0 [Pa/m], "
                       "yield stress >= 0 [Pa], plastic viscosity > 0 [Pa s]");
    y0 = tau_y / G;
  }

  double BinghamPoiseuille::velocity(double y) const
  {
    const double a = std::abs(depth_coordinate(std::abs(y), H));
    if (!flowing())
      return 0.0;
    const double b = std::max(a, y0); // the plug moves with the velocity at its edge
    return G / (2.0 * mu_p) * (H * H - b * b) - tau_y / mu_p * (H - b);
  }

  double BinghamPoiseuille::shear_rate(double y) const
  {
    const double a = std::abs(depth_coordinate(std::abs(y), H));
    return a <= y0 ? 0.0 : (G * a - tau_y) / mu_p;
  }

  double BinghamPoiseuille::flow_rate() const
  {
    if (!flowing())
      return 0.0;
    // 2 [y0 u_plug + ∫_{y0}^{H} u dy], integrated by hand.
    const double u_plug = velocity(y0);
    const double L      = H - y0;
    const double shear  = G / (2.0 * mu_p) * (H * H * L - (H * H * H - y0 * y0 * y0) / 3.0) -
                         tau_y / mu_p * (L * L / 2.0);
    return 2.0 * (y0 * u_plug + shear);
  }

  double BinghamPoiseuille::bingham_number() const
  {
    const double U_newtonian = G * H * H / (3.0 * mu_p);
    return tau_y * H / (mu_p * U_newtonian);
  }

  double newtonian_poiseuille_velocity(double half_width, double pressure_gradient, double viscosity, double y)
  {
    if (!(viscosity > 0.0))
      throw InputError("Newtonian Poiseuille: viscosity must be > 0 [Pa s]");
    const double a = depth_coordinate(std::abs(y), half_width);
    return pressure_gradient / (2.0 * viscosity) * (half_width * half_width - a * a);
  }

  double newtonian_startup_velocity(const ChuteGeometry &geo,
                                    double               grain_density,
                                    double               viscosity,
                                    double               z,
                                    double               t)
  {
    validate(geo);
    if (!(viscosity > 0.0) || !(grain_density > 0.0) || !(t >= 0.0))
      throw InputError("Newtonian start-up: need viscosity > 0, grain density > 0 and t >= 0");
    const double h      = geo.depth;
    const double zz     = depth_coordinate(z, h);
    const double nu     = viscosity / (geo.solid_fraction * grain_density);
    const double A      = geo.gravity * std::sin(geo.angle) / nu;
    const double steady = A * (h * zz - 0.5 * zz * zz);
    if (t == 0.0)
      return 0.0;
    const double scale = A * h * h / 2.0; // steady surface velocity
    double       sum   = 0.0;
    for (long n = 0; n < 2000000; ++n)
      {
        const double lambda = (2.0 * n + 1.0) * M_PI / (2.0 * h);
        const double bound  = 2.0 * A / (h * lambda * lambda * lambda) * std::exp(-nu * lambda * lambda * t);
        sum += bound * std::sin(lambda * zz);
        if (bound < 1e-16 * scale)
          break;
      }
    return steady - sum;
  }
} // namespace granular::continuum
