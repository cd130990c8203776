#ifndef granular_dem_sheared_assembly_h
#define granular_dem_sheared_assembly_h

/**
 * @file
 * The dense sheared assembly on which the Lees–Edwards images are checked
 * (tests/dem/test_lees_edwards.cc) and profiled
 * (bench/dem_lees_edwards_profile.cc): one definition for both.
 */

#include <granular/dem/system.h>

namespace granular::dem
{
  /// 256 frictional spheres (d = 5 mm ± 10 %) on an FCC lattice of 4³ cells,
  /// nearest neighbours 5.6 mm apart (φ ≈ 0.53), random velocities of 0.1 m/s,
  /// no gravity, in a cube (L = 31.7 mm = 6.3 d, returned in L) sheared by its
  /// Lees–Edwards images at `rate`. LSD with Table 2.1 stiffness, e = 0.88,
  /// μ = 0.5. With `ramp` the particles start on the imposed profile
  /// (LAMMPS `velocity ramp`).
  DemSystem sheared_assembly(double rate, unsigned threads, double &L, bool ramp);
} // namespace granular::dem

#endif
