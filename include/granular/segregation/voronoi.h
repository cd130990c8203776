#ifndef granular_segregation_voronoi_h
#define granular_segregation_voronoi_h

/**
 * @file
 * The local solid fraction of a packing of spheres from its Voronoi
 * tessellation (voro++, which stays inside voronoi.cc), and from it the
 * intruder's own solid fraction φ_I of the generalised buoyancy (thesis
 * §4.4, buoyancy.h).
 *
 * Each particle i (centre x_i, radius r_i, volume V_i = 4πr_i³/3) gets the
 * cell Ṽ_i of the points of the box closer to it than to any other
 * particle. "Closer" is the power distance |x − x_i|² − r_i² for the
 * radical (Laguerre) tessellation, the default: its face between two
 * spheres is their radical plane, which separates them whenever they do
 * not overlap, so every cell contains its sphere, however much larger
 * than its neighbours. The plain tessellation (|x − x_i|) puts the face
 * half-way between the centres and cuts through a large intruder. For
 * equal radii the two coincide. Along a periodic axis cells wrap round,
 * along a walled one the box face bounds them; either way the cells fill
 * the box exactly.
 *
 * Definitions used here:
 *   φ_i = V_i / Ṽ_i, the particle's own solid fraction; for the intruder
 *       it is the thesis' φ_I (the physical volume over the Voronoi
 *       volume, §4.4, ≤ 1 for a sphere that overlaps nobody);
 *   the solid fraction around particle i over a set S of other particles
 *       (i itself excluded) is φ_S = Σ_{j∈S} V_j / Σ_{j∈S} Ṽ_j, the solid
 *       fraction of the region their cells fill, i.e. the mean of φ_j
 *       weighted by cell volume. S is either i's first shell (the
 *       particles whose cells share a face with i's cell) or the particles
 *       whose centres lie within a distance R of x_i (nearest periodic
 *       image). With overlapping particles V_j counts the overlap twice,
 *       so φ_j and φ_S can exceed 1; nothing here refuses that.
 */

#include <granular/segregation/bed.h>

#include <array>
#include <cstddef>
#include <vector>

namespace granular::segregation
{
  /// The box the particles lie in: per axis [lower, upper] [m], periodic or
  /// bounded by flat walls.
  struct VoronoiBox
  {
    std::array<double, 3> lower{{0.0, 0.0, 0.0}};
    std::array<double, 3> upper{{1.0, 1.0, 1.0}};
    std::array<bool, 3>   periodic{{false, false, false}};

    /// Π (upper − lower) [m^3].
    double volume() const;

    /// Throws InputError naming `function` and the axis unless every
    /// bound is finite and upper > lower.
    void validate(const char *function) const;
  };

  enum class VoronoiWeighting
  {
    radical, ///< power distance |x − x_i|² − r_i² (Laguerre): cells fit unequal spheres
    plain    ///< Euclidean distance: faces half-way between centres, radii ignored
  };

  struct VoronoiCell
  {
    double volume          = 0.0; ///< Ṽ_i [m^3]
    double particle_volume = 0.0; ///< V_i = 4πr_i³/3 [m^3]
    double solid_fraction  = 0.0; ///< φ_i = V_i / Ṽ_i [-]
    /// The other particles whose cells share a face with this one (its
    /// first shell), by index, ascending, each once: box walls, periodic
    /// images of the particle itself and repeated images are left out.
    std::vector<std::size_t> neighbours;
  };

  struct VoronoiTessellation
  {
    VoronoiBox                         box;
    VoronoiWeighting                   weighting = VoronoiWeighting::radical;
    std::vector<std::array<double, 3>> centres; ///< as given [m]
    std::vector<VoronoiCell>           cells;   ///< one per particle, in the order given

    /// Σ Ṽ_i [m^3]: the box volume up to rounding.
    double total_volume() const;
  };

  /**
   * Tessellates the particles (centres [m], radii [m], the same number, at
   * least one) in `box`. Every radius must be finite and > 0 and every
   * centre inside the box (on its faces allowed), else InputError naming
   * the particle and the entry. A radical cell that comes out empty (a
   * particle buried in much larger ones it overlaps) is an InputError too.
   * voro++ decides whether a vertex lies on a plane with an absolute
   * tolerance, so the coordinates are handed to it in units of the mean
   * particle diameter, with the box's lower corner at the origin.
   */
  VoronoiTessellation voronoi_tessellation(const VoronoiBox                         &box,
                                           const std::vector<std::array<double, 3>> &centres,
                                           const std::vector<double>                &radii,
                                           VoronoiWeighting weighting = VoronoiWeighting::radical);

  /// φ_S over particle i's first shell (the header's definition) [-].
  /// InputError if i is not a particle or has no neighbour (it is alone).
  double shell_solid_fraction(const VoronoiTessellation &tessellation, std::size_t particle);

  /// φ_S over the other particles with centres within `distance` [m] (> 0)
  /// of particle i's, nearest image along periodic axes [-]. InputError if
  /// i is not a particle or no other particle is that close.
  double solid_fraction_within(const VoronoiTessellation &tessellation, std::size_t particle,
                               double distance);

  /**
   * The generalised buoyancy F_b = (φ/φ_I) ρ_p g V_I [N] (Eq. 4.4, as in
   * buoyancy.h) with φ_I = V_I/Ṽ_I measured: the intruder is particle
   * `particle` of the tessellation, and `intruder.diameter` must be twice
   * its radius (to 10⁻⁹ relative), else InputError. φ is
   * `bed.solid_fraction`: the bulk value, or a measured one such as
   * shell_solid_fraction or solid_fraction_within of the intruder. A cell
   * smaller than the intruder (φ_I > 1, as a plain tessellation gives a
   * large intruder) is refused by intruder_solid_fraction.
   */
  double generalised_archimedean_buoyancy(const Bed &bed, const Intruder &intruder,
                                          const VoronoiTessellation &tessellation,
                                          std::size_t                particle);
} // namespace granular::segregation

#endif
