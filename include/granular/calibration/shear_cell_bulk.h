#ifndef granular_calibration_shear_cell_bulk_h
#define granular_calibration_shear_cell_bulk_h

/**
 * @file
 * The bulk fields of a DEM shear cell at one instant, from a Gaussian
 * coarse-grained z-profile between the walls (docs/theory/calibration.md
 * §10): what calibration::ShearCellSeries collects at every output step.
 */

#include <granular/dem/system.h>

namespace granular::calibration
{
  /// Profile means over the bulk window.
  struct BulkState
  {
    double tau        = 0.0; ///< [Pa] −σ_xz, symmetric part
    double pressure   = 0.0; ///< [Pa] tr σ / 3
    double phi        = 0.0; ///< [-] solid fraction
    double shear_rate = 0.0; ///< [1/s] slope of the least-squares line u_x(z); NaN if a u_x is not finite
  };

  /// The bulk state over [z_lo, z_hi], a Gaussian kernel of `width` [m],
  /// points width/2 apart (at least 4).
  BulkState coarse_grain_bulk(const dem::DemSystem &system, double z_lo, double z_hi, double width);
} // namespace granular::calibration

#endif
