// The force pass runs over a thread's pairs in chunks and closes (finishes
// and kicks) each particle as soon as its sum is complete. Where the chunks
// start depends on the thread split, so a bed with many chunks per thread
// must still give the same bits on 1 to 4 threads: a particle closed
// before its last pair was added would not. The bed is periodic, so with 3
// and 4 threads the first thread also has cross pairs with the last; on a
// 2-core machine 4 threads also run with fewer cores than threads.
#include "dem_test_setup.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace granular::dem;
using namespace granular::dem::testing;

namespace
{
  /// A periodic hexagonal bed of 64 x 60 disks in contact (overlap 1e-5 m,
  /// as in bench/dem_throughput.cc) with random velocities and spins, 400
  /// steps: 11 520 contacts, several chunks of pairs on every thread.
  DemSystem shaken_bed_system(unsigned threads)
  {
    const double d = 5e-3, a = d - 1e-5, row = a * std::sqrt(3.0) / 2.0;
    const int    n_x = 64, n_y = 60;
    Domain       box;
    box.lo       = Vector3(0.0, 0.0, -d);
    box.hi       = Vector3(n_x * a, n_y * row, d);
    box.periodic = {{true, true, false}};
    DemSystemOptions set;
    set.threads   = threads;
    set.dimension = 2;
    set.disks     = true;
    set.gravity   = Vector3::Zero();
    Material glass;
    DemSystem sys(box, {glass}, SpringCoefficients{},
                  {"hertz/material", "hertz/liggghts", "mindlin", "coulomb"}, set);
    std::mt19937                           rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int r = 0; r < n_y; ++r)
      for (int c = 0; c < n_x; ++c)
        sys.add_particle(0, 0.5 * d, Vector3((c + 0.5 * (r % 2) + 0.25) * a, (r + 0.5) * row, 0.0),
                         Vector3(0.05 * u(rng), 0.05 * u(rng), 0.0), Vector3(0.0, 0.0, 20.0 * u(rng)));
    return sys;
  }

  ParticleSet shaken_bed(unsigned threads, std::size_t &n_contacts)
  {
    DemSystem sys = shaken_bed_system(threads);
    sys.run(400);
    n_contacts = sys.contacts().size();
    return sys.particles();
  }
} // namespace

TEST_CASE("The chunked force pass gives the same bits on 1 to 4 threads", "[dem][threads]")
{
  std::size_t       contacts = 0, other = 0;
  const ParticleSet one      = shaken_bed(1, contacts);
  for (const unsigned threads : {2u, 3u, 4u})
    {
      const ParticleSet many = shaken_bed(threads, other);
      double            max_dx = 0, max_dv = 0, max_dw = 0;
      for (std::size_t i = 0; i < one.size(); ++i)
        {
          max_dx = std::max(max_dx, (one.x[i] - many.x[i]).norm());
          max_dv = std::max(max_dv, (one.v[i] - many.v[i]).norm());
          max_dw = std::max(max_dw, (one.omega[i] - many.omega[i]).norm());
        }
      INFO(threads << " threads: max |dx| " << max_dx << " m, |dv| " << max_dv << " m/s, |dw| "
                   << max_dw << " rad/s; " << contacts << " contacts");
      CHECK(other == contacts);
      CHECK(max_dx == 0.0);
      CHECK(max_dv == 0.0);
      CHECK(max_dw == 0.0);
    }
  CHECK(contacts > 2000); // a dense bed, not a dispersed one
}

// run(n) writes the contacts' forces only in its last step (the only one an
// observer can read); they must be those that n calls of step() leave.
TEST_CASE("After run(n) the contact forces are those of n single steps", "[dem][threads]")
{
  for (const unsigned threads : {1u, 2u})
    {
      DemSystem by_run = shaken_bed_system(threads), by_step = shaken_bed_system(threads);
      by_run.run(0); // nothing
      by_run.run(399);
      by_run.run(1);
      by_run.run(100);
      for (int s = 0; s < 500; ++s)
        by_step.step();
      const auto a = by_run.contacts(), b = by_step.contacts();
      REQUIRE(a.size() == b.size());
      double max_df = 0;
      for (std::size_t c = 0; c < a.size(); ++c)
        {
          CHECK(a[c].id1 == b[c].id1);
          CHECK(a[c].id2 == b[c].id2);
          max_df = std::max(max_df, (a[c].force - b[c].force).norm());
        }
      INFO(threads << " thread(s), " << a.size() << " contacts: max |dF| " << max_df << " N");
      CHECK(max_df == 0.0);
      CHECK(a.size() > 2000);
    }
}
