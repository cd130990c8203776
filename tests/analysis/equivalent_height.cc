// equivalent_height_interface: the column integral gives the displacement of
// a smeared interface exactly, whatever its width or its place on the grid
// (the contour of the same field does not).
#include <granular/analysis/interface.h>
#include <granular/analysis/spectrum.h>
#include <granular/core/errors.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::analysis;

namespace
{
  // c = (1 + tanh((z − h − a cos(πx/L · m))/w))/2 at cell centres of
  // [0, L] × [0, H], nx × nz cells.
  GridField tanh_field(double a, double w, unsigned nx, unsigned nz, double shift)
  {
    const double L = 0.2, H = 0.2, h = 0.1 + shift;
    GridField    f;
    f.nx = nx, f.nz = nz, f.dx = L / nx, f.dz = H / nz, f.x0 = f.dx / 2, f.z0 = f.dz / 2;
    f.x_sampling = Sampling::cell_centres;
    for (unsigned j = 0; j < nz; ++j)
      for (unsigned i = 0; i < nx; ++i)
        {
          const double x = f.x(i), z = f.z(j);
          f.values.push_back(0.5 * (1 + std::tanh((z - h - a * std::cos(6 * M_PI * x / L)) / w)));
        }
    return f;
  }
} // namespace

TEST_CASE("equivalent height recovers a smeared mode's amplitude independently of width and grid offset")
{
  // The tanh tails are e^{-2·100/w·...}: with w ≤ 5 mm and 100 mm to each
  // wall they are below 1e-17, so the column integral is exact to the
  // midpoint rule's error for tanh sampled at dz ≪ w (relative 1e-6 here).
  for (const double w : {0.001, 0.002, 0.005})
    for (const double shift : {0.0, 0.00013, 0.00037})
      {
        const GridField        f = tanh_field(0.0005, w, 180, 400, shift);
        const InterfaceProfile p = equivalent_height_interface(f);
        const Spectrum         s = amplitude_spectrum(p, Basis::cosine);
        // mode 6 of the cosine basis over L: k = 6/(2L) = 15 1/m.
        REQUIRE(s.k.at(5) == Approx(15.0).epsilon(1e-12));
        CHECK(s.amplitude.at(5) == Approx(0.0005).epsilon(1e-6));
        double mean = 0;
        for (const double z : p.z)
          mean += z / p.z.size();
        CHECK(mean == Approx(0.1 + shift).epsilon(1e-9));
      }
}

TEST_CASE("equivalent height refuses empty cells")
{
  GridField f = tanh_field(0.0005, 0.002, 10, 20, 0.0);
  f.values[3] = -1;
  CHECK_THROWS_AS(equivalent_height_interface(f), granular::InputError);
}
