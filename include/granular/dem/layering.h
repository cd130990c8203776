#ifndef granular_dem_layering_h
#define granular_dem_layering_h

/**
 * @file
 * How strongly the moving particles stack in layers normal to an axis: the
 * density-oscillation amplitude of their centres,
 *
 *     L = max over a of |(1/N) Σ_i exp(2πi z_i / a)|,   a in [a_min, a_max],
 *
 * over the N moving particles with z_lo ≤ z_i ≤ z_hi. L = 1 for particles
 * in planes a apart, L ~ 1/√N for a disordered packing. A window of uniform
 * density W deep adds at most a/(π W) (the edges), about 0.015 for W = 20 d.
 * Monodisperse spheres over an ordered base can order into layers that slide
 * on one another and do not reach the steady dense flow of a disordered
 * packing (Silbert et al. 2002); L tells a run that did so from one that did
 * not (docs/theory/dem.md §11).
 */

#include <granular/dem/particles.h>

namespace granular::dem
{
  struct Layering
  {
    double      order   = 0.0; ///< [-] L, in [0, 1]
    double      spacing = 0.0; ///< [m] the a at which L is largest
    std::size_t count   = 0;   ///< N, the particles in the window
  };

  /// L over [z_lo, z_hi] along `axis` (0, 1, 2), a sampled at `samples`
  /// points evenly from a_min to a_max. Zero (order 0, count 0) for an
  /// empty window. InternalError for a_min <= 0, a_max < a_min, samples < 2.
  Layering layering(const ParticleSet &particles, int axis, double z_lo, double z_hi, double a_min,
                    double a_max, int samples = 81);
} // namespace granular::dem

#endif
