#ifndef granular_segregation_thermal_lift_h
#define granular_segregation_thermal_lift_h

/**
 * @file
 * Chapter 5's lift on an intruder in a dense shear flow, a buoyancy from
 * the change the intruder makes to the granular pressure and temperature
 * where it sits (extending Trujillo & Herrmann 2003, thesis Eq. 5.12–5.33).
 *
 * State 0 is the flow without the intruder, state 1 with it, both
 * coarse-grained at the intruder's position: ΔP = P_1 − P_0,
 * ΔT = T_1 − T_0. With n = n(P, T), a constant expansion coefficient
 * α = 1/T_0 and compressibility k_p = 1/P_0 (Eq. 5.22, 5.27), the bulk
 * density in the intruder's place changes by
 *   ρ_1/ρ_0 = exp(−ΔT/T_0 + ΔP/P_0)                              (Eq. 5.18)
 * and the bed outside pushes on it with the difference
 *   F_nb = (1 − e^{−ΔT/T_0 + ΔP/P_0}) φ ρ_p g V_I.              (Eq. 5.20, 5.28)
 * (Eq. 5.28 and 5.30 print +ΔT/T_0 in the exponent; 5.18, 5.20 and
 * 5.31–5.33 have the −ΔT/T_0 that the integration gives, used here.)
 * The spring force measured in DEM is F_nb/a with a = 0.55 ± 0.035 ≈ φ
 * (Eq. 5.29), so φ drops out, and adding the weight of a bed-particle-dense
 * intruder gives the lift
 *   F_lift = (2 − e^{−ΔT/T_0 + ΔP/P_0}) ρ_p g V_I,              (Eq. 5.31)
 *   F_lift/(ρ_I g V_I) = (2 − e^{−ΔT/T_0 + ΔP/P_0}) ρ_p/ρ_I.    (Eq. 5.32–5.33)
 * Heating (ΔT > 0) and a pressure deficit (ΔP < 0) lift; cooling and excess
 * pressure sink. The thesis finds ΔT < 0 growing with d_I/d_p (why large
 * intruders sink) and ΔP < 0 for d_I/d_p < 4, → 0 beyond (Fig. 5.9).
 */

#include <granular/segregation/bed.h>

namespace granular::segregation
{
  /// The intruder's disturbance of the flow, relative to the reference.
  struct ThermalPerturbation
  {
    double pressure_change    = 0.0; ///< ΔP/P_0 [-]
    double temperature_change = 0.0; ///< ΔT/T_0 [-]
  };

  /// Coarse-grained granular pressure and temperature at one point.
  struct CoarseGrainedState
  {
    double pressure    = 0.0; ///< P [Pa]
    double temperature = 0.0; ///< T [J] (thesis Eq. 5.11; cg::Fields::temperature)
  };

  /// ΔP/P_0 and ΔT/T_0 from the reference state (P_0 > 0, T_0 > 0) and the
  /// state with the intruder (P_1 ≥ 0, T_1 ≥ 0), all finite.
  ThermalPerturbation thermal_perturbation(const CoarseGrainedState &reference,
                                           const CoarseGrainedState &with_intruder);

  /// ρ_1/ρ_0 = exp(−ΔT/T_0 + ΔP/P_0) [-] (Eq. 5.18).
  double density_change(const ThermalPerturbation &perturbation);

  /// F_nb = (1 − ρ_1/ρ_0) φ ρ_p g V_I [N] (Eq. 5.28 as derived from 5.18).
  double net_buoyancy_force(const ThermalPerturbation &perturbation, const Bed &bed,
                            const Intruder &intruder);

  /// F_lift = (2 − ρ_1/ρ_0) ρ_p g V_I [N] (Eq. 5.31); independent of ρ_I.
  double thermal_lift(const ThermalPerturbation &perturbation, const Bed &bed,
                      const Intruder &intruder);

  /// F_lift/(ρ_I g V_I) = (2 − ρ_1/ρ_0) ρ_p/ρ_I [-] (Eq. 5.33) for the
  /// density ratio ρ_I/ρ_p > 0; > 1 rises, < 1 sinks.
  double normalised_thermal_lift(const ThermalPerturbation &perturbation, double density_ratio);

  /// Eq. 5.33 evaluated from the coarse-grained fields of the reference
  /// and intruder runs at the intruder's position.
  double normalised_thermal_lift(const CoarseGrainedState &reference,
                                 const CoarseGrainedState &with_intruder, double density_ratio);
} // namespace granular::segregation

#endif
