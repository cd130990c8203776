#ifndef granular_continuum_exact_solutions_h
#define granular_continuum_exact_solutions_h

/**
 * @file
 * Closed-form steady shear flows that validate the FE solver (the scenes
 * of the README table). Pure functions; docs/theory/rheology.md derives
 * each one. z is measured from the base, y across a channel.
 */

#include <granular/rheology/dilatancy.h>
#include <granular/rheology/mu_of_i.h>

namespace granular::continuum
{
  // The laws these flows are exact for.
  using rheology::LinearDilatancy;
  using rheology::MuOfI;
  using rheology::MuOfIParameters;

  /// A layer of depth h on a slope θ (inclined chute).
  struct ChuteGeometry
  {
    double depth          = 0.01;  ///< h [m]
    double angle          = 0.4;   ///< θ [rad]
    double solid_fraction = 0.6;   ///< φ [-], uniform
    double gravity        = 9.81;  ///< g [m/s^2]
  };

  /**
   * @brief Steady uniform μ(I) flow down an incline: the Bagnold profile
   * (GDR MiDi 2004; Silbert et al. 2001; Jop et al. 2006).
   *
   * P = φ ρ_p g cosθ (h − z), τ = φ ρ_p g sinθ (h − z), so μ = tanθ and
   * I(θ) = I_0 (tanθ − μ_s)/(μ_2 − tanθ) is uniform, γ̇ = I sqrt(P/ρ_p)/d and
   * u(z) = (2/3) I sqrt(φ g cosθ) h^{3/2}/d [1 − (1 − z/h)^{3/2}].
   * tanθ ≤ μ_s: the static state (u = 0). tanθ ≥ μ_2: no steady flow exists,
   * the constructor throws NumericalFailure.
   */
  class BagnoldProfile
  {
  public:
    BagnoldProfile(const MuOfIParameters &law, const ChuteGeometry &geometry);
    /**
     * The same balance for the friction law a MuOfI actually uses: with
     * barker-gray, I(θ) = A exp(−α/tan²θ) below I_1^N and no static state
     * (μ → 0 as I → 0). The smoothing regularisations and the cap act only
     * at rest and are ignored here.
     */
    BagnoldProfile(const MuOfI &law, const ChuteGeometry &geometry);

    bool   flowing() const { return I > 0.0; }
    double inertial_number() const { return I; }
    double velocity(double z) const;
    double shear_rate(double z) const;
    double pressure(double z) const;
    double shear_stress(double z) const;
    double surface_velocity() const { return velocity(geo.depth); }
    /// Depth-averaged velocity, (3/5) u(h).
    double mean_velocity() const { return 0.6 * surface_velocity(); }

  private:
    /// Validates and sets I from μ = tan θ, given the law's inverse.
    template <typename Inverse>
    void solve_for_inertial_number(const Inverse &inverse, double static_friction);

    MuOfIParameters prm;
    ChuteGeometry   geo;
    double          I = 0.0;
  };

  /// Uniform simple shear at imposed normal stress P and shear rate γ̇.
  struct PlaneShearState
  {
    double inertial_number = 0.0; ///< I [-]
    double friction        = 0.0; ///< μ(I) [-]
    double shear_stress    = 0.0; ///< τ = μ(I) P [Pa]
    double viscosity       = 0.0; ///< τ/γ̇ [Pa s]
    double solid_fraction  = 0.0; ///< φ(I) [-]
  };

  /// Plane shear of the plain μ(I) law; InputError for γ̇ ≤ 0 or P ≤ 0.
  PlaneShearState plane_shear(const MuOfIParameters &law,
                              const LinearDilatancy &dilatancy,
                              double                 pressure,
                              double                 shear_rate);

  /**
   * @brief Pressure-driven Bingham flow between walls at y = ±H (plane
   * Poiseuille): τ(y) = G y, rigid plug for |y| ≤ y_0 = τ_y/G,
   * u(y) = (G/2μ_p)(H² − y²) − (τ_y/μ_p)(H − |y|) outside it
   * (Bird, Dai & Yarusso 1983). τ_y = 0 is Newtonian Poiseuille; y_0 ≥ H
   * means no flow.
   */
  class BinghamPoiseuille
  {
  public:
    /// @param half_width H [m] @param pressure_gradient G = −dp/dx [Pa/m] > 0
    /// @param yield_stress τ_y [Pa] ≥ 0 @param plastic_viscosity μ_p [Pa s] > 0
    BinghamPoiseuille(double half_width,
                      double pressure_gradient,
                      double yield_stress,
                      double plastic_viscosity);

    double plug_half_width() const { return y0; }
    bool   flowing() const { return y0 < H; }
    double velocity(double y) const;
    double shear_rate(double y) const; ///< |du/dy|
    /// Flow rate per unit depth, ∫_{−H}^{H} u dy [m^2/s].
    double flow_rate() const;
    /// Bingham number τ_y H / (μ_p U) with U the mean velocity of the Newtonian flow.
    double bingham_number() const;

  private:
    double H, G, tau_y, mu_p, y0;
  };

  /// Newtonian plane Poiseuille flow u = (G/2η)(H² − y²).
  double newtonian_poiseuille_velocity(double half_width,
                                       double pressure_gradient,
                                       double viscosity,
                                       double y);

  /**
   * Start-up from rest of a Newtonian layer on an incline (Stokes' first
   * problem in a finite layer, no-slip base, stress-free top): with
   * ν = η/(φρ), A = g sinθ/ν and λ_n = (2n+1)π/(2h),
   * u = A (h z − z²/2) − Σ_n (2A/(h λ_n³)) sin(λ_n z) exp(−ν λ_n² t).
   * Summed until the terms fall below 1e-16 of the steady surface velocity.
   */
  double newtonian_startup_velocity(const ChuteGeometry &geometry,
                                    double               grain_density,
                                    double               viscosity,
                                    double               z,
                                    double               t);
} // namespace granular::continuum

#endif
