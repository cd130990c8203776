#ifndef granular_cg_fields_h
#define granular_cg_fields_h

/**
 * @file
 * The coarse-grained fields at one evaluation point (Goldhirsch 2010,
 * thesis Eq. 3.1-3.3, 3.16, 5.11, 6B1-6B5).
 *
 * Sign convention: COMPRESSIVE POSITIVE, as the thesis' pressures are.
 *   contact stress  sigma_c = - sum_contacts f_i (x) b_ij  int_0^1 G(r - r_i - s b_ij) ds
 *   kinetic stress  sigma_k = + sum_i m_i u'_i (x) u'_i G(r - r_i)
 * with f_i the force on i, b_ij the branch from i to j (or to the wall
 * contact point) and u'_i = v_i - u(r) the fluctuation about the CG velocity
 * at the evaluation point. A repulsive contact then gives sigma_c > 0 and a
 * granular gas sigma_k > 0. (Goldhirsch's and the thesis' Eq. 3.16 carry
 * the tension-positive sign, -sum m u'u' G; this is minus that.) The first
 * index is the force (momentum) direction, the second the branch direction;
 * frictional contacts make sigma_c asymmetric and it is kept so.
 *
 * Units are those of dim = 3; with disks (dim = 2) densities are per m^2
 * and stresses in N/m (the column names say so).
 */

#include <Eigen/Core>

#include <string>
#include <vector>

namespace granular::cg
{
  struct Fields
  {
    double          number_density = 0.0;                      ///< 1/m^3
    double          density        = 0.0;                      ///< kg/m^3
    double          solid_fraction = 0.0;                      ///< particle volume per volume
    Eigen::Vector3d momentum       = Eigen::Vector3d::Zero();  ///< kg/(m^2 s)
    /// momentum / density; defined as 0 where the density is 0 (no particle
    /// within reach of the kernel), so empty regions never yield NaN.
    Eigen::Vector3d velocity       = Eigen::Vector3d::Zero();  ///< m/s
    Eigen::Matrix3d contact_stress = Eigen::Matrix3d::Zero();  ///< Pa
    Eigen::Matrix3d kinetic_stress = Eigen::Matrix3d::Zero();  ///< Pa
    /// Thesis Eq. 5.11 with kernel weights: (dim/2) T = sum G m |u'|^2/2 / sum G,
    /// i.e. the mean fluctuation kinetic energy per particle and degree of
    /// freedom (J); a Heaviside kernel gives Eq. 5.11 literally. 0 where
    /// there are no particles.
    double temperature = 0.0; ///< J
    /// The mass-specific temperature tr(sigma_k) / (dim rho) (Goldhirsch,
    /// MercuryDPM); equals temperature / m for equal masses. 0 where rho = 0.
    double specific_temperature = 0.0; ///< m^2/s^2
    /// d u_alpha / d x_beta (1/s), only if CoarseGrainingOptions::
    /// velocity_gradient: sum_i m_i (v_i - u) (x) grad G / rho, rescaled by
    /// Kernel::gradient_normalisation() so that linear fields come out
    /// exactly. A profile resolves only the column of its axis; 0 where
    /// rho = 0.
    Eigen::Matrix3d velocity_gradient = Eigen::Matrix3d::Zero();
    /// φ_s of each type in CoarseGrainingOptions::species_types, same order
    /// (empty without species): φ_s = Σ_{i of type s} V_i G(r − r_i).
    std::vector<double> species_solid_fraction{};

    /// φ_s / φ of the k-th listed type (e.g. the heavy fraction φ_heavy/φ);
    /// 0 where φ = 0.
    double species_fraction(std::size_t k) const
    {
      return solid_fraction > 0.0 ? species_solid_fraction.at(k) / solid_fraction : 0.0;
    }

    Eigen::Matrix3d stress() const { return contact_stress + kinetic_stress; }
    /// P = tr(sigma) / dim (thesis 6B: P = (sxx + syy + szz) / 3).
    double pressure(int dim = 3) const;
    double contact_pressure(int dim = 3) const;
  };

  /// Column names with units of flatten(): "n_per_m3", "rho_kg_per_m3", "phi",
  /// "ux_m_per_s"..., "sxz_Pa" (total), "csxz_Pa" (contact), "ksxz_Pa"
  /// (kinetic), "P_Pa", "Pc_Pa", "T_J", "T_m2_per_s2", with `gradient`
  /// the velocity gradient "dux_dz_per_s"..., and for each of `species_types`
  /// "phi_type<t>" and then for each "fraction_type<t>" (φ_s/φ).
  std::vector<std::string> field_names(int dim = 3, bool gradient = false,
                                       const std::vector<int> &species_types = {});

  /// The fields in the order of field_names(dim, gradient, species_types);
  /// `species_types` must be those the fields were computed with.
  std::vector<double> flatten(const Fields &f, int dim = 3, bool gradient = false,
                              const std::vector<int> &species_types = {});
} // namespace granular::cg

#endif
