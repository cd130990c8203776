// The dem_fingering container (fingering_container.h): its domain, walls
// and layers, the vibration started at a zero of its offset, and the
// settled bulk solid fraction of the gas model.
#include <granular/dem/fingering_container.h>
#include <granular/dem/gas_mean_field.h>
#include <granular/dem/parameters.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace granular::dem;

namespace
{
  /// Two species of disks in 2D: species 0 light-large, 1 heavy-small.
  DemParameters disks()
  {
    DemParameters p;
    p.species                 = {Material{}, Material{}};
    p.species[0].density      = 2500;
    p.species[1].density      = 6000;
    p.sizes                   = {SpeciesSize{2e-3, 0.1}, SpeciesSize{1.2e-3, 0.1}};
    p.settings.dimension      = 2;
    p.settings.disks          = true;
    p.settings.disk_thickness = 1.7e-3;
    p.settings.gravity        = Vector3(0, -9.81, 0);
    return p;
  }

  FingeringContainerGeometry small_box()
  {
    FingeringContainerGeometry g;
    g.width = 0.03, g.light_height = 0.01, g.heavy_height = 0.008, g.fill_fraction = 0.8;
    g.vibration_amplitude = 1e-3;
    return g;
  }
} // namespace

TEST_CASE("build_fingering_container: domain, walls and the two layers", "[dem][fingering_container]")
{
  const DemParameters              p = disks();
  const FingeringContainerGeometry g = small_box();
  FingeringContainer               c = build_fingering_container(g, p);
  const double d_max = 2e-3 * 1.1, h = g.bed_height();
  CHECK(c.top == Approx(4 * h + 20 * d_max));
  CHECK(c.system.domain().lo[1] == Approx(-1e-3 - 2 * d_max));
  CHECK(c.system.domain().hi[1] == c.top);
  CHECK(c.lo[1] == 0.0);
  CHECK(c.hi[0] == g.width);
  // Side walls and floor, no lid.
  CHECK(c.system.walls().size() == 3);
  CHECK(c.light.count == layer_count(0.8, g.width, g.light_height, p.sizes[0], 2));
  CHECK(c.heavy.count == layer_count(0.8, g.width, g.heavy_height, p.sizes[1], 2));
  REQUIRE(c.bed.layers.size() == 2);
  CHECK(c.bed.layers[0].species == 0); // heavy on top: light at the bottom
  CHECK(c.bed.layers[1].species == 1);
  CHECK(c.system.particles().size() == 0);
  std::mt19937_64 rng(3);
  insert_layered_bed(c.system, c.bed, rng);
  CHECK(c.system.particles().size() == c.light.count + c.heavy.count);
  for (std::size_t i = 0; i < c.system.particles().size(); ++i)
    {
      const Vector3 &x = c.system.particles().x[i];
      CHECK(x[0] > 0.0);
      CHECK(x[0] < g.width);
      CHECK(x[1] > 0.0);
    }

  FingeringContainerGeometry stable = g;
  stable.heavy_on_top               = false;
  const FingeringContainer s        = build_fingering_container(stable, p);
  CHECK(s.bed.layers[0].species == 1);
}

TEST_CASE("start_vibration starts at the next whole period", "[dem][fingering_container]")
{
  FingeringContainer c = build_fingering_container(small_box(), disks());
  std::mt19937_64    rng(3);
  insert_layered_bed(c.system, c.bed, rng);
  c.system.run(7);
  const double f = 50, dt = c.system.time_step();
  start_vibration(c.system, 1e-3, f, 1);
  const double periods = c.system.time() * f;
  CHECK(periods >= 1.0 - 1e-9);
  CHECK(c.system.time() - 1 / f < dt * (1 + 1e-9));
  CHECK(c.system.wall_motion().moving());
  // No amplitude: the bed still waits for the period, no motion is set.
  FingeringContainer still = build_fingering_container(small_box(), disks());
  std::mt19937_64    rng2(3);
  insert_layered_bed(still.system, still.bed, rng2);
  still.system.run(7);
  start_vibration(still.system, 0.0, f, 1);
  CHECK(still.system.time() == c.system.time());
  CHECK(!still.system.wall_motion().moving());
}

TEST_CASE("bulk_solid_fraction: the cells below 80 % of the bed, 0.6 without any", "[dem][fingering_container]")
{
  FingeringContainer   c = build_fingering_container(small_box(), disks());
  GasMeanFieldOptions gs;
  gs.cell_size = 4e-3;
  gs.lo        = c.lo, gs.hi = c.hi;
  gs.hi[1]     = 0.05;
  gs.lo[2] = 0, gs.hi[2] = 0;
  {
    GasMeanField empty(c.system, gs);
    empty.update(c.system);
    CHECK(bulk_solid_fraction(c.system, empty) == 0.6);
  }
  std::mt19937_64 rng(3);
  insert_layered_bed(c.system, c.bed, rng);
  GasMeanField gas(c.system, gs);
  gas.update(c.system);
  // The mean of the cells wholly below 0.8 of the highest centre, by hand.
  double top = 0;
  for (std::size_t i = 0; i < c.system.particles().size(); ++i)
    top = std::max(top, c.system.particles().x[i][1]);
  const double dz  = 0.05 / double(gas.nz());
  double       sum = 0;
  std::size_t  n   = 0;
  for (std::size_t k = 0; double(k + 1) * dz < 0.8 * top; ++k)
    for (std::size_t i = 0; i < gas.nx(); ++i)
      sum += gas.solid_fraction(i, 0, k), ++n;
  REQUIRE(n > 0);
  CHECK(bulk_solid_fraction(c.system, gas) == sum / double(n));
  CHECK(bulk_solid_fraction(c.system, gas) > 0.1);
  CHECK(bulk_solid_fraction(c.system, gas) < 0.74);
}
