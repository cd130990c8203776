#ifndef granular_segregation_chute_lift_measurement_h
#define granular_segregation_chute_lift_measurement_h

/**
 * @file
 * What the chute intruder scene (`dem_intruder_chute`, thesis ch. 5,
 * Fig. 5.1) measures, and the figures it makes of it
 * (docs/theory/segregation.md, "The chute scene"). In the reference run
 * without intruder (state 0): the Heaviside CG pressure P_0 and
 * temperature T_0 at the anchor height y_0, with the thesis' radii
 * w = (d_I + d_p)/2 for the stress and w = r_I + d_p for the temperature,
 * averaged over four points of the box; a Gaussian depth profile at y_0
 * (w = d_p/2, as dem_chute) for φ, γ̇, μ and P; and the weight per area of
 * the grains above y_0. In the intruder window: P_1 and T_1 at the
 * intruder, and the spring's extension. From both windows: the lift
 * F_lift = −(F_s + F_g) from the spring's mean force, ΔP/P_0 and ΔT/T_0,
 * all with batch-means standard errors, and the lift model (Eq. 5.33)
 * beside the comparison models.
 */

#include <granular/calibration/steady_state.h>
#include <granular/cg/coarse_grainer.h>
#include <granular/segregation/thermal_lift.h>

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <vector>

namespace granular::dem
{
  class DemSystem;
}

namespace granular::segregation
{
  /// Where the chute's CG probes sit [m].
  struct ChuteProbeLayout
  {
    double particle_diameter = 0; ///< d_p
    double intruder_diameter = 0; ///< d_I
    double length = 0, width = 0; ///< the periodic box along the flow (x) and across it (y)
    double anchor_height = 0;     ///< y_0: the anchor's z (absolute, not above the base)
    double gravity_normal = 0;    ///< g_y = g cos θ [m/s^2], for the overburden
  };

  /// One CG frame of the reference run, at the anchor height.
  struct ChuteReferenceFrame
  {
    double pressure = 0, temperature = 0; ///< P_0 [Pa], T_0 [J]: the four points' mean
    double solid_fraction = 0;            ///< φ of the depth profile
    double shear_rate = 0;                ///< γ̇ = ∂u_x/∂z [1/s] of the depth profile
    double friction = 0;                  ///< μ = τ/P of the depth profile (τ = −σ_xz)
    double profile_pressure = 0;          ///< P [Pa] of the depth profile
    double overburden = 0;                ///< weight per area of the moving grains above y_0 [Pa]
  };

  /// One CG frame at the intruder.
  struct ChuteIntruderFrame
  {
    double          pressure = 0, temperature = 0; ///< P_1 [Pa], T_1 [J]
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< the intruder's centre [m]
  };

  /// The coarse grainers of the chute scene.
  class ChuteProbes
  {
  public:
    explicit ChuteProbes(const ChuteProbeLayout &layout);
    /// The reference frame of `system` now (no intruder).
    ChuteReferenceFrame reference(const dem::DemSystem &system) const;
    /// P and T at particle `intruder` of `system` now.
    ChuteIntruderFrame at_intruder(const dem::DemSystem &system, std::size_t intruder) const;
    double stress_radius() const { return w_P; }      ///< (d_I + d_p)/2 [m]
    double temperature_radius() const { return w_T; } ///< r_I + d_p [m]

  private:
    ChuteProbeLayout             layout;
    double                       w_P, w_T;
    std::vector<Eigen::Vector3d> points;
    cg::CoarseGrainer            reference_P, reference_T, profile;
  };

  /// The series of both windows, one entry per CG frame or spring sample.
  struct ChuteLiftSamples
  {
    std::vector<double> P0, T0, solid_fraction, shear_rate, friction, profile_pressure, overburden;
    std::vector<double> P1, T1;
    std::vector<double> extension; ///< z − y_0 of the intruder [m], one per spring sample

    void add(const ChuteReferenceFrame &frame);
    void add(const ChuteIntruderFrame &frame);
  };

  /// The run's constants the figures need.
  struct ChuteLiftSetting
  {
    double   particle_diameter = 0, particle_density = 0; ///< d_p [m], ρ_p [kg/m^3]
    double   gravity_normal    = 0;                      ///< g_y = g cos θ [m/s^2]
    double   size_ratio = 0, density_ratio = 0;          ///< d_I/d_p, ρ_I/ρ_p
    double   stiffness  = 0;                             ///< k [N/m]
    unsigned sub_windows = 0;                            ///< batches of each window
  };

  /// The figures of one chute intruder run.
  struct ChuteLift
  {
    double                  weight = 0; ///< m_I g_y [N]
    calibration::BatchMeans extension;  ///< of the spring [m]
    double spring_force = 0, spring_force_standard_error = 0; ///< F_s = −k ⟨z − y_0⟩ [N]
    double lift = 0;                                          ///< F_lift = −F_s + m_I g_y [N]
    double lift_normalised = 0, lift_normalised_standard_error = 0; ///< F_lift/(m_I g_y)
    double lift_over_bed_weight = 0;                                ///< F_lift/(ρ_p g_y V_I)
    calibration::BatchMeans P0, T0, P1, T1;
    ThermalPerturbation     perturbation; ///< ΔP/P_0, ΔT/T_0 of the means
    double pressure_change_standard_error = 0, temperature_change_standard_error = 0; ///< the windows independent
    double overburden = 0, solid_fraction = 0, shear_rate = 0, friction = 0, inertial_number = 0; ///< at y_0
    double lift_model = 0;             ///< Eq. 5.33, over m_I g_y
    double lift_jing = 0;              ///< Jing et al., over m_I g_y
    double lift_classic_archimedes = 0; ///< φ ρ_p / ρ_I
    std::optional<double> neutral_density_ratio; ///< of the model, if it has one
    /// For d_I ≥ d_p only: φ_I of the sheared fit, and the van der Vaart
    /// lift over m_I g_y with its own and with the thesis' Saffman fit.
    std::optional<double> intruder_solid_fraction_fit, lift_van_der_vaart, lift_van_der_vaart_thesis_fit;
  };

  /// The figures of `samples`. Throws InputError for constants out of range.
  ChuteLift chute_lift(const ChuteLiftSamples &samples, const ChuteLiftSetting &setting);
} // namespace granular::segregation

#endif
