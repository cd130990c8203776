// The DEM shear cell (shear_cell.h): what build_shear_cell places, and the
// typical contact stiffness against the contact laws' own force-overlap
// relations.
#include <granular/dem/shear_cell.h>

#include "dem_test_setup.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::dem;

TEST_CASE("typical_contact_stiffness is dF/d(delta) at the given force", "[dem][shear_cell]")
{
  Material m;
  m.youngs_modulus = 5e7;
  m.poisson_ratio  = 0.3;
  SpringCoefficients k;
  k.k_n = 2e5;
  k.K_n = 1e9;
  const double d = 2e-3, F = 0.02;
  CHECK(typical_contact_stiffness(testing::lsd(), m, k, d, F) == k.k_n);
  // hertz: F = K_n δ^{3/2}, dF/dδ = 3/2 K_n δ^{1/2}.
  ContactModelKeywords hertz = testing::lsd();
  hertz.normal               = "hertz";
  const double delta_t       = std::pow(F / k.K_n, 2.0 / 3.0);
  CHECK(typical_contact_stiffness(hertz, m, k, d, F) == Approx(1.5 * k.K_n * std::sqrt(delta_t)).epsilon(1e-12));
  // hertz/material: F = 4/3 Y* sqrt(R*) δ^{3/2}, Y* = E/(2(1 − ν²)), R* = d/4;
  // central difference of F at the δ that carries F.
  const double Y = m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio)), R = 0.25 * d;
  const auto   force = [&](double delta) { return 4.0 / 3.0 * Y * std::sqrt(R) * std::pow(delta, 1.5); };
  const double delta = std::pow(3.0 * F / (4.0 * Y * std::sqrt(R)), 2.0 / 3.0), h = 1e-6 * delta;
  REQUIRE(force(delta) == Approx(F).epsilon(1e-12));
  CHECK(typical_contact_stiffness(testing::hertz(), m, k, d, F) ==
        Approx((force(delta + h) - force(delta - h)) / (2 * h)).epsilon(1e-8));
}

TEST_CASE("build_shear_cell places two walls and a lattice between them", "[dem][shear_cell]")
{
  Material m;
  m.density = 2500;
  SpeciesSize size;
  size.diameter = 1e-3;
  SpringCoefficients k;
  k.k_n = 2e4;
  DemSystemOptions settings; // default gravity
  std::mt19937_64 rng(3);
  const ShearCellGeometry g{4, 5, 6, 0.2};
  const ShearCell cell = build_shear_cell(g, {m}, size, k, testing::lsd(), settings, 1.0, rng);
  CHECK(cell.n_wall == 20);
  // floor(L/(1.05 d)) sites per row, round(H d / 1.05 d) layers.
  CHECK(cell.n_mobile == std::size_t(3 * 4 * 6));
  CHECK(cell.system.particles().size() == 2 * cell.n_wall + cell.n_mobile);
  CHECK(cell.top_members.size() == cell.n_wall);
  CHECK(std::abs(cell.z_bottom) <= 0.2e-3);
  // The top wall sits above the last lattice layer and a wall radius.
  CHECK(cell.gap() > 5 * 1.05e-3 + 1e-3);
  CHECK(cell.gap() == Approx(cell.top_height() - cell.z_bottom));
  double mass = 0;
  for (const auto i : cell.top_members)
    mass += cell.system.particles().mass[i];
  CHECK(cell.top_mass == Approx(mass).epsilon(1e-14));
}
