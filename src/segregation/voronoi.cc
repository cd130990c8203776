#include "checks.h"

#include <granular/core/errors.h>
#include <granular/segregation/buoyancy.h>
#include <granular/segregation/voronoi.h>

#include <voro++.hh>

#include <algorithm>
#include <climits>
#include <cmath>
#include <sstream>
#include <string>

namespace granular::segregation
{
  using namespace detail;

  namespace
  {
    constexpr const char *axis_name[3] = {"x", "y", "z"};

    std::string particle_entry(const char *entry, std::size_t i)
    {
      return std::string(entry) + " of particle " + std::to_string(i);
    }

    /// "[lower, upper]", with the unit if there is one.
    std::string interval(double lower, double upper, const char *unit)
    {
      std::ostringstream s;
      s.precision(17);
      s << "[" << lower << ", " << upper << "]";
      return with_unit(s.str().c_str(), unit);
    }

    void require_particle(const char *function, const VoronoiTessellation &t, std::size_t i)
    {
      if (i >= t.cells.size())
        analysis::reject_argument(function, "particle index", static_cast<double>(i),
                                  interval(0.0, static_cast<double>(t.cells.size()) - 1.0, "").c_str());
    }

    void check_particles(const char *function, const VoronoiBox &box,
                         const std::vector<std::array<double, 3>> &centres,
                         const std::vector<double>                &radii)
    {
      box.validate(function);
      if (centres.empty())
        analysis::reject_input(function, "no particles to tessellate");
      if (centres.size() != radii.size())
        analysis::reject_input(function, std::to_string(centres.size()) + " centres but " +
                                           std::to_string(radii.size()) + " radii");
      if (centres.size() > static_cast<std::size_t>(INT_MAX))
        analysis::reject_input(function, "more particles than voro++ can number");
      for (std::size_t i = 0; i < centres.size(); ++i)
        {
          require_positive(function, particle_entry("radius", i).c_str(), radii[i], "m");
          for (int a = 0; a < 3; ++a)
            {
              const double x = centres[i][a];
              if (!(x >= box.lower[a] && x <= box.upper[a]))
                analysis::reject_argument(function, particle_entry(axis_name[a], i), x,
                                          interval(box.lower[a], box.upper[a], "m").c_str());
            }
        }
    }

    // The radical container takes the radius, the plain one ignores it.
    void put(voro::container_poly &c, int id, double x, double y, double z, double r)
    {
      c.put(id, x, y, z, r);
    }
    void put(voro::container &c, int id, double x, double y, double z, double) { c.put(id, x, y, z); }

    /// Fills cells[].volume and .neighbours from a voro++ container holding
    /// every particle, with lengths in units of `scale`.
    template <class Container>
    void compute_cells(const char *function, Container &container, double scale,
                       std::vector<VoronoiCell> &cells)
    {
      std::vector<bool>           done(cells.size(), false);
      voro::voronoicell_neighbor cell;
      voro::c_loop_all           loop(container);
      std::vector<int>           neighbours;
      if (loop.start())
        do
          {
            const int id = loop.pid();
            if (!container.compute_cell(cell, loop))
              analysis::reject_input(function, "particle " + std::to_string(id) +
                                                 " has an empty Voronoi cell: it is buried in "
                                                 "larger particles that overlap it");
            VoronoiCell &c = cells[id];
            c.volume       = cell.volume() * scale * scale * scale;
            cell.neighbors(neighbours);
            for (int j : neighbours) // walls are negative, the particle's own images are `id`
              if (j >= 0 && j != id)
                c.neighbours.push_back(static_cast<std::size_t>(j));
            std::sort(c.neighbours.begin(), c.neighbours.end());
            c.neighbours.erase(std::unique(c.neighbours.begin(), c.neighbours.end()),
                               c.neighbours.end());
            done[id] = true;
          }
        while (loop.inc());
      if (std::find(done.begin(), done.end(), false) != done.end())
        throw InternalError(std::string(function) + ": voro++ did not return every particle's cell");
    }

    /// Σ V_j / Σ Ṽ_j over `members`.
    double solid_fraction_of(const VoronoiTessellation &t, const std::vector<std::size_t> &members)
    {
      double solid = 0.0, cell = 0.0;
      for (std::size_t j : members)
        {
          solid += t.cells[j].particle_volume;
          cell += t.cells[j].volume;
        }
      return solid / cell;
    }
  } // namespace

  double VoronoiBox::volume() const
  {
    return (upper[0] - lower[0]) * (upper[1] - lower[1]) * (upper[2] - lower[2]);
  }

  void VoronoiBox::validate(const char *function) const
  {
    for (int a = 0; a < 3; ++a)
      {
        const auto along = [a](const char *what) { return std::string(what) + " along " + axis_name[a]; };
        require_finite(function, along("box lower bound").c_str(), lower[a], "m");
        require_finite(function, along("box upper bound").c_str(), upper[a], "m");
        require_positive(function, along("box length").c_str(), upper[a] - lower[a], "m");
      }
  }

  double VoronoiTessellation::total_volume() const
  {
    double sum = 0.0;
    for (const VoronoiCell &c : cells)
      sum += c.volume;
    return sum;
  }

