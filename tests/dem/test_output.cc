// Snapshot, dump, time-series and data-file round trips.
#include "dem_test_setup.h"

#include <granular/core/errors.h>
#include <granular/dem/lammps_data.h>
#include <granular/dem/snapshot_writers.h>
#include <granular/dem/time_series.h>
#include <granular/io/pvd.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace granular::dem;
using namespace granular::dem::testing;
namespace fs = std::filesystem;

namespace
{
  fs::path scratch(const std::string &name)
  {
    const fs::path dir = fs::temp_directory_path() / ("granular_dem_test_" + name);
    fs::create_directories(dir);
    return dir;
  }

  std::string slurp(const fs::path &f)
  {
    std::ifstream     in(f);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  /// Two touching spheres resting on a wall, after a few steps.
  DemSystem touching_pair()
  {
    Domain d = open_box(0.1);
    d.periodic = {{true, true, false}};
    DemSystem sys(d, {Material{}, Material{}}, SpringCoefficients{}, {}, DemSystemOptions{});
    PlaneWall floor;
    floor.point = Vector3(0, 0, -0.01);
    sys.add_wall(floor);
    sys.add_particle(0, 2.5e-3, Vector3(0, 0, -0.0075), Vector3::Zero(), Vector3::Zero(), 3);
    sys.add_particle(1, 2.5e-3, Vector3(0.00499, 0, -0.0075), Vector3::Zero(), Vector3::Zero(), 8);
    sys.run(10);
    return sys;
  }
} // namespace

TEST_CASE("LIGGGHTS atom and contact dumps round-trip the state", "[dem][output]")
{
  const DemSystem sys = touching_pair();
  const fs::path  dir = scratch("dump");
  write_liggghts_atom_dump(dir / "atoms.dump", 10, sys);
  std::istringstream in(slurp(dir / "atoms.dump"));
  std::string        line;
  std::getline(in, line);
  CHECK(line == "ITEM: TIMESTEP");
  std::getline(in, line);
  CHECK(line == "10");
  std::getline(in, line);
  CHECK(line == "ITEM: NUMBER OF ATOMS");
  std::getline(in, line);
  CHECK(line == "2");
  std::getline(in, line);
  CHECK(line == "ITEM: BOX BOUNDS pp pp ff");
  for (int k = 0; k < 3; ++k)
    std::getline(in, line);
  std::getline(in, line);
  CHECK(line == "ITEM: ATOMS id type x y z vx vy vz radius mass");
  for (std::size_t i = 0; i < 2; ++i)
    {
      std::int64_t id;
      int          type;
      Vector3      x, v;
      double       r, m;
      in >> id >> type >> x.x() >> x.y() >> x.z() >> v.x() >> v.y() >> v.z() >> r >> m;
      CHECK(id == sys.particles().id[i]);
      CHECK(type == sys.particles().species[i] + 1);
      CHECK((x - sys.particles().x[i]).norm() == 0.0); // 17 digits: exact
      CHECK((v - sys.particles().v[i]).norm() == 0.0);
      CHECK(m == sys.particles().mass[i]);
    }

  write_liggghts_contact_dump(dir / "contacts.dump", 10, sys);
  const std::string text = slurp(dir / "contacts.dump");
  CHECK(text.find("ITEM: NUMBER OF ENTRIES\n1\n") != std::string::npos);
  const std::size_t at = text.find("ITEM: ENTRIES id1 id2 fx fy fz cx cy cz\n");
  REQUIRE(at != std::string::npos);
  std::istringstream entries(text.substr(at + 40));
  std::int64_t       id1, id2;
  Vector3            f, c;
  entries >> id1 >> id2 >> f.x() >> f.y() >> f.z() >> c.x() >> c.y() >> c.z();
  CHECK(id1 == 3);
  CHECK(id2 == 8);
  CHECK(f.x() < 0.0); // repulsive: particle 3 sits at smaller x
  // Equal radii: the middle of the overlap is the midpoint of the centres.
  const Vector3 mid = 0.5 * (sys.particles().x[0] + sys.particles().x[1]);
  CHECK((c - mid).norm() < 1e-15);
  write_liggghts_contact_dump(dir / "all.dump", 10, sys, true);
  CHECK(slurp(dir / "all.dump").find("ITEM: NUMBER OF ENTRIES\n3\n") != std::string::npos);
}

TEST_CASE("VTU snapshots and the PVD collection name every particle and file", "[dem][output]")
{
  const DemSystem sys = touching_pair();
  const fs::path  dir = scratch("vtu");
  write_vtu(dir / "p_0.vtu", sys.particles());
  granular::io::PvdCollection pvd(dir / "p.pvd");
  pvd.add(0.0, "p_0.vtu");
  pvd.add(1e-3, "p_1.vtu");
  const std::string vtu = slurp(dir / "p_0.vtu");
  CHECK(vtu.find("NumberOfPoints=\"2\"") != std::string::npos);
  for (const char *name : {"\"radius\"", "\"velocity\"", "\"angular_velocity\"", "\"species\"", "\"id\""})
    CHECK(vtu.find(name) != std::string::npos);
  CHECK(vtu.find("</VTKFile>") != std::string::npos);
  const std::string collection = slurp(dir / "p.pvd");
  CHECK(collection.find("file=\"p_0.vtu\"") != std::string::npos);
  CHECK(collection.find("file=\"p_1.vtu\"") != std::string::npos);
}

TEST_CASE("Energy/stress CSV: parts add up and the wall carries the weight", "[dem][output]")
{
  DemSystem  sys = touching_pair();
  TimeSeries series;
  sys.run(20000); // let the pair settle on the floor (e = 0.88, t_c ~ 0.2 ms)
  series.record(sys);
  const fs::path dir = scratch("csv");
  series.write_csv(dir / "energy.csv");
  const auto t = granular::io::Table::read_csv(dir / "energy.csv");
  REQUIRE(t.n_rows() == 1);
  const double parts = t.column("kinetic_J")[0] + t.column("rotational_J")[0] +
                       t.column("elastic_J")[0] + t.column("gravitational_J")[0];
  CHECK(t.column("total_J")[0] == Approx(parts).epsilon(1e-12));
  // At rest the floor pushes with the total weight W; its virial term
  // W (r - δ/2) / V is s_zz within the overlap (δ/r < 1e-3).
  const double W = 9.81 * (sys.particles().mass[0] + sys.particles().mass[1]);
  CHECK(t.column("s_zz_Pa")[0] == Approx(W * 2.5e-3 / sys.domain().volume()).epsilon(2e-3));
}

TEST_CASE("LAMMPS data files are read, and a bad line is named", "[dem][output]")
{
  const fs::path dir = scratch("data");
  {
    std::ofstream f(dir / "two.data");
    f << "comment line\n\n2 atoms\n1 atom types\n\n0 0.1 xlo xhi\n0 0.1 ylo yhi\n0 0.3 zlo zhi\n\n"
         "Atoms # granular\n\n5 1 0.005 2500 0.01 0.02 0.003 0 0 0\n9 1 0.004 2500 0.05 0.02 0.003\n\n"
         "Velocities\n\n9 0.1 0.2 0.3 1 2 3\n5 0 0 0 0 0 0\n";
  }
  const LammpsData d = read_lammps_data(dir / "two.data");
  REQUIRE(d.atoms.size() == 2);
  CHECK(d.hi.z() == 0.3);
  CHECK(d.atoms[1].id == 9);
  CHECK(d.atoms[1].diameter == 0.004);
  CHECK(d.atoms[1].omega.z() == 3.0);
  Domain box;
  box.lo = d.lo;
  box.hi = d.hi;
  DemSystem sys(box, {Material{}}, SpringCoefficients{}, {}, DemSystemOptions{});
  add_particles(sys, d);
  CHECK(sys.particles().radius[1] == 0.002);
  CHECK(sys.particles().v[1].y() == 0.2);
  {
    std::ofstream f(dir / "bad.data");
    f << "comment\n\n1 atoms\n\nAtoms\n\n1 1 0.005 oops 0 0 0\n";
  }
  // Round trip through our own writer: the same state, bit for bit.
  write_lammps_data(dir / "again.data", sys);
  const LammpsData again = read_lammps_data(dir / "again.data");
  REQUIRE(again.atoms.size() == 2);
  for (std::size_t i = 0; i < 2; ++i)
    {
      CHECK(again.atoms[i].id == d.atoms[i].id);
      CHECK(again.atoms[i].diameter == d.atoms[i].diameter);
      CHECK(again.atoms[i].x == sys.particles().x[i]);
      CHECK(again.atoms[i].v == d.atoms[i].v);
      CHECK(again.atoms[i].omega == d.atoms[i].omega);
    }
  CHECK_THROWS_WITH(read_lammps_data(dir / "bad.data"),
                    Catch::Matchers::Contains("line 7") && Catch::Matchers::Contains("id type diameter"));
}
