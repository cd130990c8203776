#ifndef granular_dem_shear_cell_h
#define granular_dem_shear_cell_h

/**
 * @file
 * The plane shear cell of the dem_shear_cell scene (docs/theory/
 * calibration.md §10): a box periodic in x and y, a fixed bottom wall and a
 * top wall of glued spheres (rough_base.h's staggered layer), the top one a
 * glued group to be driven along x and servo-controlled along z
 * (servo.h), and the mobile spheres of species 0 on a loose lattice
 * between them (bed.h).
 */

#include <granular/dem/material.h>
#include <granular/dem/system.h>

#include <functional>
#include <random>
#include <vector>

namespace granular::dem
{
  class LoadServo;

  /// The cell's geometry, lengths in mean diameters d of species 0.
  struct ShearCellGeometry
  {
    double length_x = 6, length_y = 6; ///< [d] L_x, L_y
    double height         = 18;        ///< [d] nominal height of the packing
    double wall_roughness = 0.2;       ///< [d] vertical jitter of the wall spheres
  };

  /// What build_shear_cell() made.
  struct ShearCell
  {
    DemSystem                system;
    std::size_t              top_group = 0;   ///< the glued group of the top wall
    std::vector<std::size_t> top_members;     ///< its spheres
    std::size_t              n_wall    = 0;   ///< spheres per wall
    std::size_t              n_mobile  = 0;   ///< mobile spheres
    double                   z_bottom  = 0.0; ///< [m] mean centre height of the bottom wall
    double                   top_mass  = 0.0; ///< [kg] mass of the top wall's spheres

    /// [m] mean centre height of the top wall.
    double top_height() const;
    /// [m] top_height() − z_bottom.
    double gap() const;
  };

  /**
   * Builds the cell: the bottom wall layer at z = 0 (spheres of d/2 radius,
   * L_x/d × L_y/d of them, one random number each), then n_x n_y n_z
   * spheres of radius d/2 (1 + p u) on a loose lattice 1.05 d (1 + p)
   * apart with velocities 0.01 `speed` (u, u, u) (u uniform in [-1, 1]),
   * then the top wall layer above them, made a glued group.
   */
  ShearCell build_shear_cell(const ShearCellGeometry &geometry, const std::vector<Material> &species,
                             const SpeciesSize &size, const SpringCoefficients &springs,
                             const ContactModelKeywords &model, const DemSystemOptions &settings, double speed,
                             std::mt19937_64 &rng);

  /**
   * Advances the cell `steps` DEM steps with its top wall under `servo`
   * along z (the servo sees the wall's contact force after each step) and
   * moving along x at x_velocity(t) [m/s], t the system's time after the
   * step. Returns the wall's contact force along z averaged over the steps
   * [N]: the load the servo is holding, which the scene compares with P A.
   */
  double advance_with_servo(ShearCell &cell, LoadServo &servo, std::size_t steps,
                            const std::function<double(double t)> &x_velocity);

  /**
   * Normal stiffness [N/m] of a typical contact between two spheres of
   * diameter d carrying `force`: k_n for the linear spring (hooke); for
   * Hertz the tangent stiffness dF/dδ at that force, 2 Y* sqrt(R* δ) with
   * Y* = E/(2(1 − ν²)) and R* = d/4 (hertz/material), 3/2 K_n sqrt(δ) for
   * the tabulated constant (hertz).
   */
  double typical_contact_stiffness(const ContactModelKeywords &model, const Material &material,
                                   const SpringCoefficients &springs, double diameter, double force);
} // namespace granular::dem

#endif
