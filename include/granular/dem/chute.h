#ifndef granular_dem_chute_h
#define granular_dem_chute_h

/**
 * @file
 * The periodic rough-based DEM chute of thesis ch. 2 and 5 (Silbert et al.
 * 2001): a box periodic in x (flow) and y, a flat floor under a rough base
 * of glued spheres (rough_base.h), gravity tilted by the inclination θ to
 * g (sin θ, 0, −cos θ), and the mobile spheres of species 0 on a loose
 * lattice above the base (bed.h), given a small random velocity, to settle
 * and flow. Shared by the dem_chute and dem_intruder_chute scenes; their
 * parameter files declare the geometry with declare_chute_geometry()
 * (parameters.h).
 */

#include <granular/dem/layering.h>
#include <granular/dem/material.h>
#include <granular/dem/rough_base.h>
#include <granular/dem/system.h>

#include <array>
#include <random>
#include <vector>

namespace granular::dem
{
  /// The chute's geometry, lengths in diameters d of species 0.
  struct ChuteGeometry
  {
    double          length = 10, width = 10, depth = 16; ///< [d] L_x, L_y, nominal depth
    double          inclination = 24;                    ///< [deg] θ
    RoughBase::Kind base = RoughBase::Kind::lattice;
    double          base_diameter = 2, base_roughness = 0.1; ///< [d], [d_w]
    double          base_coverage = 0.5;                     ///< [-] (random base)
    double          initial_solid_fraction = 0.57;           ///< [-] turns Depth into a number
  };

  /// What build_chute() made.
  struct Chute
  {
    DemSystem       system;
    RoughBaseResult base;           ///< base.mean_top is the floor level z_base
    std::size_t     n_mobile = 0;   ///< spheres of species 0 above the base
    double          diameter = 0.0; ///< [m] d of species 0
    double          length = 0.0, width = 0.0; ///< [m] L_x, L_y
  };

  /**
   * Builds the chute: the domain, the floor wall, the base (random numbers
   * first), then n = φ_0 L_x L_y Depth/(π d³/6) spheres of species 0 with
   * diameters from `bed_size` and velocities of up to 0.05 sqrt(g d) per
   * component (random numbers per sphere: diameter, then v_x, v_y, v_z).
   * `species` is the system's species list (species 0 the bed's and the
   * base's); `settings.gravity` gives |g|, which is tilted by θ.
   * `extra_height` [m] enlarges the box above the layer.
   */
  Chute build_chute(const ChuteGeometry &geometry, const std::vector<Material> &species,
                    const SpeciesSize &bed_size, const SpringCoefficients &springs,
                    const ContactModelKeywords &model, const DemSystemOptions &settings,
                    std::mt19937_64 &rng, double extra_height = 0.0);

  /// Mass-weighted mean velocity along x [m/s] and kinetic energy per unit
  /// mass [m²/s²] of the moving particles.
  struct FlowState
  {
    double mean_velocity  = 0.0;
    double kinetic_energy = 0.0;
  };
  FlowState mean_flow_state(const ParticleSet &particles);

  /**
   * Layering (layering.h) of the flow along z, layer spacings 0.6–1.2 d
   * (121 samples): [0] within `margin` [m] above the base z_base, [1] in
   * the bulk above that up to `top` − margin. An ordered flow over an
   * ordered base shows here while it fails to settle.
   */
  std::array<Layering, 2> chute_layering(const ParticleSet &particles, double z_base, double margin, double top,
                                         double diameter);
} // namespace granular::dem

#endif
