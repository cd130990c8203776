#ifndef granular_continuum_chute_startup_reference_h
#define granular_continuum_chute_startup_reference_h

/**
 * @file
 * Transient reference for the FE solver: the 1D start-up of a uniform chute
 * flow, solved by an independent method (finite volumes in z, SUNDIALS
 * ARKStep DIRK in t). A reference of the continuum side (it takes any
 * rheology::ViscosityLaw), not a law itself.
 *
 *   φ ρ_p ∂u/∂t = ∂τ/∂z + φ ρ_p g sinθ,   τ = η(|∂u/∂z|, P) ∂u/∂z,
 *   P = φ ρ_p g cosθ (h − z),  u(0) = 0,  τ(h) = 0.
 *
 * Nodes z_i = i h/N, i = 0..N; the stress lives on the faces z_{i+1/2};
 * the top node has a half cell. At steady state the face stresses equal the
 * exact lithostatic ones, so the steady error is the midpoint rule applied
 * to γ̇(z) (order 2 for smooth γ̇, 3/2 for the Bagnold γ̇ ∝ sqrt(h − z)).
 */

#include <granular/continuum/exact_solutions.h>
#include <granular/rheology/viscosity_law.h>

#include <memory>
#include <vector>

namespace granular::continuum
{
  struct ChuteStartupOptions
  {
    continuum::ChuteGeometry geometry;
    double        grain_density      = 2450.0; ///< ρ_p [kg/m^3]
    unsigned int  n_cells            = 40;     ///< N
    double        relative_tolerance = 1e-8;   ///< ARKode rtol
    double        absolute_tolerance = 1e-10;  ///< ARKode atol [m/s]
    long          max_steps          = 200000; ///< per advance_to() call
  };

  /// Work counters of the ARKode integration so far.
  struct ChuteStartupStatistics
  {
    long steps = 0, failed_steps = 0, newton_iterations = 0, jacobian_evaluations = 0;
  };

  class ChuteStartup1D
  {
  public:
    /// Starts from rest, u = 0. The law must outlive this object.
    ChuteStartup1D(const rheology::ViscosityLaw &law, const ChuteStartupOptions &settings);
    /// Starts from the given nodal velocities (size n_cells + 1, u[0] = 0).
    ChuteStartup1D(const rheology::ViscosityLaw &law,
                   const ChuteStartupOptions &settings,
                   const std::vector<double>  &initial_velocity);
    ~ChuteStartup1D();
    ChuteStartup1D(const ChuteStartup1D &)            = delete;
    ChuteStartup1D &operator=(const ChuteStartup1D &) = delete;

    /// Integrates to time t ≥ time(); NumericalFailure if ARKode fails.
    void advance_to(double t);

    double                     time() const;
    const std::vector<double> &nodes() const { return z; }
    /// u at the nodes at time(), u[0] = 0 (no slip).
    std::vector<double> velocity() const;
    ChuteStartupStatistics statistics() const;

  private:
    struct Integrator; // SUNDIALS state, kept out of this header
    void start(const std::vector<double> &initial_velocity);

    const rheology::ViscosityLaw &law;
    ChuteStartupOptions       settings;
    std::vector<double>        z;
    std::unique_ptr<Integrator> integrator;
  };
} // namespace granular::continuum

#endif
