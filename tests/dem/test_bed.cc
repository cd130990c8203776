// Bed building (bed.h): the insertion lattice reproduces the scenes' loose
// lattices, box walls, layered insertion without overlaps, layer counts.
#include <granular/dem/bed.h>
#include <granular/core/errors.h>
#include <granular/core/interrupt.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <csignal>
#include <memory>
#include <random>

using namespace granular::dem;

TEST_CASE("LooseLattice: the sites, order and arithmetic of the scenes' lattices", "[dem][bed]")
{
  // dem_chute: nmx = floor(Lx / sz) sites at (a + 0.5) Lx / nmx, layers at z0 + k sz.
  const double d = 5e-3, sz = 1.05 * 1.1 * d, Lx = 10 * d, Ly = 7.3 * d;
  const double z0 = 2.2 * d + 0.5 * sz + 0.05 * d;
  LooseLattice l;
  l.lo      = Vector3(0, 0, z0);
  l.hi      = Vector3(Lx, Ly, 0);
  l.spacing = sz;
  const int nmx = int(std::floor(Lx / sz)), nmy = int(std::floor(Ly / sz));
  CHECK(l.per_layer() == std::size_t(nmx * nmy));
  const std::size_t n     = std::size_t(2.5 * nmx * nmy);
  const auto        sites = l.sites(n);
  REQUIRE(sites.size() == n);
  std::size_t s = 0;
  for (int k = 0; k < 3 && s < n; ++k)
    for (int a = 0; a < nmx && s < n; ++a)
      for (int b = 0; b < nmy && s < n; ++b, ++s)
        CHECK(sites[s] == Vector3((a + 0.5) * Lx / nmx, (b + 0.5) * Ly / nmy, z0 + k * sz));
  // 2D: one horizontal axis (x), up = y, z = 0.
  LooseLattice plane;
  plane.lo        = Vector3(1e-3, 2e-3, 0);
  plane.hi        = Vector3(11e-3, 0, 0);
  plane.spacing   = 3e-3;
  plane.up        = 1;
  plane.dimension = 2;
  const auto row  = plane.sites(4);
  CHECK(plane.per_layer() == 3);
  const double L = plane.hi.x() - plane.lo.x();
  CHECK(row[2] == Vector3(1e-3 + 2.5 * L / 3, 2e-3, 0));
  CHECK(row[3] == Vector3(1e-3 + 0.5 * L / 3, 2e-3 + 1 * 3e-3, 0));
}

TEST_CASE("layer_count, box walls and a layered insertion without overlaps", "[dem][bed]")
{
  const SpeciesSize size{2e-3, 0.1};
  // φ A h / (π d² (1 + p²/3) / 4) in 2D, φ A h / (π d³ (1 + p²) / 6) in 3D.
  CHECK(layer_count(0.8, 0.04, 0.01, size, 2) ==
        std::size_t(std::llround(0.8 * 4e-4 / (M_PI / 4 * 4e-6 * (1 + 0.01 / 3)))));
  CHECK(layer_count(0.6, 1e-4, 0.01, size, 3) ==
        std::size_t(std::llround(0.6e-6 / (M_PI / 6 * 8e-9 * 1.01))));
  CHECK_THROWS_AS(layer_count(0.0, 1, 1, size, 3), granular::InputError);

  for (const int dim : {3, 2})
    {
      Domain box;
      box.lo       = Vector3(0, 0, dim == 2 ? -0.01 : 0);
      box.hi       = Vector3(0.02, dim == 2 ? 0.05 : 0.012, dim == 2 ? 0.01 : 0.05);
      box.periodic = {{false, dim == 3, false}};
      DemSystemOptions set;
      set.dimension = dim;
      set.disks     = dim == 2;
      set.gravity   = dim == 2 ? Vector3(0, -9.81, 0) : Vector3(0, 0, -9.81);
      DemSystem sys(box, {Material{}, Material{6000, 5e7, 0.3, 0.5, 0.5}}, SpringCoefficients{}, {}, set);
      const auto walls = add_box_walls(sys, box.lo, box.hi, 1);
      // 3D periodic in y: x faces and the floor; 2D: x faces and the floor (no lid).
      CHECK(walls.size() == 3);
      for (const auto &w : sys.walls())
        CHECK(w.species == 1);
      const int up = up_axis(sys);
      CHECK(up == (dim == 2 ? 1 : 2));
      LayeredBed bed;
      bed.lo     = box.lo;
      bed.hi     = box.hi;
      bed.speed  = 0.01;
      bed.layers = {{0, SpeciesSize{2e-3, 0.1}, 60}, {1, SpeciesSize{1.4e-3, 0.1}, 90}};
      std::mt19937_64 rng(5);
      const auto      ins = insert_layered_bed(sys, bed, rng);
      const auto     &p   = sys.particles();
      REQUIRE(p.size() == 150);
      CHECK(ins.first == std::vector<std::size_t>{0, 60});
      double highest_light = 0, lowest_heavy = 1, min_gap = 1;
      for (std::size_t i = 0; i < p.size(); ++i)
        {
          CHECK(p.species[i] == (i < 60 ? 0 : 1));
          if (i < 60)
            highest_light = std::max(highest_light, p.x[i][up] + p.radius[i]);
          else
            lowest_heavy = std::min(lowest_heavy, p.x[i][up] - p.radius[i]);
          for (int a = 0; a < dim; ++a)
            if (!box.periodic[a])
              min_gap = std::min(min_gap, p.x[i][a] - p.radius[i] - box.lo[a]);
          for (std::size_t j = 0; j < i; ++j)
            min_gap = std::min(min_gap, sys.domain().minimum_image(p.x[i] - p.x[j]).norm() -
                                          p.radius[i] - p.radius[j]);
        }
      CHECK(highest_light <= lowest_heavy); // layers stacked in order
      CHECK(min_gap > 0.0);                 // nothing overlaps a particle or a wall
      CHECK(ins.top <= box.hi[up]);
      // A domain too short for the lattice is an InputError.
      bed.layers[1].count = 100000;
      CHECK_THROWS_AS(insert_layered_bed(sys, bed, rng), granular::InputError);
    }
}

