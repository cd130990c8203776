#ifndef granular_dem_neighbor_list_h
#define granular_dem_neighbor_list_h

/**
 * @file
 * Verlet pair list built with linked cells. Pairs (i < j) closer than
 * r_i + r_j + skin are listed; the list stays valid until some particle has
 * moved more than skin/2 since the build (then no pair outside the list can
 * have come into contact). With Lees–Edwards images the image offset Δ also
 * moves pairs across the gradient faces apart: the bound becomes
 * 2 max|Δx_i| + 3 |Δ − Δ_build| < skin (docs/theory/dem.md §4a), and the cell columns across those faces
 * are searched shifted by Δ. Each pair carries its tangential history, which
 * survives rebuilds (matched by particle indices, which never change).
 */

#include <granular/dem/domain.h>
#include <granular/dem/particles.h>
#include <granular/dem/thread_pool.h>

#include <cstdint>
#include <vector>

namespace granular::dem
{
  struct NeighborPair
  {
    std::uint32_t i, j;
    Vector3       history; ///< [m] tangential spring ξ (zero when not in contact)
  };

  class NeighborList
  {
  public:
    explicit NeighborList(double skin = 1e-3) : skin(skin) {}

    /// True if never built or some active particle moved more than skin/2
    /// (checked on the pool's threads if one is given).
    bool needs_rebuild(const ParticleSet &p, const Domain &d, ThreadPool *pool = nullptr) const;
    /// The squared displacement since the build above which the list is
    /// stale (skin/2, less the Lees–Edwards slide), or a negative number if
    /// the slide alone makes it stale; what needs_rebuild() tests, for a
    /// caller that checks the displacements in a pass of its own.
    double displacement_limit2(const Domain &d) const;
    /// True if particle i moved beyond displacement_limit2() = limit2 since the build.
    bool moved_beyond(const ParticleSet &p, const Domain &d, std::size_t i, double limit2) const
    {
      return p.active[i] && d.minimum_image(p.x[i] - x_at_build[i]).squaredNorm() > limit2;
    }
    /// Whether the list was built for n particles (else it must be rebuilt).
    bool built_for(std::size_t n) const { return x_at_build.size() == n; }
    /// Rebuilds pairs and the per-particle incidence lists, keeping histories.
    void build(const ParticleSet &p, const Domain &d);

    std::vector<NeighborPair> pairs; ///< sorted by (i, j)
    /// Pairs of particle p: incidence[offsets[p] .. offsets[p+1]), ascending,
    /// each encoded as 2 k + (1 if p is the pair's j, 0 if its i).
    std::vector<std::uint32_t> offsets, incidence;
    std::size_t                n_builds = 0;
    /// Changes whenever `pairs` is replaced (build or restore): what a cache
    /// of per-pair data (DemSystem's force schedule) compares with.
    std::uint64_t              generation = 0;

    /// Positions and Lees–Edwards offset [m] of the last build (for checkpoints).
    const std::vector<Vector3> &positions_at_build() const { return x_at_build; }
    double                      offset_at_build() const { return shear_offset_at_build; }
    /// Restores a list saved from another system (checkpoint): pairs sorted
    /// by (i, j) with their histories, the build positions and offset.
    void restore(std::vector<NeighborPair> saved_pairs, std::vector<Vector3> x_build,
                 double offset_build, std::size_t builds, std::size_t n_particles);

  private:
    void collect_pairs(const ParticleSet &p, const Domain &d, std::vector<NeighborPair> &out) const;
    void build_incidence(std::size_t n_particles);

    double               skin;
    std::vector<Vector3> x_at_build;
    double               shear_offset_at_build = 0.0;
  };
} // namespace granular::dem

#endif
