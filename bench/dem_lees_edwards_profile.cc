// bench_dem_lees_edwards_profile OUT_DIR: the Lees–Edwards figures of
// docs/theory/dem.md §4a. 256 frictional spheres (LSD, e = 0.88, μ = 0.5,
// φ ≈ 0.53, L = 6.3 d) sheared at γ̇ = 20 /s by their images:
//  - started on the imposed profile: the mean u_x(z) over strain 0.5–2.5 in
//    8 slabs against γ̇ (z − L/2)  (lees_edwards_profile.csv/.png);
//  - started at rest: the least-squares slope of u_x(z) per window of 0.25
//    strain, as the profile builds up from the sheared faces
//    (lees_edwards_startup.csv/.png).
// The set-up is that of tests/dem/test_lees_edwards.cc (dem/sheared_assembly.h).
#include <granular/dem/sheared_assembly.h>
#include <granular/dem/system.h>
#include <granular/io/csv.h>
#include <granular/io/plot.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>

using namespace granular;
using namespace granular::dem;

namespace
{
  constexpr double rate = 20.0;

  DemSystem assembly(bool ramp, double &L)
  {
    return dem::sheared_assembly(rate, 2, L, ramp);
  }

  /// Least-squares slope of u_x against z over all particles, accumulated.
  struct SlopeFit
  {
    double szz = 0, szu = 0, sz = 0, su = 0, n = 0;
    void   add(double z, double u)
    {
      szz += z * z, szu += z * u, sz += z, su += u, n += 1;
    }
    double slope() const { return (szu - sz * su / n) / (szz - sz * sz / n); }
  };
} // namespace

int main(int argc, char **argv)
{
  const std::filesystem::path out = argc > 1 ? argv[1] : ".";
  std::filesystem::create_directories(out);
  double L;

  {
    DemSystem   sys = assembly(true, L);
    const auto &p   = sys.particles();
    sys.run(std::size_t(0.5 / rate / sys.time_step()));
    const int           n_bins = 8;
    std::vector<double> u(n_bins, 0.0), z(n_bins, 0.0), c(n_bins, 0.0);
    while (rate * sys.time() < 2.5)
      {
        sys.run(20);
        for (std::size_t i = 0; i < p.size(); ++i)
          {
            const int b = std::min(n_bins - 1, int(p.x[i].z() / L * n_bins));
            u[b] += p.v[i].x(), z[b] += p.x[i].z(), c[b] += 1;
          }
      }
    io::Table   table({"z_over_L", "u_over_U", "line_over_U", "samples"});
    io::Series  measured{"DEM, strain 0.5-2.5", {}, {}, "o", {}}, line{"gamma_dot (z - L/2)", {}, {}, "-", {}};
    for (int b = 0; b < n_bins; ++b)
      {
        const double zl = z[b] / c[b] / L, ul = u[b] / c[b] / (rate * L);
        table.add_row({zl, ul, zl - 0.5, c[b]});
        measured.x.push_back(zl), measured.y.push_back(ul);
        std::cout << "z/L " << zl << "  u/U " << ul << "  line " << zl - 0.5 << "\n";
      }
    line.x = {0.0, 1.0};
    line.y = {-0.5, 0.5};
    table.write_csv(out / "lees_edwards_profile.csv");
    io::Plot("Lees-Edwards shear, 256 spheres, started on the profile", "z / L_z", "u_x / U")
      .add(measured)
      .add(line)
      .write_png(out / "lees_edwards_profile.png");
  }
  {
    DemSystem    sys = assembly(false, L);
    const auto  &p   = sys.particles();
    io::Table    table({"strain", "slope_over_rate"});
    io::Series   slope{"DEM, started at rest", {}, {}, "o-", {}};
    for (double end = 0.25; end <= 4.0 + 1e-9; end += 0.25)
      {
        SlopeFit fit;
        while (rate * sys.time() < end)
          {
            sys.run(20);
            for (std::size_t i = 0; i < p.size(); ++i)
              fit.add(p.x[i].z() - 0.5 * L, p.v[i].x());
          }
        table.add_row({end, fit.slope() / rate});
        slope.x.push_back(end), slope.y.push_back(fit.slope() / rate);
        std::cout << "strain " << end << "  slope / rate " << fit.slope() / rate << "\n";
      }
    table.write_csv(out / "lees_edwards_startup.csv");
    io::Plot("Lees-Edwards shear from rest: build-up of the profile", "strain (end of window)",
             "slope of u_x(z) / gamma_dot")
      .add(slope)
      .add({"imposed", {0.0, 4.0}, {1.0, 1.0}, "--", {}})
      .y_range(0.0, 1.2)
      .write_png(out / "lees_edwards_startup.png");
  }
  return 0;
}
