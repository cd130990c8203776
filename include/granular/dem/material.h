#ifndef granular_dem_material_h
#define granular_dem_material_h

/**
 * @file
 * Per-species material data and the per-pair coefficients a contact law
 * reads. Two ways of giving a contact law, as thesis ch. 2 and LIGGGHTS do:
 *  - material data (E, ν, e, μ per species), mixed into effective moduli
 *    Y* and G* for each species pair (Hertz/Mindlin models);
 *  - Table 2.1 style spring coefficients (k_n, k_t, γ_n, γ_t), one set for
 *    all pairs (linear spring–dashpot models).
 * Both sets live in PairCoefficients; each sub-model reads the fields it needs.
 */

#include <cmath>
#include <random>
#include <vector>

namespace granular::dem
{
  /// Material of one species (defaults: thesis Table 5.1 glass, E and ν of the LIGGGHTS reference case).
  struct Material
  {
    double density        = 2500.0; ///< [kg/m^3]
    double youngs_modulus = 5.0e7;  ///< [Pa]
    double poisson_ratio  = 0.3;    ///< [-]
    double restitution    = 0.88;   ///< [-] coefficient of normal restitution
    double friction       = 0.5;    ///< [-] Coulomb sliding friction μ
  };

  /**
   * Table 2.1 style coefficients shared by all pairs. Units follow thesis
   * Eq. 2.10/2.12: F = -k δ + 2 γ sqrt(m*) δ̇, hence γ in [kg^1/2/s].
   */
  struct SpringCoefficients
  {
    double k_n     = 6.41e4;          ///< [N/m] linear normal stiffness (Table 2.1)
    double K_n     = 1.83e7;          ///< [N/m^1.5] Hertz normal stiffness (Table 2.1 HSD)
    double k_t     = 2.0 / 7.0 * 6.41e4; ///< [N/m] linear tangential stiffness (2/7 k_n)
    double gamma_n = 0.0;             ///< [kg^1/2/s] normal damping of the "linear" damping model
    double gamma_t = 0.0;             ///< [kg^1/2/s] tangential damping (Table 2.1: 0)
  };

  /**
   * Everything a contact law may need about one pair of species (or a
   * species and a wall). The two `*_prefactor` fields are filled by the
   * damping and tangential sub-models once at set-up (prepare()), so the
   * logarithms and root finds of the restitution mapping never run per contact.
   */
  struct PairCoefficients
  {
    double youngs_eff  = 0.0; ///< [Pa] Y* = 1/((1-ν_i²)/E_i + (1-ν_j²)/E_j)
    double shear_eff   = 0.0; ///< [Pa] G* = 1/(2(2-ν_i)(1+ν_i)/E_i + ...)
    double restitution = 1.0; ///< [-] pair restitution e
    double friction    = 0.0; ///< [-] pair friction μ
    SpringCoefficients springs;
    double damping_prefactor    = 0.0; ///< [-] set by DampingModel::prepare
    double tangential_prefactor = 0.0; ///< [-] set by TangentialModel::prepare
  };

  /**
   * Mixing rules: effective moduli as in Hertz–Mindlin theory (thesis Eq.
   * 2.6 for Y*); e and μ of unlike species are arithmetic means (LIGGGHTS
   * takes a full per-type-pair matrix; a mean is the usual default when
   * only per-species values are known).
   */
  PairCoefficients mix(const Material &a, const Material &b, const SpringCoefficients &springs);

  /// β = ln e / sqrt(ln² e + π²) (thesis Eq. 2.4, LIGGGHTS); 0 for e = 1.
  double restitution_beta(double e);

  /**
   * Rayleigh time [s] of a sphere of radius r: π r sqrt(ρ/G) / (0.1631 ν + 0.8766),
   * G = E / (2(1+ν)). Often used as the time-step reference for Hertz contacts
   * (LIGGGHTS' check/timestep/gran); reported, the automatic dt uses the contact time.
   */
  double rayleigh_time(const Material &m, double radius);

  /// Per-species size distribution: d uniform in [d (1 - p), d (1 + p)].
  struct SpeciesSize
  {
    double diameter       = 5e-3; ///< [m]
    double polydispersity = 0.0;  ///< [-] p (thesis: 0.1)

    /// A diameter [m] drawn uniformly from [d (1 - p), d (1 + p)].
    template <class Random>
    double sample_diameter(Random &rng) const
    {
      std::uniform_real_distribution<double> u(1.0 - polydispersity, 1.0 + polydispersity);
      return diameter * u(rng);
    }
    double largest() const { return diameter * (1.0 + polydispersity); }
    /// Mean volume π <d³>/6 = π d³ (1 + p²)/6 (dimension 3) or mean area
    /// π <d²>/4 = π d² (1 + p²/3)/4 (dimension 2, disks) of the distribution.
    double mean_measure(int dimension) const
    {
      const double p2 = polydispersity * polydispersity;
      return dimension == 2 ? M_PI / 4.0 * diameter * diameter * (1.0 + p2 / 3.0)
                            : M_PI / 6.0 * diameter * diameter * diameter * (1.0 + p2);
    }
  };
} // namespace granular::dem

#endif