  VoronoiTessellation voronoi_tessellation(const VoronoiBox                         &box,
                                           const std::vector<std::array<double, 3>> &centres,
                                           const std::vector<double>                &radii,
                                           VoronoiWeighting                          weighting)
  {
    constexpr const char *where = "voronoi_tessellation";
    check_particles(where, box, centres, radii);

    const std::size_t n = centres.size();
    VoronoiTessellation t{box, weighting, centres, std::vector<VoronoiCell>(n)};

    // Lengths for voro++ in units of the mean diameter (see the header).
    double mean_radius = 0.0;
    for (double r : radii)
      mean_radius += r / static_cast<double>(n);
    const double scale = 2.0 * mean_radius;

    // voro++'s search grid: about five particles per block, blocks about
    // cubic.
    std::array<double, 3> length{};
    std::array<int, 3>    blocks{};
    for (int a = 0; a < 3; ++a)
      length[a] = (box.upper[a] - box.lower[a]) / scale;
    const double block_edge =
      std::cbrt(length[0] * length[1] * length[2] / std::max(1.0, static_cast<double>(n) / 5.0));
    for (int a = 0; a < 3; ++a)
      blocks[a] = std::clamp(static_cast<int>(std::lround(length[a] / block_edge)), 1, 1000);

    const auto fill = [&](auto &container) {
      for (std::size_t i = 0; i < n; ++i)
        put(container, static_cast<int>(i), (centres[i][0] - box.lower[0]) / scale,
            (centres[i][1] - box.lower[1]) / scale, (centres[i][2] - box.lower[2]) / scale,
            radii[i] / scale);
      compute_cells(where, container, scale, t.cells);
    };
    if (weighting == VoronoiWeighting::radical)
      {
        voro::container_poly c(0.0, length[0], 0.0, length[1], 0.0, length[2], blocks[0], blocks[1],
                               blocks[2], box.periodic[0], box.periodic[1], box.periodic[2], 8);
        fill(c);
      }
    else
      {
        voro::container c(0.0, length[0], 0.0, length[1], 0.0, length[2], blocks[0], blocks[1],
                          blocks[2], box.periodic[0], box.periodic[1], box.periodic[2], 8);
        fill(c);
      }

    for (std::size_t i = 0; i < n; ++i)
      {
        VoronoiCell &c    = t.cells[i];
        c.particle_volume = 4.0 / 3.0 * M_PI * radii[i] * radii[i] * radii[i];
        c.solid_fraction  = c.particle_volume / c.volume;
      }
    return t;
  }

  double shell_solid_fraction(const VoronoiTessellation &tessellation, std::size_t particle)
  {
    constexpr const char *where = "shell_solid_fraction";
    require_particle(where, tessellation, particle);
    const std::vector<std::size_t> &shell = tessellation.cells[particle].neighbours;
    if (shell.empty())
      analysis::reject_input(where, "particle " + std::to_string(particle) +
                                      " has no neighbour: it is alone in the box");
    return solid_fraction_of(tessellation, shell);
  }

  double solid_fraction_within(const VoronoiTessellation &tessellation, std::size_t particle,
                               double distance)
  {
    constexpr const char *where = "solid_fraction_within";
    require_particle(where, tessellation, particle);
    require_positive(where, "distance", distance, "m");
    const VoronoiBox            &box = tessellation.box;
    const std::array<double, 3> &xi  = tessellation.centres[particle];
    std::vector<std::size_t>     members;
    for (std::size_t j = 0; j < tessellation.centres.size(); ++j)
      {
        if (j == particle)
          continue;
        double squared = 0.0;
        for (int a = 0; a < 3; ++a)
          {
            double d = tessellation.centres[j][a] - xi[a];
            if (box.periodic[a])
              {
                const double L = box.upper[a] - box.lower[a];
                d -= L * std::round(d / L);
              }
            squared += d * d;
          }
        if (squared <= distance * distance)
          members.push_back(j);
      }
    if (members.empty())
      analysis::reject_input(where, "no other particle lies within the distance of particle " +
                                      std::to_string(particle));
    return solid_fraction_of(tessellation, members);
  }

  double generalised_archimedean_buoyancy(const Bed &bed, const Intruder &intruder,
                                          const VoronoiTessellation &tessellation,
                                          std::size_t                particle)
  {
    constexpr const char *where = "generalised_archimedean_buoyancy";
    intruder.validate(where);
    require_particle(where, tessellation, particle);
    const VoronoiCell &cell = tessellation.cells[particle];
    // The cell's particle volume is 4πr³/3, the intruder's πd³/6.
    const double ratio = std::cbrt(intruder.volume() / cell.particle_volume);
    if (!(std::abs(ratio - 1.0) <= 1e-9))
      analysis::reject_argument(where, "intruder diameter / diameter of particle " + std::to_string(particle),
                                ratio, "[1 - 1e-9, 1 + 1e-9]");
    return generalised_archimedean_buoyancy(bed, intruder, intruder_solid_fraction(intruder, cell.volume));
  }
} // namespace granular::segregation
