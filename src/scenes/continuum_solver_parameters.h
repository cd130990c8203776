#ifndef granular_scenes_continuum_solver_parameters_h
#define granular_scenes_continuum_solver_parameters_h

// The subsections every continuum scene reads besides its own, declared in
// one place and in one order (so that their parameter references list them
// alike): "Stokes solver", for a transient scene "Time stepping", and
// "Rheology". Each component parses its own (StokesParameters,
// TimeSteppingParameters, rheology::create_rheology or
// parse_rheology_parameters, as the scene needs the law or its constants).

#include <granular/continuum/stokes_parameters.h>
#include <granular/continuum/time_stepping_parameters.h>
#include <granular/rheology/rheology_factory.h>

namespace granular::scenes
{
  enum class Stepping
  {
    steady,
    transient
  };

  inline void declare_continuum_solver_parameters(dealii::ParameterHandler &prm, Stepping stepping)
  {
    continuum::StokesParameters::declare_parameters(prm);
    if (stepping == Stepping::transient)
      continuum::TimeSteppingParameters::declare_parameters(prm);
    rheology::declare_rheology_parameters(prm);
  }
} // namespace granular::scenes

#endif
