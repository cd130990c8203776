#include <granular/core/errors.h>
#include <granular/dem/rough_base.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace granular::dem
{
  RoughBase::Kind RoughBase::parse_kind(const std::string &name, const std::string &entry)
  {
    if (name == "lattice")
      return Kind::lattice;
    if (name == "random")
      return Kind::random;
    throw InputError(entry + " = '" + name + "': allowed values are lattice, random");
  }

  namespace
  {
    // Projected disks on a periodic rectangle, binned in square cells of at
    // least d_w, so that a candidate is checked against its 3 x 3 cells only.
    class DiskGrid
    {
    public:
      DiskGrid(double lx_, double ly_, double d_) : lx(lx_), ly(ly_), d(d_)
      {
        nx = std::max(1, int(std::floor(lx / d)));
        ny = std::max(1, int(std::floor(ly / d)));
        cells.resize(std::size_t(nx * ny));
      }

      bool free(double x, double y) const
      {
        const int cx = cell(x, lx, nx), cy = cell(y, ly, ny);
        for (int i = -1; i <= 1; ++i)
          for (int j = -1; j <= 1; ++j)
            {
              // Fewer than 3 cells along an axis: the offsets reach the same
              // cell twice, which only repeats a check.
              const int a = ((cx + i) % nx + nx) % nx, b = ((cy + j) % ny + ny) % ny;
              for (const std::size_t k : cells[std::size_t(a * ny + b)])
                {
                  double dx = x - xs[k], dy = y - ys[k];
                  dx -= lx * std::round(dx / lx);
                  dy -= ly * std::round(dy / ly);
                  if (dx * dx + dy * dy < d * d)
                    return false;
                }
            }
        return true;
      }

      void add(double x, double y)
      {
        cells[std::size_t(cell(x, lx, nx) * ny + cell(y, ly, ny))].push_back(xs.size());
        xs.push_back(x);
        ys.push_back(y);
      }

    private:
      static int cell(double x, double l, int n) { return std::min(n - 1, std::max(0, int(x / l * n))); }

      double                                lx, ly, d;
      int                                   nx = 1, ny = 1;
      std::vector<std::vector<std::size_t>> cells;
      std::vector<double>                   xs, ys;
    };
  } // namespace

  RoughBaseResult add_rough_base(DemSystem &system, const Vector3 &lo, const Vector3 &hi,
                                 const RoughBase &base, std::mt19937_64 &rng)
  {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const double Lx = hi.x() - lo.x(), Ly = hi.y() - lo.y(), d_w = base.diameter;
    if (!(Lx > 0 && Ly > 0 && d_w > 0))
      throw InternalError("add_rough_base: empty rectangle or diameter");
    auto height = [&] { return base.z0 + 0.5 * d_w * (1.0 + base.roughness * (1.0 + unit(rng))); };
    RoughBaseResult r;
    r.first = system.particles().size();
    if (base.kind == RoughBase::Kind::lattice)
      {
        const int nbx = std::max(1, int(std::round(Lx / d_w))), nby = std::max(1, int(std::round(Ly / d_w)));
        for (int a = 0; a < nbx; ++a)
          for (int b = 0; b < nby; ++b)
            {
              const double zc = height();
              system.add_fixed_particle(base.species, 0.5 * d_w,
                                        Vector3(lo.x() + (a + 0.5) * Lx / nbx, lo.y() + (b + 0.5) * Ly / nby, zc));
              r.mean_top += (zc + 0.5 * d_w) / double(nbx * nby);
            }
        r.count = std::size_t(nbx * nby);
      }
    else
      {
        if (!(base.coverage > 0.0 && base.coverage <= 0.5))
          {
            std::ostringstream m;
            m << "rough base coverage " << base.coverage
              << ": must be in (0, 0.5] (random sequential addition of disks jams at 0.547)";
            throw InputError(m.str());
          }
        const double      disk = M_PI * d_w * d_w / 4.0;
        const std::size_t n    = std::max<std::size_t>(1, std::size_t(std::round(base.coverage * Lx * Ly / disk)));
        std::uniform_real_distribution<double> ux(0.0, Lx), uy(0.0, Ly);
        DiskGrid          grid(Lx, Ly, d_w);
        std::vector<double> tops;
        const std::size_t max_attempts = 1000000 + 1000 * n;
        std::size_t       attempts     = 0;
        while (tops.size() < n)
          {
            if (++attempts > max_attempts)
              {
                std::ostringstream m;
                m << "rough base: random sequential addition placed " << tops.size() << " of " << n
                  << " spheres (coverage " << double(tops.size()) * disk / (Lx * Ly) << " of "
                  << base.coverage << ") in " << max_attempts
                  << " attempts; ask for a lower coverage (a box of a few d_w jams earlier)";
                throw InputError(m.str());
              }
            const double x = ux(rng), y = uy(rng);
            if (!grid.free(x, y))
              continue;
            grid.add(x, y);
            const double zc = height();
            system.add_fixed_particle(base.species, 0.5 * d_w, Vector3(lo.x() + x, lo.y() + y, zc));
            tops.push_back(zc + 0.5 * d_w);
          }
        for (const double t : tops)
          r.mean_top += t / double(tops.size());
        r.count = tops.size();
      }
    r.coverage = double(r.count) * M_PI * d_w * d_w / 4.0 / (Lx * Ly);
    return r;
  }

  std::vector<std::size_t> add_staggered_glued_layer(DemSystem &system, const Vector3 &lo,
                                                     const Vector3 &hi, int n_x, int n_y, double z0,
                                                     double radius, double jitter, int species,
                                                     std::mt19937_64 &rng)
  {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const double             Lx = hi.x() - lo.x(), Ly = hi.y() - lo.y();
    std::vector<std::size_t> members;
    for (int a = 0; a < n_x; ++a)
      for (int b = 0; b < n_y; ++b)
        members.push_back(system.add_fixed_particle(
          species, radius,
          Vector3(lo.x() + (a + 0.5) * Lx / n_x, lo.y() + (b + 0.5 * (1 + (a % 2) * 0.5)) * Ly / n_y,
                  z0 + jitter * unit(rng))));
    return members;
  }
} // namespace granular::dem
