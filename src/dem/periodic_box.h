#ifndef granular_dem_periodic_box_h
#define granular_dem_periodic_box_h

// Private to src/dem: the plain periodic box of the hot loops (the force
// pass's pair separation, the kick-and-drift pass's displacement check).

#include <granular/dem/domain.h>

#include "hot_path.h"

#include <array>

namespace granular::dem
{
  /// Domain::minimum_image without Lees–Edwards, written out on plain
  /// numbers to be inlined (one shift at most, as there). A loop copies it
  /// into a local so that the compiler keeps it in registers and turns the
  /// shifts into selects.
  struct PeriodicBox
  {
    /// Periodic length and half of it; not periodic: 0 and +inf (no shift ever).
    std::array<double, 3> length{}, half{{infinite, infinite, infinite}};

    static PeriodicBox of(const Domain &box)
    {
      PeriodicBox b;
      for (int k = 0; k < 3; ++k)
        if (box.periodic[k])
          {
            b.length[k] = box.hi[k] - box.lo[k];
            b.half[k]   = 0.5 * b.length[k];
          }
      return b;
    }

    /// d = xi - xj, minimum image.
    GRANULAR_DEM_INLINE void separation(const double *xi, const double *xj, double *d) const
    {
      for (int k = 0; k < 3; ++k)
        {
          d[k] = xi[k] - xj[k];
          d[k] -= d[k] > half[k] ? length[k] : 0.0;
          d[k] += d[k] < -half[k] ? length[k] : 0.0;
        }
    }
  };
} // namespace granular::dem

#endif
