#ifndef granular_analysis_grid_field_h
#define granular_analysis_grid_field_h

/**
 * @file
 * A scalar field on a uniform (x, z) grid: the common input of the
 * interface extraction. The continuum Rayleigh–Taylor scene samples its
 * concentration onto one; the DEM scenes bin their particles into one with
 * heavy_fraction_field(), so both reach the interface by the same path.
 */

#include <cstddef>
#include <vector>

namespace granular::analysis
{
  /**
   * Where the samples of a grid sit along x, which fixes the span the
   * cosine basis of amplitude_spectrum() refers to: `nodes` include both
   * walls (span = (n−1)dx, DCT-I), `cell_centres` sit half a cell inside
   * them (span = n dx, DCT-II).
   */
  enum class Sampling
  {
    nodes,
    cell_centres
  };

  /// A scalar field sampled on a uniform grid of cell centres or nodes.
  struct GridField
  {
    double              x0 = 0, dx = 0; ///< x_i = x0 + i dx [m]
    double              z0 = 0, dz = 0; ///< z_j = z0 + j dz [m]
    std::size_t         nx = 0, nz = 0;
    std::vector<double> values;         ///< values[j nx + i]
    Sampling            x_sampling = Sampling::nodes; ///< what x0 and the x extent mean

    /// values[j nx + i]; throws InputError if (i, j) is outside the grid.
    double at(std::size_t i, std::size_t j) const;
    double x(std::size_t i) const { return x0 + static_cast<double>(i) * dx; } ///< [m]
    double z(std::size_t j) const { return z0 + static_cast<double>(j) * dz; } ///< [m]

    /// Throws InputError unless nx, nz ≥ 1, dx, dz > 0, x0, z0 finite and
    /// values.size() = nx nz.
    void validate(const char *context) const;
  };

  /// A particle reduced to what the interface needs: position, weight, phase.
  struct TaggedPoint
  {
    double x, z;   ///< [m]
    double weight; ///< ≥ 0, e.g. particle volume [m^3]
    bool   heavy;  ///< belongs to the heavy (upper) phase
  };

  /// The value heavy_fraction_field() gives a cell that holds no weight.
  constexpr double empty_cell = -1.0;
  /// Whether a value marks an empty cell. A continuum phase field dips a
  /// little below 0 (the discrete field's undershoot), so only values far
  /// below, near empty_cell, count as empty.
  constexpr bool is_empty(double value) { return value < 0.5 * empty_cell; }

  /**
   * Heavy-fraction field of a point set: the box [x_lo, x_hi] × [z_lo, z_hi]
   * [m] is cut into nx × nz equal cells; each cell gets
   * Σ(weight of its heavy points) / Σ(weight of all its points), or
   * empty_cell (−1) if that total is zero (no point: nothing is filled in
   * from the neighbours, the extraction skips such cells). The samples are
   * the cell centres (x_sampling = cell_centres, x0 = x_lo + dx/2). Points
   * outside the box are ignored; a point on the upper edge belongs to the
   * last cell. Throws InputError for nx or nz = 0, an empty or non-finite
   * box, a non-finite point or a negative weight.
   */
  GridField heavy_fraction_field(const std::vector<TaggedPoint> &points, double x_lo, double x_hi,
                                 std::size_t nx, double z_lo, double z_hi, std::size_t nz);
} // namespace granular::analysis

#endif
