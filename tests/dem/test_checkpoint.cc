// Checkpoint/restart (checkpoint.h): N steps uninterrupted equal N/2 steps,
// save, load into a fresh system, N/2 steps, bit for bit; with walls (one
// vibrated), a moving glued group, friction (spring histories in use),
// gravity, and with Lees–Edwards shear. Truncated, corrupt or incompatible
// files are InputErrors naming the file.
#include "dem_gas.h"

#include <granular/core/errors.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>

using namespace granular::dem;
using namespace granular::dem::testing;
namespace fs = std::filesystem;

namespace
{
  fs::path scratch(const std::string &name)
  {
    const fs::path dir = fs::temp_directory_path() / "granular_test_checkpoint";
    fs::create_directories(dir);
    return dir / name;
  }

  /// A frictional bed: 6 x 6 glued spheres moving at 5 cm/s along x on a
  /// fixed floor, 180 spheres thrown down onto them (0.5 m/s) under gravity, a vibrated
  /// lid; Hertz–Mindlin–Coulomb (the tangential springs carry history).
  DemSystem bed(bool with_particles)
  {
    Domain d;
    d.hi       = Vector3(0.04, 0.04, 0.08);
    d.periodic = {{true, true, false}};
    DemSystemOptions set;
    set.threads = 2;
    DemSystem sys(d, {Material{}}, SpringCoefficients{}, {}, set);
    if (!with_particles)
      return sys;
    PlaneWall floor;
    sys.add_wall(floor);
    PlaneWall lid;
    lid.point     = Vector3(0, 0, 0.07);
    lid.normal    = -Vector3::UnitZ();
    lid.motion    = PlaneWall::Motion::vibrated;
    lid.amplitude = 1e-3;
    lid.frequency = 50;
    sys.add_wall(lid);
    const double             a = 0.04 / 6;
    std::vector<std::size_t> members;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        members.push_back(sys.add_fixed_particle(0, 2.5e-3, Vector3(a * (i + 0.5), a * (j + 0.5), 2.6e-3)));
    sys.set_group_velocity(sys.add_glued_group(members), Vector3(0.05, 0, 0));
    std::mt19937                           rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 5; ++k)
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          sys.add_particle(0, 2.5e-3 * (1 + 0.1 * u(rng)),
                           Vector3(a * (i + 0.5 + 0.3 * (k % 2)), a * (j + 0.5), 8.5e-3 + k * a),
                           0.3 * Vector3(u(rng), u(rng), u(rng)) - Vector3(0, 0, 0.5),
                           100 * Vector3(u(rng), u(rng), u(rng)));
    return sys;
  }

  /// Largest difference of x, v, ω between two systems (0 when identical).
  double state_difference(const DemSystem &a, const DemSystem &b)
  {
    REQUIRE(a.particles().size() == b.particles().size());
    double d = 0;
    for (std::size_t i = 0; i < a.particles().size(); ++i)
      d = std::max({d, (a.particles().x[i] - b.particles().x[i]).cwiseAbs().maxCoeff(),
                    (a.particles().v[i] - b.particles().v[i]).cwiseAbs().maxCoeff(),
                    (a.particles().omega[i] - b.particles().omega[i]).cwiseAbs().maxCoeff()});
    return d;
  }

  std::size_t sticking_springs(const DemSystem &sys)
  {
    // Frictional contacts whose force has a tangential part: their history is in use.
    std::size_t n = 0;
    for (const auto &c : sys.contacts())
      if ((c.force - c.force.dot(c.branch.normalized()) * c.branch.normalized()).norm() >
          1e-6 * c.force.norm())
        ++n;
    return n;
  }
} // namespace

