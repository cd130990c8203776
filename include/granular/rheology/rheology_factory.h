#ifndef granular_rheology_rheology_factory_h
#define granular_rheology_rheology_factory_h

/**
 * @file
 * Builds the viscosity law named in a parameter file (ASPECT style: the
 * component declares and parses its own entries, subsection "Rheology").
 *
 *   subsection Rheology
 *     set Law            = newtonian | bingham | herschel_bulkley | mu(I)
 *     set Regularization = none | viscosity cap | bercovier-engelman
 *                          | papanastasiou | barker-gray
 *     set Regularization shear rate = ...   # ε [1/s]
 *     set Maximum viscosity         = ...   # η_max [Pa s]
 *     set Barker-Gray alpha         = ...   # α [-]
 *     subsection Newtonian        ... end
 *     subsection Bingham          ... end
 *     subsection Herschel-Bulkley ... end
 *     subsection mu(I)            ... end   # names fixed: the DEM calibration writes them
 *     subsection Dilatancy        ... end
 *   end
 *
 * docs/theory/rheology.md lists every entry and which regularisation to
 * use when.
 */

#include <granular/rheology/dilatancy.h>
#include <granular/rheology/herschel_bulkley.h>
#include <granular/rheology/mu_of_i.h>
#include <granular/rheology/regularization.h>
#include <granular/rheology/viscosity_law.h>

#include <memory>
#include <optional>
#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace granular::rheology
{
  /// Declares subsection "Rheology" and everything below it.
  void declare_rheology_parameters(dealii::ParameterHandler &prm);

  /**
   * What subsection "Rheology" says about the law it selects: the keyword
   * of "Rheology/Law" and that law's constants (validated), so that a scene
   * comparing with a closed-form solution takes them from here instead of
   * reading the entries a second time. Laws are chosen from one keyword
   * table (rheology_factory.cc).
   */
  struct RheologyParameters
  {
    std::string law_name;        ///< newtonian | bingham | herschel_bulkley | mu(I)
    double      viscosity = 0.0; ///< newtonian: η [Pa s]
    /// bingham (consistency = plastic viscosity μ_p, flow index 1) and
    /// herschel_bulkley.
    HerschelBulkleyParameters      yield_stress_law;
    std::optional<Regularization>  regularization; ///< every law but newtonian
    std::optional<MuOfIParameters> mu_of_i;        ///< mu(I)

    /// The law of these constants; InputError for a regularisation that
    /// does not apply to it.
    std::unique_ptr<ViscosityLaw> create_law() const;
  };

  /// The constants of the selected law, nothing built.
  RheologyParameters parse_rheology_parameters(dealii::ParameterHandler &prm);

  /// The law the factory built and the constants it was built from.
  struct Rheology
  {
    RheologyParameters            parameters;
    std::shared_ptr<ViscosityLaw> law;
  };

  /**
   * The law selected by "Rheology/Law" with the selected regularisation,
   * and its constants. Throws InputError for inconsistent values (e.g.
   * μ_2 ≤ μ_s) or for a regularisation that does not apply to the law.
   */
  Rheology create_rheology(dealii::ParameterHandler &prm);

  /// create_rheology(prm).law alone.
  std::unique_ptr<ViscosityLaw> create_viscosity_law(dealii::ParameterHandler &prm);

  /// The regularisation entries of subsection "Rheology" (type, ε, η_max,
  /// α; validated), e.g. to build one law with several regularisations.
  Regularization parse_regularization_parameters(dealii::ParameterHandler &prm);
  /// The constants of subsection "Rheology/mu(I)" (validated).
  MuOfIParameters parse_mu_of_i_parameters(dealii::ParameterHandler &prm);

  /// The constants of subsection "Rheology/Dilatancy" (validated).
  LinearDilatancy create_dilatancy_law(dealii::ParameterHandler &prm);
} // namespace granular::rheology

#endif
