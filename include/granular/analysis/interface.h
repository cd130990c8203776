#ifndef granular_analysis_interface_h
#define granular_analysis_interface_h

/**
 * @file
 * The interface between the heavy (upper) and light (lower) phase as a
 * height z(x): the `level` contour of a field that is about 1 above the
 * interface and about 0 below it. Both the continuum and the DEM scenes go
 * through extract_interface(const GridField &, ...); the point-set overload
 * only bins the particles first.
 */

#include <granular/analysis/grid_field.h>

#include <vector>

namespace granular::analysis
{
  /// Interface height z(x) on a uniform x grid.
  struct InterfaceProfile
  {
    std::vector<double> x; ///< [m], uniform spacing
    std::vector<double> z; ///< [m]
    Sampling sampling = Sampling::nodes; ///< inherited from the field (fixes the cosine span)
  };

  /**
   * The `level` contour, one height per column of the field. In every column
   * the scan goes upward from the bottom and takes the FIRST crossing of
   * `level` (a value < level followed by one ≥ level), linearly interpolated
   * between the two samples that bracket it; a finger folded over the column
   * thus gives its lowest crossing. Empty cells (is_empty: near −1) are skipped: the
   * interpolation bridges them. A column with no crossing gets the z of its
   * lowest non-empty sample if that sample is already ≥ level (heavy down to
   * the bottom: the interface is at or below it), or the z of its highest
   * non-empty sample if every value is < level (light up to the top).
   *
   * Columns whose x lies closer than `wall_margin` [m] to either end of the
   * field's x extent [x0, x0 + (nx−1)dx] are left out. Note that the cosine
   * basis of amplitude_spectrum() then puts its walls at the ends of the
   * shortened profile.
   *
   * Throws InputError for an invalid field, level outside (0, 1), a
   * negative or non-finite margin, a margin that leaves no column, a column
   * with no non-empty cell, or a NaN value.
   */
  InterfaceProfile extract_interface(const GridField &field, double level = 0.5,
                                     double wall_margin = 0.0);

  /**
   * The equivalent height of every column: z_top − ∫ c dz, the height the
   * interface would have if the column's heavy phase sat above it
   * undiluted. The samples in z must be cell centres of [z0 − dz/2,
   * z0 + (nz − ½) dz] (midpoint rule). For a displaced profile c(z − ζ(x))
   * of any shape or width this is the displacement ζ exactly, so mode
   * amplitudes do not depend on how the interface is smeared or where it
   * sits against the grid: the measure for linear growth rates. For folded
   * fingers it is not the contour. Throws InputError for an invalid field,
   * an empty (is_empty) or NaN value, or a bad wall margin.
   */
  InterfaceProfile equivalent_height_interface(const GridField &field, double wall_margin = 0.0);

  /**
   * The same from a point set: heavy_fraction_field(points, x_lo, x_hi, nx,
   * z_lo, z_hi, nz), then extract_interface() of that field. The binning
   * sets the resolution: the contour is good to a fraction of dz if every
   * cell along the interface holds many points.
   */
  InterfaceProfile extract_interface(const std::vector<TaggedPoint> &points, double x_lo,
                                     double x_hi, std::size_t nx, double z_lo, double z_hi,
                                     std::size_t nz, double level = 0.5, double wall_margin = 0.0);
} // namespace granular::analysis

#endif
