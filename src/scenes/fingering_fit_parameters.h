#ifndef granular_scenes_fingering_fit_parameters_h
#define granular_scenes_fingering_fit_parameters_h

// The entries that steer the growth-rate analysis of a fingering run, the
// same names and defaults in every scene that measures fingering.

#include <granular/analysis/fingering_analysis.h>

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
  analysis::FingeringOptions parse_fingering_fit_parameters(dealii::ParameterHandler &prm);
} // namespace granular

#endif
