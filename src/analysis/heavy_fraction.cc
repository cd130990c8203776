// Binning of tagged points into the heavy-fraction field: how a particle
// set becomes the same kind of input as a continuum concentration.
#include <granular/analysis/argument_check.h>
#include <granular/analysis/grid_field.h>

#include <cmath>
#include <string>

namespace granular::analysis
{
  namespace
  {
    constexpr const char *where = "heavy_fraction_field";

    void check_axis(const char *name, double lo, double hi, std::size_t n)
    {
      if (n < 1)
        reject_argument(where, std::string("number of cells n") + name, 0, "[1, inf)");
      if (!std::isfinite(lo))
        reject_argument(where, std::string(name) + "_lo", lo, "(-inf, inf) m");
      if (!(hi > lo) || !std::isfinite(hi))
        reject_argument(where, std::string(name) + "_hi", hi,
                        ("(" + std::to_string(lo) + ", inf) m (above " + name + "_lo)").c_str());
    }

    // Cell index of coordinate c on [lo, hi] cut into n cells, or n if outside.
    // The upper edge belongs to the last cell, so a box drawn exactly around
    // the particles loses none.
    std::size_t cell(double c, double lo, double hi, std::size_t n)
    {
      if (c < lo || c > hi)
        return n;
      const auto i = static_cast<std::size_t>((c - lo) / (hi - lo) * static_cast<double>(n));
      return i < n ? i : n - 1;
    }
  } // namespace

  GridField heavy_fraction_field(const std::vector<TaggedPoint> &points, double x_lo, double x_hi,
                                 std::size_t nx, double z_lo, double z_hi, std::size_t nz)
  {
    check_axis("x", x_lo, x_hi, nx);
    check_axis("z", z_lo, z_hi, nz);

    std::vector<double> heavy(nx * nz, 0.0), total(nx * nz, 0.0);
    for (std::size_t p = 0; p < points.size(); ++p)
      {
        const TaggedPoint &q = points[p];
        if (!std::isfinite(q.x) || !std::isfinite(q.z))
          reject_input(where, "point " + std::to_string(p) + " has a non-finite position");
        if (!(q.weight >= 0) || !std::isfinite(q.weight))
          reject_argument(where, "weight of point " + std::to_string(p), q.weight, "[0, inf)");
        const std::size_t i = cell(q.x, x_lo, x_hi, nx), j = cell(q.z, z_lo, z_hi, nz);
        if (i == nx || j == nz)
          continue;
        total[j * nx + i] += q.weight;
        if (q.heavy)
          heavy[j * nx + i] += q.weight;
      }

    GridField f;
    f.dx         = (x_hi - x_lo) / static_cast<double>(nx);
    f.dz         = (z_hi - z_lo) / static_cast<double>(nz);
    f.x0         = x_lo + 0.5 * f.dx;
    f.z0         = z_lo + 0.5 * f.dz;
    f.nx         = nx;
    f.nz         = nz;
    f.x_sampling = Sampling::cell_centres;
    f.values.resize(nx * nz);
    for (std::size_t c = 0; c < nx * nz; ++c)
      f.values[c] = total[c] > 0 ? heavy[c] / total[c] : empty_cell;
    return f;
  }
} // namespace granular::analysis
