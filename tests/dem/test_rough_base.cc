// Rough walls of glued spheres (rough_base.h) and the layering measure
// (layering.h): the lattice base is the chute's formula, the random base
// reaches its coverage without projected overlaps (through the periodic
// faces) at heights within the set band, and the layering order is 1 for
// planes and small for a random packing.
#include <granular/core/errors.h>
#include <granular/dem/layering.h>
#include <granular/dem/rough_base.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace granular::dem;

namespace
{
  DemSystem make_box(double L)
  {
    Domain box;
    box.lo       = Vector3(0, 0, -0.01);
    box.hi       = Vector3(L, L, 0.2);
    box.periodic = {{true, true, false}};
    DemSystemOptions set;
    return DemSystem(box, {Material{}}, SpringCoefficients{}, {}, set);
  }
} // namespace

TEST_CASE("add_rough_base: lattice as the chute built it, random at its coverage", "[dem][rough_base]")
{
  const double d = 5e-3, L = 10 * d;
  SECTION("lattice")
  {
    DemSystem       sys = make_box(L);
    RoughBase       base;
    base.diameter  = 2 * d;
    base.roughness = 0.1;
    std::mt19937_64 rng(7), ref(7);
    const auto      r = add_rough_base(sys, Vector3::Zero(), Vector3(L, L, 0), base, rng);
    REQUIRE(r.count == 25);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    double top = 0;
    for (int a = 0, k = 0; a < 5; ++a)
      for (int b = 0; b < 5; ++b, ++k)
        {
          const double zc = 0.5 * base.diameter * (1.0 + 0.1 * (1.0 + unit(ref)));
          CHECK(sys.particles().x[r.first + std::size_t(k)] == Vector3((a + 0.5) * L / 5, (b + 0.5) * L / 5, zc));
          top += (zc + 0.5 * base.diameter) / 25.0;
        }
    CHECK(r.mean_top == top);
    CHECK(r.coverage == Approx(25 * M_PI / 4 * 4 * d * d / (L * L)));
  }
  SECTION("random")
  {
    for (const double coverage : {0.3, 0.5})
      {
        DemSystem sys = make_box(L);
        RoughBase base;
        base.kind      = RoughBase::Kind::random;
        base.diameter  = d;
        base.roughness = 0.5;
        base.coverage  = coverage;
        std::mt19937_64 rng(3);
        const auto      r = add_rough_base(sys, Vector3::Zero(), Vector3(L, L, 0), base, rng);
        const auto     &x = sys.particles().x;
        CHECK(r.count == std::size_t(std::round(coverage * L * L / (M_PI * d * d / 4))));
        CHECK(std::abs(r.coverage - coverage) < 0.01);
        double top = 0;
        for (std::size_t i = r.first; i < r.first + r.count; ++i)
          {
            CHECK(sys.particles().fixed[i]);
            CHECK(x[i].z() >= 0.5 * d);
            CHECK(x[i].z() <= 0.5 * d * (1 + 2 * 0.5));
            top += (x[i].z() + 0.5 * d) / double(r.count);
            for (std::size_t j = r.first; j < i; ++j)
              {
                double dx = x[i].x() - x[j].x(), dy = x[i].y() - x[j].y();
                dx -= L * std::round(dx / L);
                dy -= L * std::round(dy / L);
                CHECK(dx * dx + dy * dy >= d * d * (1 - 1e-12));
              }
          }
        CHECK(r.mean_top == Approx(top).epsilon(1e-12));
      }
  }
  SECTION("bad coverage")
  {
    DemSystem sys = make_box(L);
    RoughBase base;
    base.kind     = RoughBase::Kind::random;
    base.diameter = d;
    std::mt19937_64 rng(1);
    base.coverage = 0.6;
    CHECK_THROWS_AS(add_rough_base(sys, Vector3::Zero(), Vector3(L, L, 0), base, rng), granular::InputError);
    CHECK_THROWS_AS(RoughBase::parse_kind("hexagonal", "DEM chute/Base"), granular::InputError);
    CHECK(RoughBase::parse_kind("random", "x") == RoughBase::Kind::random);
  }
}

TEST_CASE("add_staggered_glued_layer: the shear cell's wall", "[dem][rough_base]")
{
  const double    d = 5e-3, L = 6 * d;
  DemSystem       sys = make_box(L);
  std::mt19937_64 rng(11), ref(11);
  const auto members = add_staggered_glued_layer(sys, Vector3::Zero(), Vector3(L, L, 0), 6, 6, 0.02, 0.5 * d,
                                                 0.2 * d, 0, rng);
  REQUIRE(members.size() == 36);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int a = 0, k = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b, ++k)
      CHECK(sys.particles().x[members[std::size_t(k)]] ==
            Vector3((a + 0.5) * L / 6, (b + 0.5 * (1 + (a % 2) * 0.5)) * L / 6, 0.02 + 0.2 * d * unit(ref)));
}

TEST_CASE("layering: 1 for planes, small for a random packing", "[dem][layering]")
{
  const double d = 5e-3, L = 10 * d;
  DemSystem    planes = make_box(L);
  const double a      = 0.82 * d;
  for (int k = 0; k < 12; ++k)
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j)
        planes.add_particle(0, 0.5 * d, Vector3((i + 0.5) * d, (j + 0.5) * d, 0.01 + k * a), Vector3::Zero());
  const Layering ordered = layering(planes.particles(), 2, 0.0, 0.2, 0.6 * d, 1.2 * d, 121);
  CHECK(ordered.count == 1200);
  CHECK(ordered.order > 0.99);
  CHECK(ordered.spacing == Approx(a).epsilon(0.01));

  DemSystem                              gas = make_box(L);
  std::mt19937_64                        rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 1200; ++k)
    gas.add_particle(0, 0.5 * d, Vector3(u(rng) * L, u(rng) * L, 0.01 + u(rng) * 12 * a), Vector3::Zero());
  const Layering disordered = layering(gas.particles(), 2, 0.01, 0.01 + 12 * a, 0.6 * d, 1.2 * d, 121);
  CHECK(disordered.order < 0.1);
  // The window holds no particle: nothing to measure.
  CHECK(layering(gas.particles(), 2, 1.0, 2.0, 0.6 * d, 1.2 * d).count == 0);
  CHECK_THROWS_AS(layering(gas.particles(), 2, 0.0, 1.0, 0.0, 1.0), granular::InternalError);
}
