// Bed building: insertion lattice, box walls, layered polydisperse beds and
// their settling (bed.h).
#include <granular/dem/bed.h>
#include <granular/core/errors.h>
#include <granular/core/interrupt.h>

#include <algorithm>
#include <cmath>

namespace granular::dem
{
  std::vector<int> LooseLattice::horizontal_axes() const
  {
    std::vector<int> axes;
    for (int a = 0; a < dimension; ++a)
      if (a != up)
        axes.push_back(a);
    return axes;
  }

  namespace
  {
    int columns(double length, double spacing)
    {
      return std::max(1, int(std::floor(length / spacing)));
    }
  } // namespace

  std::size_t LooseLattice::per_layer() const
  {
    std::size_t n = 1;
    for (const int a : horizontal_axes())
      n *= std::size_t(columns(hi[a] - lo[a], spacing));
    return n;
  }

  std::vector<Vector3> LooseLattice::sites(std::size_t n) const
  {
    if (!(spacing > 0.0) || up < 0 || up >= dimension)
      throw InputError("DEM insertion lattice: needs spacing > 0 and an up axis within the dimension");
    const std::vector<int> axes = horizontal_axes();
    std::vector<int>       count;
    for (const int a : axes)
      count.push_back(columns(hi[a] - lo[a], spacing));
    const std::size_t    layer = per_layer();
    std::vector<Vector3> out;
    out.reserve(n);
    for (std::size_t k = 0; out.size() < n; ++k)
      for (std::size_t s = 0; s < layer && out.size() < n; ++s)
        {
          Vector3     x = Vector3::Zero();
          std::size_t rest = s; // mixed-radix digits, the last axis fastest
          for (std::size_t q = axes.size(); q-- > 0;)
            {
              const int a = axes[q];
              const int c = int(rest % std::size_t(count[q]));
              rest /= std::size_t(count[q]);
              x[a] = lo[a] + (c + 0.5) * (hi[a] - lo[a]) / count[q];
            }
          x[up] = layer_height(k);
          out.push_back(x);
        }
    return out;
  }

