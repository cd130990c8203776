// Interface extraction: the first upward crossing of a level in every
// column of a field, the one path from a continuum concentration or a
// binned particle set to an interface profile.
#include <granular/analysis/argument_check.h>
#include <granular/analysis/interface.h>

#include <cmath>
#include <string>

namespace granular::analysis
{
  namespace
  {
    constexpr const char *where = "extract_interface";

    // Height of the first crossing of `level` in column i, scanning upward.
    double column_crossing(const GridField &f, std::size_t i, double level)
    {
      bool   have_below = false; // a non-empty sample below the level has been seen
      double z_below = 0, v_below = 0;
      for (std::size_t j = 0; j < f.nz; ++j)
        {
          const double v = f.values[j * f.nx + i];
          if (std::isnan(v))
            reject_input(where, "the field is NaN at column " + std::to_string(i) + ", row " +
                                  std::to_string(j));
          if (is_empty(v)) // empty cell: bridged by the interpolation
            continue;
          const double z = f.z(j);
          if (v >= level)
            {
              if (!have_below) // heavy already at the lowest sample
                return z;
              return z_below + (level - v_below) / (v - v_below) * (z - z_below);
            }
          have_below = true;
          z_below    = z;
          v_below    = v;
        }
      if (!have_below)
        reject_input(where, "column " + std::to_string(i) + " (x = " + std::to_string(f.x(i)) +
                              " m) has no non-empty cell: use fewer or larger cells");
      return z_below; // light up to the top: the highest non-empty sample
    }
  } // namespace

  namespace
  {
    // The columns at least wall_margin from both ends, each reduced to a
    // height by `height(i)`; the slack of 1e-9 dx keeps a column that sits
    // exactly at the margin despite the rounding of x0 + i dx.
    template <class Height>
    InterfaceProfile columns(const GridField &field, double wall_margin, const char *function, const Height &height)
    {
      if (!(wall_margin >= 0) || !std::isfinite(wall_margin))
        reject_argument(function, "wall margin", wall_margin, "[0, inf) m");
      const double     x_first = field.x(0), x_last = field.x(field.nx - 1);
      const double     slack   = 1e-9 * field.dx;
      InterfaceProfile p;
      p.sampling = field.x_sampling;
      for (std::size_t i = 0; i < field.nx; ++i)
        {
          const double x = field.x(i);
          if (x - x_first + slack < wall_margin || x_last - x + slack < wall_margin)
            continue;
          p.x.push_back(x);
          p.z.push_back(height(i));
        }
      if (p.x.empty())
        reject_argument(function, "wall margin", wall_margin,
                        ("[0, " + std::to_string(0.5 * (x_last - x_first)) + "] m (half the field's x extent)")
                          .c_str());
      return p;
    }
  } // namespace

  InterfaceProfile extract_interface(const GridField &field, double level, double wall_margin)
  {
    field.validate(where);
    if (!(level > 0 && level < 1))
      reject_argument(where, "level", level, "(0, 1)");
    return columns(field, wall_margin, where, [&](std::size_t i) { return column_crossing(field, i, level); });
  }

  InterfaceProfile equivalent_height_interface(const GridField &field, double wall_margin)
  {
    constexpr const char *fn = "equivalent_height_interface";
    field.validate(fn);
    const double z_top = field.z0 + (static_cast<double>(field.nz) - 0.5) * field.dz;
    return columns(field, wall_margin, fn, [&](std::size_t i) {
      double heavy = 0; // ∫ c dz by the midpoint rule
      for (std::size_t j = 0; j < field.nz; ++j)
        {
          const double v = field.values[j * field.nx + i];
          if (std::isnan(v) || is_empty(v))
            reject_input(fn, "the field is empty or NaN at column " + std::to_string(i) + ", row " +
                               std::to_string(j) + " (a continuum field is needed)");
          heavy += v * field.dz;
        }
      return z_top - heavy;
    });
  }

  InterfaceProfile extract_interface(const std::vector<TaggedPoint> &points, double x_lo,
                                     double x_hi, std::size_t nx, double z_lo, double z_hi,
                                     std::size_t nz, double level, double wall_margin)
  {
    return extract_interface(heavy_fraction_field(points, x_lo, x_hi, nx, z_lo, z_hi, nz), level,
                             wall_margin);
  }
} // namespace granular::analysis
