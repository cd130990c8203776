#ifndef granular_dem_rough_base_h
#define granular_dem_rough_base_h

/**
 * @file
 * Rough walls made of glued spheres (DemSystem::add_fixed_particle), for 3D
 * systems whose up axis is z and whose horizontal axes x and y are periodic:
 *
 * - the rough base of a chute (docs/theory/dem.md §11), either a touching
 *   square lattice of spheres at random heights (an ordered base) or a
 *   disordered base: spheres placed by random sequential addition (RSA) of
 *   non-overlapping projected disks up to a given projected coverage, at
 *   random heights;
 * - a staggered layer of glued spheres, the rough walls of the shear cell
 *   (docs/theory/calibration.md §10).
 *
 * Both draw their random numbers from the caller's generator in a fixed
 * order, so a scene that switches to them gets the same walls bit for bit.
 */

#include <granular/dem/system.h>

#include <random>
#include <string>
#include <vector>

namespace granular::dem
{
  struct RoughBase
  {
    enum class Kind
    {
      lattice, ///< touching square lattice, round(L_a / d_w) spheres per axis
      random   ///< random sequential addition at `coverage`
    };
    Kind   kind      = Kind::lattice;
    double diameter  = 1e-2; ///< [m] d_w of the glued spheres
    /// [d_w] heights: centre at z0 + d_w/2 (1 + roughness (1 + u)), u uniform
    /// in [-1, 1], so the tops lie within [z0 + d_w, z0 + d_w (1 + roughness)].
    double roughness = 0.1;
    /// [-] random only: projected area fraction N π d_w²/4 / (L_x L_y) to
    /// reach; RSA of disks jams at 0.547, so at most 0.5 is accepted.
    double coverage  = 0.5;
    double z0        = 0.0; ///< [m] the floor the spheres stand on
    int    species   = 0;

    /// "lattice" or "random"; InputError naming `entry` otherwise.
    static Kind parse_kind(const std::string &name, const std::string &entry);
  };

  struct RoughBaseResult
  {
    std::size_t first    = 0;   ///< index of the first glued sphere
    std::size_t count    = 0;   ///< number of glued spheres
    double      mean_top = 0.0; ///< [m] mean height of their tops (the floor level z_base)
    double      coverage = 0.0; ///< [-] projected area fraction reached
  };

  /**
   * Adds the base over the horizontal rectangle [lo, hi) (x and y; the
   * lengths of the periodic domain). Lattice: random numbers one per sphere
   * (its height), a (x index) outer, b inner. Random: for every attempt two
   * (x, y) and, when accepted, one for the height; a candidate is accepted if
   * its projected distance to every sphere already placed, through the
   * periodic faces, is at least d_w. InputError for a coverage outside
   * (0, 0.5] or one that RSA does not reach within 10⁶ + 1000 N attempts.
   */
  RoughBaseResult add_rough_base(DemSystem &system, const Vector3 &lo, const Vector3 &hi,
                                 const RoughBase &base, std::mt19937_64 &rng);

  /**
   * A layer of glued spheres of `radius` on a staggered n_x × n_y lattice over
   * [lo, hi): sphere (a, b) at x = lo_x + (a + 1/2) L_x/n_x,
   * y = lo_y + (b + 1/2 (1 + (a mod 2)/2)) L_y/n_y, z = z0 + jitter u, u
   * uniform in [-1, 1] (one random number per sphere, a outer, b inner).
   * Returns the indices of the spheres (for add_glued_group).
   */
  std::vector<std::size_t> add_staggered_glued_layer(DemSystem &system, const Vector3 &lo,
                                                     const Vector3 &hi, int n_x, int n_y, double z0,
                                                     double radius, double jitter, int species,
                                                     std::mt19937_64 &rng);
} // namespace granular::dem

#endif
