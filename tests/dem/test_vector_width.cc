// The force pass and the kick and drift are compiled for several vector
// widths (AVX-512, AVX2, the x86-64 baseline), and the widest the CPU has
// runs (src/dem/hot_path.h). None fuses a multiply-add, so every width must
// give the bits of the baseline build. This test runs a bed of frictional
// Hertz spheres falling into contact over a wall and compares a hash of the
// state's bits with the one a build without the wide code gave
// (GRANULAR_DEM_NATIVE_BUILD defined, no -march: SSE2 only). On a machine
// with AVX-512 it checks that path against the baseline, on one with AVX2
// that one, on 1 and 2 threads. The prefetch of the pairs' particles
// (DemSystemOptions::prefetch) must not change a bit either.
//
// If the arithmetic of the contact law or the integrator is changed on
// purpose, the expected hash changes: record the new one with a baseline
// build (configure with -DCMAKE_CXX_FLAGS=-DGRANULAR_DEM_NATIVE_BUILD, run
// this test, take the hash it prints) and check the wide build against it.
#include <granular/dem/system.h>
#include <granular/dem/wall.h>

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>
#include <random>

using namespace granular::dem;

namespace
{
  /// The hash a baseline-only build gave for falling_bed() (see above).
  constexpr std::uint64_t baseline_hash = 0xdf80ac3b16310d6dull;

  /// 10 x 10 x 8 spheres of 5 mm on a jittered lattice 0.1 mm apart over a
  /// frictional wall, periodic in x and y, random velocities and spins,
  /// falling under gravity: 8000 steps of the reference model of
  /// bench/dem_throughput.cc (Hertz, Mindlin, Coulomb, e = 0.88).
  DemSystem falling_bed(unsigned threads, DemSystemOptions::Prefetch prefetch = DemSystemOptions::Prefetch::automatic)
  {
    const double d = 5e-3, a = d + 1e-4, L = 10 * a;
    Domain       box;
    box.lo       = Vector3::Zero();
    box.hi       = Vector3(L, L, 0.1);
    box.periodic = {{true, true, false}};
    DemSystemOptions set;
    set.time_step = 1e-5;
    set.skin      = 1e-3;
    set.threads   = threads;
    set.prefetch  = prefetch;
    Material  glass; // rho = 2500, E = 5e7, nu = 0.3, e = 0.88, mu = 0.5 (the defaults)
    DemSystem sys(box, {glass}, SpringCoefficients{},
                  {"hertz/material", "hertz/liggghts", "mindlin", "coulomb"}, set);
    sys.add_wall(PlaneWall{});
    std::mt19937_64                        rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 8; ++k)
      for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j)
          sys.add_particle(0, 0.5 * d,
                           Vector3((i + 0.5) * a + 4e-5 * u(rng), (j + 0.5) * a + 4e-5 * u(rng),
                                   0.5 * d + 2e-4 + k * a),
                           0.3 * Vector3(u(rng), u(rng), u(rng)), 30.0 * Vector3(u(rng), u(rng), u(rng)));
    sys.run(8000);
    return sys;
  }
} // namespace

TEST_CASE("The wide-vector force pass gives the baseline build's bits", "[dem][threads]")
{
  for (const unsigned threads : {1u, 2u})
    {
      const DemSystem     sys  = falling_bed(threads);
      const std::uint64_t hash = state_hash(sys.particles());
      std::printf("vector-width test, %u thread(s): %zu contacts, state %016llx\n", threads,
                  sys.contacts().size(), static_cast<unsigned long long>(hash));
      INFO(threads << " thread(s): state " << std::hex << hash);
      CHECK(sys.contacts().size() > 1000); // the bed has come into contact
      CHECK(hash == baseline_hash);
    }
}

TEST_CASE("Prefetching the pairs' particles changes no bit", "[dem][threads]")
{
  using Prefetch = DemSystemOptions::Prefetch;
  // The bed is far below the automatic threshold: no prefetch unless asked.
  CHECK_FALSE(falling_bed(1).prefetching());
  for (const unsigned threads : {1u, 2u})
    for (const Prefetch mode : {Prefetch::on, Prefetch::off})
      {
        const DemSystem sys = falling_bed(threads, mode);
        INFO(threads << " thread(s), prefetch " << (mode == Prefetch::on ? "on" : "off"));
        CHECK(sys.prefetching() == (mode == Prefetch::on));
        CHECK(state_hash(sys.particles()) == baseline_hash);
      }
}
