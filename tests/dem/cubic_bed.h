#ifndef granular_tests_dem_cubic_bed_h
#define granular_tests_dem_cubic_bed_h

// A packed bed for the mean-field gas tests: laterally uniform, at rest.

#include <granular/dem/gas_mean_field.h>
#include <granular/dem/system.h>

#include <functional>

namespace granular::dem::testing
{
  constexpr double g = 9.81;

  /// A simple cubic lattice of spheres of diameter d touching each other,
  /// filling the gas grid [0, 20] x [0, 10] x [0, 30] mm: phi = pi/6 in
  /// every 5 mm cell (the cloud-in-cell weights keep a uniform bed uniform
  /// up to the grid's faces).
  struct CubicBed
  {
    static constexpr double d = 1e-3, rho = 2500, H = 0.03, H_grid = 0.03, Lx = 0.02, Ly = 0.01;
    DemSystem               sys;
    /// `keep(i, j, k)` false leaves lattice site (i, j, k) empty (all filled by default).
    explicit CubicBed(const std::function<bool(int, int, int)> &keep = {}) : sys(make())
    {
      for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 10; ++j)
          for (int k = 0; k < 30; ++k)
            if (!keep || keep(i, j, k))
              sys.add_particle(0, 0.5 * d, Vector3((i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d));
    }
    static DemSystem make()
    {
      Domain box;
      box.lo = Vector3::Zero();
      box.hi = Vector3(Lx, Ly, 0.05);
      DemSystemOptions set;
      set.gravity = Vector3(0, 0, -g);
      return DemSystem(box, {Material{rho, 5e7, 0.3, 0.5, 0.3}}, SpringCoefficients{},
                       {"hertz/material", "hertz/liggghts", "none", "coulomb"}, set);
    }
    GasMeanFieldOptions gas(double U) const
    {
      GasMeanFieldOptions s;
      s.superficial_velocity = U;
      s.lo                   = Vector3::Zero();
      s.hi                   = Vector3(Lx, Ly, H_grid);
      return s;
    }
  };
} // namespace granular::dem::testing

#endif