TEST_CASE("A restarted run continues bit for bit", "[dem][checkpoint]")
{
  const std::size_t n = 12000;
  DemSystem         whole = bed(true);
  whole.run(n);

  DemSystem first = bed(true);
  first.run(n / 2);
  const std::size_t springs = sticking_springs(first);
  const fs::path    file    = scratch("bed.ckp");
  first.save_checkpoint(file, {{"servo velocity", {0.125}}, {"sweep", {2, 0.5}}});
  // Written atomically: no temporary file is left next to it.
  std::size_t files = 0;
  for (const auto &entry : fs::directory_iterator(file.parent_path()))
    files += entry.path().filename().string().rfind("bed.ckp", 0) == 0;
  CHECK(files == 1);

  DemSystem        resumed = bed(false); // fresh: no particles, walls or groups yet
  const auto       extras  = resumed.load_checkpoint(file);
  CHECK(extras.at("servo velocity") == std::vector<double>{0.125});
  CHECK(extras.at("sweep") == std::vector<double>{2, 0.5});
  CHECK(resumed.time() == first.time());
  CHECK(resumed.step_count() == n / 2);
  CHECK(resumed.walls().size() == 2);
  CHECK(resumed.group_velocity(0) == Vector3(0.05, 0, 0));
  CHECK(state_difference(resumed, first) == 0.0);
  CHECK(resumed.energy().total() == first.energy().total()); // the last pair forces came along
  resumed.run(n / 2);

  INFO(springs << " frictional contacts at the checkpoint, " << whole.contacts().size()
               << " contacts at the end");
  CHECK(springs > 20); // the tangential histories matter
  CHECK(state_difference(resumed, whole) == 0.0);
  CHECK(resumed.time() == whole.time());
  CHECK(resumed.n_neighbor_builds() == whole.n_neighbor_builds());
  CHECK(resumed.group_force(0) == whole.group_force(0));
}

TEST_CASE("A restarted Lees-Edwards run continues bit for bit", "[dem][checkpoint][lees-edwards]")
{
  auto make = [] {
    DemSystemOptions set;
    set.gravity      = Vector3::Zero();
    set.lees_edwards = true;
    set.shear_rate   = 100.0;
    DemSystem sys(periodic_box(0.036, true), {Material{}}, SpringCoefficients{}, {}, set);
    fill_gas(sys, 6, 0.006, 0.5);
    return sys;
  };
  DemSystem whole = make(), first = make();
  whole.run(2000);
  first.run(1000);
  const fs::path file = scratch("sheared.ckp");
  first.save_checkpoint(file);
  DemSystem resumed = make();
  resumed.load_checkpoint(file);
  CHECK(resumed.domain().shear.offset == first.domain().shear.offset);
  resumed.run(1000);
  CHECK(resumed.domain().shear.offset == whole.domain().shear.offset);
  CHECK(resumed.domain().shear.offset > 0.0);
  CHECK(state_difference(resumed, whole) == 0.0);
}

TEST_CASE("Truncated, corrupt or incompatible checkpoints are InputErrors naming the file", "[dem][checkpoint]")
{
  DemSystem sys = bed(true);
  sys.run(10);
  const fs::path good = scratch("good.ckp");
  sys.save_checkpoint(good);
  std::ifstream     in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto write = [&](const std::string &name, const std::string &content) {
    const fs::path f = scratch(name);
    std::ofstream(f, std::ios::binary) << content;
    return f;
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  std::string foreign = bytes;
  foreign[0]          = 'X';
  std::string newer   = bytes;
  newer[8]            = 7; // version
  const fs::path bad[] = {write("truncated.ckp", bytes.substr(0, bytes.size() / 2)),
                          write("header_only.ckp", bytes.substr(0, 20)),
                          write("flipped.ckp", flipped), write("foreign.ckp", foreign),
                          write("newer.ckp", newer), scratch("missing.ckp")};
  fs::remove(scratch("missing.ckp"));
  DemSystem target = bed(false);
  for (const auto &f : bad)
    {
      INFO(f);
      try
        {
          target.load_checkpoint(f);
          FAIL("no error");
        }
      catch (const granular::InputError &e)
        {
          INFO(e.what());
          CHECK(std::string(e.what()).find(f.string()) != std::string::npos);
        }
      CHECK(target.particles().size() == 0); // a failed load leaves the system alone
      CHECK(target.time() == 0.0);
    }
  // A system with another contact law or body shape cannot take it.
  DemSystem other(sys.domain(), {Material{}}, SpringCoefficients{}, lsd(), DemSystemOptions{});
  CHECK_THROWS_AS(other.load_checkpoint(good), granular::InputError);
  DemSystem two_species(sys.domain(), {Material{}, Material{}}, SpringCoefficients{}, {}, DemSystemOptions{});
  CHECK_THROWS_AS(two_species.load_checkpoint(good), granular::InputError);
}
