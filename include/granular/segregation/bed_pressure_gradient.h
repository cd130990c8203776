#ifndef granular_segregation_bed_pressure_gradient_h
#define granular_segregation_bed_pressure_gradient_h

/**
 * @file
 * The vertical gradient ∂P/∂z of a bed's coarse-grained pressure, for the
 * hydrostatic buoyancy F_b = −(∂P/∂z) Ṽ_I (Eq. 4.12, buoyancy.h): the
 * slope of the least-squares line through the depth profile P(z) =
 * tr σ / 3 (cg/, a profile along z averaged over the snapshot's box across,
 * the compressive-positive stress of cg/fields.h, contacts and kinetic
 * part) at equally spaced heights over a band. A line rather than the
 * derivative of the profile at one height, because the profile of a
 * packing ripples with its layers on the scale of a diameter while the
 * buoyancy needs the gradient over the intruder's cell.
 */

#include <granular/analysis/linear_fit.h>
#include <granular/cg/snapshot.h>
#include <granular/dem/system.h>

namespace granular::segregation
{
  struct BedPressureGradientOptions
  {
    double kernel_width = 0; ///< [m] standard deviation of the profile's Gaussian kernel, > 0
    double lower        = 0; ///< [m] lowest height of the band
    double upper        = 0; ///< [m] highest, > lower
    double spacing      = 0; ///< [m] between two heights, > 0, at most the band's width
  };

  /// The line P(z) = intercept + slope z [Pa, Pa/m] through the profile of
  /// `snapshot`. InputError for options out of range (naming them), and as
  /// cg::CoarseGrainer for a snapshot box with no extent across z.
  analysis::LineFit pressure_profile_fit(const cg::Snapshot &snapshot, const BedPressureGradientOptions &options);

  /// The same for a DEM system now, its snapshot's box across z the walls'
  /// box at this instant (dem::wall_bounds: the cross-section the bed fills,
  /// not the domain's margins beyond the walls).
  analysis::LineFit pressure_profile_fit(const dem::DemSystem &system, const BedPressureGradientOptions &options);
} // namespace granular::segregation

#endif
