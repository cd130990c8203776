#ifndef granular_analysis_fingering_parameters_h
#define granular_analysis_fingering_parameters_h

/**
 * @file
 * The entries of a fingering analysis that every scene measuring fingering
 * (rayleigh_taylor, dem_fingering) declares the same way: the growth-rate
 * fit, and subsection "Yield criterion" of Y = φ(ρ_H − ρ_L) g λ_c/(μ_s P).
 */

#include <granular/analysis/fingering_analysis.h>

#include <optional>

namespace dealii
{
  class ParameterHandler;
}

namespace granular
{
  /// Declares Fit start time, Fit amplitude limit, Linear regime limit,
  /// Resolved factor and Minimum wavelength in the current subsection.
  void declare_fingering_fit_parameters(dealii::ParameterHandler &prm);
  /// Reads them back from the current subsection. Minimum wavelength 0
  /// stays 0: the scene puts in its own resolution limit.
  analysis::FingeringFitParameters parse_fingering_fit_parameters(dealii::ParameterHandler &prm);

  /// What subsection "Yield criterion" holds.
  struct YieldCriterionParameters
  {
    /// μ_s > 0 of τ_y = μ_s P; empty for 'law': the heavy medium's μ(I)
    /// μ_s where the scene has one, else the thesis' 0.38.
    std::optional<double> static_friction;
    double                critical_value = 15.7; ///< Y_c > 0
    /// μ_s: the number, or `law_value` for 'law'.
    double static_friction_or(double law_value) const { return static_friction.value_or(law_value); }
  };
  /// The thesis' μ_s, used for 'law' where there is no μ(I) law.
  constexpr double thesis_static_friction = 0.38;

  /// Declares subsection "Yield criterion" (Static friction, Critical value) at the current level.
  void declare_yield_criterion_parameters(dealii::ParameterHandler &prm);
  /// Reads it back; InputError naming the entry for a Static friction that
  /// is neither 'law' nor a number > 0.
  YieldCriterionParameters parse_yield_criterion_parameters(dealii::ParameterHandler &prm);
} // namespace granular

#endif