TEST_CASE("settle keeps an external force the system already had", "[dem][bed]")
{
  Domain box;
  box.lo       = Vector3(0, 0, 0);
  box.hi       = Vector3(0.02, 0.02, 0.05);
  box.periodic = {{true, true, false}};
  DemSystem sys(box, {Material{}}, SpringCoefficients{}, {"hooke", "restitution", "none", "coulomb"});
  add_box_walls(sys, box.lo, box.hi);
  sys.add_particle(0, 2.5e-3, Vector3(0.01, 0.01, 0.01));
  // An upward push of half the weight: the sphere rests with half the overlap.
  const double m = sys.particles().mass[0];
  sys.set_external_force([m](const ParticleSet &, std::size_t, double) { return Vector3(0, 0, 0.5 * m * 9.81); });
  SettleOptions o;
  o.minimum_time = 0.05;
  const auto r   = settle(sys, o);
  CHECK(r.settled);
  REQUIRE(sys.external_force());
  CHECK(sys.external_force()(sys.particles(), 0, 0.0).z() == Approx(0.5 * m * 9.81));
  const double k_n = SpringCoefficients{}.k_n;
  CHECK(2.5e-3 - sys.particles().x[0].z() == Approx(0.5 * m * 9.81 / k_n).epsilon(1e-3));
}

TEST_CASE("run_interruptibly gives the bits of one run and stops within its poll interval", "[dem][bed]")
{
  Domain box;
  box.lo       = Vector3(0, 0, 0);
  box.hi       = Vector3(0.02, 0.02, 0.05);
  box.periodic = {{true, true, false}};
  const auto make = [&] {
    auto sys = std::make_unique<DemSystem>(box, std::vector<Material>{Material{}}, SpringCoefficients{},
                                           ContactModelKeywords{"hooke", "restitution", "none", "coulomb"});
    add_box_walls(*sys, box.lo, box.hi);
    sys->add_particle(0, 2.5e-3, Vector3(0.01, 0.01, 0.02));
    sys->add_particle(0, 2.5e-3, Vector3(0.0105, 0.01, 0.03));
    return sys;
  };
  auto a = make(), b = make();
  a->run(1234);
  run_interruptibly(*b, 1234);
  CHECK(a->step_count() == b->step_count());
  CHECK(a->particles().x[1] == b->particles().x[1]);
  CHECK(a->particles().v[1] == b->particles().v[1]);
  // A stop request (as from SIGTERM) ends a long run and a settling at once.
  granular::request_interrupt(SIGTERM);
  const auto before = b->step_count();
  CHECK_THROWS_AS(run_interruptibly(*b, 1000000), granular::Interrupted);
  CHECK_THROWS_AS(settle(*b), granular::Interrupted);
  CHECK(b->step_count() == before);
  granular::clear_interrupt();
}
