#include <granular/dem/neighbor_list.h>
#include <granular/core/errors.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace granular::dem
{
  double NeighborList::displacement_limit2(const Domain &d) const
  {
    if (!d.shear.active)
      return 0.25 * skin * skin;
    // The images across the gradient faces have slid by s = |Δ − Δ_build|
    // (shortest way round L_s) relative to the particles. A particle that
    // crossed the faces since the build was shifted by Δ of its crossing,
    // but its displacement is measured with today's Δ: it may be off by up
    // to s. A pair's separation has then changed by at most
    // 2 (max displacement + s) + s, which must stay below the skin.
    const double Ls    = d.hi[d.shear.flow] - d.lo[d.shear.flow];
    double       slide = std::abs(d.shear.offset - shear_offset_at_build);
    slide              = std::min(slide, Ls - slide);
    if (3.0 * slide >= skin)
      return -1.0;
    return 0.25 * (skin - 3.0 * slide) * (skin - 3.0 * slide);
  }

  bool NeighborList::needs_rebuild(const ParticleSet &p, const Domain &d, ThreadPool *pool) const
  {
    if (!built_for(p.size()))
      return true;
    const double limit2 = displacement_limit2(d);
    if (limit2 < 0.0)
      return true;
    auto moved = [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i)
        if (moved_beyond(p, d, i, limit2))
          return true;
      return false;
    };
    if (!pool)
      return moved(0, p.size());
    std::vector<char> flag(pool->size(), 0);
    pool->parallel_for(p.size(), [&](std::size_t b, std::size_t e, unsigned t) { flag[t] = moved(b, e); });
    return std::find(flag.begin(), flag.end(), 1) != flag.end();
  }

  namespace
  {
    /// Particles sorted into linked cells (counting sort; by index within a cell).
    struct CellGrid
    {
      std::array<int, 3>         n;
      std::vector<int>           start;   ///< members of cell c: [start[c], start[c+1])
      std::vector<std::uint32_t> members;

      int index(const std::array<int, 3> &c) const { return (c[2] * n[1] + c[1]) * n[0] + c[0]; }
      int n_cells() const { return n[0] * n[1] * n[2]; }
    };

    CellGrid bin_particles(const ParticleSet &p, const Domain &d, double cutoff)
    {
      CellGrid grid;
      for (int k = 0; k < 3; ++k)
        {
          const double L = d.hi[k] - d.lo[k];
          if (d.periodic[k] && L < 2.0 * cutoff)
            throw InputError("DEM domain: periodic length " + std::to_string(L) +
                             " m in direction " + std::to_string(k) +
                             " must be at least 2 (d_max + skin) = " + std::to_string(2.0 * cutoff) +
                             " m for the minimum-image convention");
          grid.n[k] = std::max(1, std::min(256, int(L / cutoff)));
        }
      std::vector<int> cell_of(p.size(), -1);
      grid.start.assign(grid.n_cells() + 1, 0);
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.active[i])
          {
            std::array<int, 3> c;
            for (int k = 0; k < 3; ++k)
              {
                const double s = (p.x[i][k] - d.lo[k]) / (d.hi[k] - d.lo[k]);
                c[k] = std::clamp(int(std::floor(s * grid.n[k])), 0, grid.n[k] - 1);
              }
            cell_of[i] = grid.index(c);
            ++grid.start[cell_of[i] + 1];
          }
      for (int c = 0; c < grid.n_cells(); ++c)
        grid.start[c + 1] += grid.start[c];
      grid.members.resize(grid.start.back());
      std::vector<int> fill(grid.start.begin(), grid.start.end() - 1);
      for (std::size_t i = 0; i < p.size(); ++i)
        if (cell_of[i] >= 0)
          grid.members[fill[cell_of[i]]++] = std::uint32_t(i);
      return grid;
    }

    /// Cells b >= a adjacent to a (wrapped where periodic). Duplicates, which
    /// occur with fewer than 3 cells along a direction, are removed so that no
    /// pair is seen twice.
    void upper_stencil(const CellGrid &grid, const Domain &d, const std::array<int, 3> &cell,
                       std::vector<int> &out)
    {
      const int a = grid.index(cell);
      out.clear();
      auto add = [&](std::array<int, 3> c) {
        for (int k = 0; k < 3; ++k)
          {
            if (d.periodic[k])
              c[k] = ((c[k] % grid.n[k]) + grid.n[k]) % grid.n[k];
            else if (c[k] < 0 || c[k] >= grid.n[k])
              return;
          }
        if (grid.index(c) >= a)
          out.push_back(grid.index(c));
      };
      const bool   le = d.shear.active;
      const int    g = d.shear.gradient, s = d.shear.flow;
      // Lees–Edwards offset in flow-direction cells.
      const double o = le ? d.shear.offset / (d.hi[s] - d.lo[s]) * grid.n[s] : 0.0;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            {
              const std::array<int, 3> step{{dx, dy, dz}};
              std::array<int, 3>       c{{cell[0] + dx, cell[1] + dy, cell[2] + dz}};
              const int wrapped = !le ? 0 : c[g] >= grid.n[g] ? 1 : c[g] < 0 ? -1 : 0;
              if (wrapped == 0)
                {
                  add(c);
                  continue;
                }
              // Across a sheared face: the image of cell column m covers
              // [m + w o, m + 1 + w o) (w = ±1), which reaches the cells
              // (cell_s − 1, cell_s + 2) of a partner within one cell size for
              // m in (cell_s − 2 − w o, cell_s + 2 − w o): four columns from
              // k − 1, k = floor(cell_s − w o). Taken once, for step_s = 0.
              if (step[s] != 0)
                continue;
              const int k = int(std::floor(cell[s] - wrapped * o));
              for (int m = k - 1; m <= k + 2; ++m)
                {
                  c[s] = m;
                  add(c);
                }
            }
      std::sort(out.begin(), out.end());
      out.erase(std::unique(out.begin(), out.end()), out.end());
    }
  } // namespace

  void NeighborList::collect_pairs(const ParticleSet &p, const Domain &d,
                                   std::vector<NeighborPair> &out) const
  {
    double r_max = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.active[i])
        r_max = std::max(r_max, p.radius[i]);
    const CellGrid   grid = bin_particles(p, d, 2.0 * r_max + skin);
    const auto      &start = grid.start;
    const auto      &members = grid.members;
    std::vector<int> stencil;
    for (int cz = 0; cz < grid.n[2]; ++cz)
      for (int cy = 0; cy < grid.n[1]; ++cy)
        for (int cx = 0; cx < grid.n[0]; ++cx)
          {
            const int a = grid.index({{cx, cy, cz}});
            upper_stencil(grid, d, {{cx, cy, cz}}, stencil);
            for (const int b : stencil)
              for (int s = start[a]; s < start[a + 1]; ++s)
                for (int t = (a == b ? s + 1 : start[b]); t < start[b + 1]; ++t)
                  {
                    const std::uint32_t i = std::min(members[s], members[t]);
                    const std::uint32_t j = std::max(members[s], members[t]);
                    const double        reach = p.radius[i] + p.radius[j] + skin;
                    if (p.fixed[i] && p.fixed[j]) // two glued particles never interact
                      continue;
                    if (d.minimum_image(p.x[i] - p.x[j]).squaredNorm() < reach * reach)
                      out.push_back({i, j, Vector3::Zero()});
                  }
          }
    std::sort(out.begin(), out.end(), [](const NeighborPair &a, const NeighborPair &b) {
      return a.i != b.i ? a.i < b.i : a.j < b.j;
    });
  }

  void NeighborList::build(const ParticleSet &p, const Domain &d)
  {
    std::vector<NeighborPair> fresh;
    fresh.reserve(pairs.size() + 16);
    collect_pairs(p, d, fresh);
    // Both lists are sorted by (i, j): carry histories over in one merge.
    std::size_t o = 0;
    for (auto &pair : fresh)
      {
        while (o < pairs.size() && (pairs[o].i < pair.i || (pairs[o].i == pair.i && pairs[o].j < pair.j)))
          ++o;
        if (o < pairs.size() && pairs[o].i == pair.i && pairs[o].j == pair.j)
          pair.history = pairs[o].history;
      }
    pairs.swap(fresh);
    x_at_build            = p.x;
    shear_offset_at_build = d.shear.offset;
    build_incidence(p.size());
    ++n_builds;
    ++generation;
  }

  void NeighborList::restore(std::vector<NeighborPair> saved_pairs, std::vector<Vector3> x_build,
                             double offset_build, std::size_t builds, std::size_t n_particles)
  {
    pairs                 = std::move(saved_pairs);
    x_at_build            = std::move(x_build);
    shear_offset_at_build = offset_build;
    n_builds              = builds;
    build_incidence(n_particles);
    ++generation;
  }

  void NeighborList::build_incidence(std::size_t n_particles)
  {
    offsets.assign(n_particles + 1, 0);
    for (const auto &pair : pairs)
      {
        ++offsets[pair.i + 1];
        ++offsets[pair.j + 1];
      }
    for (std::size_t i = 0; i < n_particles; ++i)
      offsets[i + 1] += offsets[i];
    incidence.resize(offsets[n_particles]);
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    // Pairs are visited in ascending order, so each particle's list is ascending.
    for (std::size_t k = 0; k < pairs.size(); ++k)
      {
        incidence[fill[pairs[k].i]++] = std::uint32_t(2 * k);
        incidence[fill[pairs[k].j]++] = std::uint32_t(2 * k + 1);
      }
  }
} // namespace granular::dem
