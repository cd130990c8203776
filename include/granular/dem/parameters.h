#ifndef granular_dem_parameters_h
#define granular_dem_parameters_h

/**
 * @file
 * The DEM's entries in a deal.II parameter file, subsection "DEM" (ASPECT
 * style: declare_parameters / parse_parameters). Only parameters.cc sees
 * deal.II; the physics never does. Entry list: docs/theory/dem.md.
 */

#include <granular/dem/chute.h>
#include <granular/dem/contact_model.h>
#include <granular/dem/material.h>
#include <granular/dem/system.h>

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace granular::dem
{
  struct DemParameters
  {
    static constexpr int max_species = 4;

    ContactModelKeywords     model;
    SpringCoefficients       springs;
    std::vector<Material>    species{Material{}};
    std::vector<SpeciesSize> sizes{SpeciesSize{}};
    DemSystemOptions              settings;

    static void declare_parameters(dealii::ParameterHandler &prm);
    /// Reads subsection "DEM"; inconsistent values are an InputError naming the entry.
    void parse_parameters(dealii::ParameterHandler &prm);
  };

  /// The chute geometry's entries (Length, Width, Depth, Inclination, Base,
  /// Base particle diameter, Base roughness, Base coverage, Initial solid
  /// fraction) in the subsection the caller has entered, with `defaults`.
  void declare_chute_geometry(dealii::ParameterHandler &prm, const ChuteGeometry &defaults = {});
  /// Reads them back; `section` ("DEM chute") names the entries in errors.
  ChuteGeometry parse_chute_geometry(dealii::ParameterHandler &prm, const std::string &section);
} // namespace granular::dem

#endif