  int up_axis(const DemSystem &system)
  {
    const Vector3 &g = system.settings().gravity;
    if (!(g.norm() > 0.0))
      throw InputError("DEM bed: needs gravity to know which way is up");
    int a = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(g[k]) > std::abs(g[a]))
        a = k;
    if (g[a] > 0.0)
      throw InputError("DEM bed: gravity must point down its largest axis (negative component)");
    return a;
  }

  std::vector<std::size_t> add_box_walls(DemSystem &system, const Vector3 &lo, const Vector3 &hi,
                                         int species, bool lid)
  {
    const int up = up_axis(system);
    std::vector<std::size_t> walls;
    for (int a = 0; a < system.settings().dimension; ++a)
      {
        if (system.domain().periodic[a])
          continue;
        if (!(hi[a] > lo[a]))
          throw InputError("DEM box walls: hi must exceed lo along " + std::string(1, "xyz"[a]));
        for (const int side : {-1, 1})
          {
            if (a == up && side == 1 && !lid)
              continue;
            walls.push_back(system.add_wall(box_face_wall(a, side, lo, hi, species)));
          }
      }
    return walls;
  }

  PlaneWall box_face_wall(int axis, int side, const Vector3 &lo, const Vector3 &hi, int species)
  {
    PlaneWall w;
    w.point        = Vector3::Zero();
    w.point[axis]  = side < 0 ? lo[axis] : hi[axis];
    w.normal       = Vector3::Zero();
    w.normal[axis] = -side; // inwards
    w.species      = species;
    return w;
  }

  std::size_t layer_count(double phi, double extent, double thickness, const SpeciesSize &size,
                          int dimension)
  {
    if (!(phi > 0.0 && extent > 0.0 && thickness > 0.0 && size.diameter > 0.0))
      throw InputError("DEM bed layer: solid fraction, extent, thickness and diameter must be > 0");
    return std::size_t(std::llround(phi * extent * thickness / size.mean_measure(dimension)));
  }

  BedInsertion insert_layered_bed(DemSystem &system, const LayeredBed &bed, std::mt19937_64 &rng)
  {
    const int dim = system.settings().dimension, up = up_axis(system);
    if (up >= dim)
      throw InputError("DEM bed: gravity must lie in the plane of the particles");
    BedInsertion out;
    double       floor = bed.lo[up];
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (const BedLayer &layer : bed.layers)
      {
        LooseLattice lattice;
        lattice.lo        = bed.lo;
        lattice.hi        = bed.hi;
        lattice.up        = up;
        lattice.dimension = dim;
        lattice.spacing   = bed.spacing_factor * layer.size.largest();
        lattice.lo[up]    = floor + 0.5 * lattice.spacing;
        for (const int a : lattice.horizontal_axes())
          if (!(bed.hi[a] > bed.lo[a]))
            throw InputError("DEM bed: hi must exceed lo along " + std::string(1, "xyz"[a]));
        const auto sites = lattice.sites(layer.count);
        out.first.push_back(system.particles().size());
        out.count.push_back(layer.count);
        for (const Vector3 &x : sites)
          {
            const double r = 0.5 * layer.size.sample_diameter(rng);
            Vector3      v = Vector3::Zero();
            for (int a = 0; a < dim; ++a)
              v[a] = bed.speed * unit(rng);
            system.add_particle(layer.species, r, x, v);
            out.top = std::max(out.top, x[up] + r);
          }
        if (!sites.empty())
          floor = sites.back()[up] + 0.5 * lattice.spacing;
      }
    if (out.top > system.domain().hi[up])
      throw InputError("DEM bed: the inserted layers reach " + std::to_string(out.top) +
                       " m along " + "xyz"[up] + ", above the domain's top " +
                       std::to_string(system.domain().hi[up]) + " m: make the domain taller");
    return out;
  }

  double kinetic_ratio(const DemSystem &system)
  {
    const ParticleSet &p = system.particles();
    const double       g = system.settings().gravity.norm();
    double             ke = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.moving(i))
        {
          ke += 0.5 * p.mass[i] * p.v[i].squaredNorm();
          scale += p.mass[i] * g * 2.0 * p.radius[i];
        }
    return scale > 0.0 ? ke / scale : 0.0;
  }

  void run_interruptibly(DemSystem &system, std::size_t n_steps)
  {
    for (std::size_t done = 0; done < n_steps;)
      {
        throw_if_interrupted();
        const std::size_t n = std::min(interrupt_poll_steps, n_steps - done);
        system.run(n);
        done += n;
      }
  }

  SettleResult settle(DemSystem &system, const SettleOptions &o)
  {
    if (!(o.drag_rate >= 0.0 && o.kinetic_threshold > 0.0 && o.check_interval > 0.0 &&
          o.maximum_time >= o.minimum_time && o.relax_time >= 0.0))
      throw InputError("DEM settle: needs drag >= 0, threshold > 0, check interval > 0, "
                       "maximum time >= minimum time, relax time >= 0");
    if (!(system.settings().gravity.norm() > 0.0))
      throw InputError("DEM settle: needs gravity");
    const ExternalForce before = system.external_force();
    const double        beta   = o.drag_rate;
    system.set_external_force([beta, before](const ParticleSet &ps, std::size_t i, double t) {
      Vector3 f = -beta * ps.mass[i] * ps.v[i];
      if (before)
        f += before(ps, i, t);
      return f;
    });
    const double      dt    = system.time_step();
    const auto        chunk = std::max<std::size_t>(1, std::size_t(std::ceil(o.check_interval / dt)));
    const double      t0    = system.time();
    SettleResult      r;
    while (system.time() - t0 < o.maximum_time)
      {
        run_interruptibly(system, chunk);
        const double ratio = kinetic_ratio(system);
        if (o.on_check)
          o.on_check(system.time() - t0, ratio);
        if (system.time() - t0 >= o.minimum_time && ratio < o.kinetic_threshold)
          {
            r.settled = true;
            break;
          }
      }
    r.time = system.time() - t0;
    system.set_external_force(before);
    run_interruptibly(system, std::size_t(std::ceil(o.relax_time / dt)));
    r.kinetic_ratio = kinetic_ratio(system);
    return r;
  }
} // namespace granular::dem
