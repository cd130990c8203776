// Coarse meshes read from meshes/ (Gmsh, GridIn) instead of the uniform box:
// the face ids must arrive as the scenes' boundary ids, periodicity must
// pair the graded faces, and a graded chute mesh must spend its cells
// where the Bagnold profile needs them.
#include "test_support.h"

#include <granular/continuum/gmsh_file.h>
#include <granular/continuum/stokes_problem.h>
#include <granular/continuum/viscosity_law_material.h>
#include <granular/core/errors.h>
#include <granular/rheology/newtonian.h>

#include <deal.II/base/mpi.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

using namespace granular;
using namespace granular::continuum;

namespace
{
  std::string mesh(const std::string &name)
  {
    return std::string(GRANULAR_SOURCE_DIR) + "/meshes/" + name;
  }

  BoxGeometry channel_mesh_box()
  {
    BoxGeometry box = testing::box_2d(0.125, 1.0, 1, 1);
    box.mesh_file   = mesh("channel-graded.msh");
    return box;
  }
} // namespace

TEST_CASE("Poiseuille flow on the graded channel mesh is exact with Q2", "[continuum][mesh]")
{
  // u = G/(2η) y (2H − y) is quadratic: Q2 holds it on any affine quad mesh,
  // so anything above the solver tolerance means a wrong id (a wall taken
  // as periodic or free) or periodic faces paired wrongly.
  testing::ensure_mpi();
  const double eta = 1.5, G = 2.0, W = 1.0;
  ViscosityLawMaterial<2>::Parameters p;
  p.bulk_density = 1.0;
  p.gravity[0]   = G;
  auto material  = std::make_shared<ViscosityLawMaterial<2>>(std::make_shared<rheology::Newtonian>(eta), p);
  const auto bcs = parse_boundary_conditions("0: periodic, 1: periodic, 2: no slip, 3: no slip", 2);
  StokesProblem<2> problem(MPI_COMM_WORLD, channel_mesh_box(), bcs, material, testing::tight_settings());
  problem.run();
  const double     u_max = G * W * W / (8 * eta);
  const ErrorNorms err   = problem.velocity_error([&](const dealii::Point<2> &x) {
    return dealii::Tensor<1, 2>({G / (2 * eta) * x[1] * (W - x[1]), 0.0});
  });
  CHECK(err.max < 1e-8 * u_max);
  // The recipe (scripts/make-meshes.py): 8 cells per half width W/2 whose
  // widths grow by 1.2, so the wall cell is (W/2)(r − 1)/(r⁸ − 1) = 0.0303 m,
  // half the uniform W/16. The mesh file stores 17 digits.
  const double r = 1.2;
  CHECK(problem.min_cell_size() == Approx(0.5 * W * (r - 1) / (std::pow(r, 8) - 1)).epsilon(1e-12));
}

TEST_CASE("A mesh that does not match its box is refused", "[continuum][mesh]")
{
  testing::ensure_mpi();
  const auto bcs = parse_boundary_conditions("0: periodic, 1: periodic, 2: no slip, 3: no slip", 2);
  ViscosityLawMaterial<2>::Parameters p;
  auto material = std::make_shared<ViscosityLawMaterial<2>>(std::make_shared<rheology::Newtonian>(1.0), p);

  BoxGeometry wrong_box = channel_mesh_box();
  wrong_box.upper[1]    = 2.0;
  StokesProblem<2> wrong(MPI_COMM_WORLD, wrong_box, bcs, material, testing::tight_settings());
  CHECK_THROWS_WITH(wrong.setup_system(), Catch::Contains("spans [0.000000, 1.000000] along axis 1"));

  BoxGeometry missing = channel_mesh_box();
  missing.mesh_file   = mesh("no-such-mesh.msh");
  StokesProblem<2> absent(MPI_COMM_WORLD, missing, bcs, material, testing::tight_settings());
  CHECK_THROWS_AS(absent.setup_system(), InputError);
}

namespace
{
  // A Gmsh 2.2 file with the given nodes ("id x y z" lines) and elements.
  std::string write_mesh(const std::string &name, const std::vector<std::string> &nodes,
                         const std::vector<std::string> &elements)
  {
    // One file per rank: under mpirun every rank runs this test.
    const auto path = std::filesystem::temp_directory_path() /
                      ("granular-test-" + name + "-rank" +
                       std::to_string(dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD)) + ".msh");
    std::ofstream out(path);
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << nodes.size() << "\n";
    for (const auto &n : nodes)
      out << n << "\n";
    out << "$EndNodes\n$Elements\n" << elements.size() << "\n";
    for (const auto &e : elements)
      out << e << "\n";
    out << "$EndElements\n";
    return path.string();
  }

  std::string check_message(const std::string &file, unsigned int dim)
  {
    try
      {
        check_gmsh_file(file, dim);
        return "accepted";
      }
    catch (const InputError &e)
      {
        return e.what();
      }
  }
} // namespace

TEST_CASE("check_gmsh_file refuses what read_msh would crash, hang or tangle on", "[continuum][mesh]")
{
  testing::ensure_mpi();
  // Two unit squares side by side: nodes 1-3 at y = 0, 4-6 at y = 1.
  const std::vector<std::string> square{"1 0 0 0", "2 1 0 0", "3 2 0 0", "4 0 1 0", "5 1 1 0", "6 2 1 0"};
  CHECK(check_message(write_mesh("two-quads", square, {"1 3 2 0 1 1 2 5 4", "2 3 2 0 1 2 3 6 5"}), 2) ==
        "accepted");
  // Clockwise cells are as good, as long as all cells agree.
  CHECK(check_message(write_mesh("clockwise", square, {"1 3 2 0 1 1 4 5 2", "2 3 2 0 1 2 5 6 3"}), 2) ==
        "accepted");
  CHECK_THAT(check_message(write_mesh("mixed", square, {"1 3 2 0 1 1 2 5 4", "2 3 2 0 1 2 5 6 3"}), 2),
             Catch::Contains("cell 1 is tangled at its corner node 1") ||
               Catch::Contains("cell 2 is tangled at its corner node 2"));
  // A bow tie (nodes 5 and 4 swapped): two corners of each sign.
  CHECK_THAT(check_message(write_mesh("bow-tie", square, {"1 3 2 0 1 1 2 4 5"}), 2),
             Catch::Contains("line 15: cell 1 is tangled"));
  // Node 5 pulled below the base line: cell 1 turns inside out at node 2.
  auto dented = square;
  dented[4]   = "5 1 -0.5 0";
  CHECK_THAT(check_message(write_mesh("dented", dented, {"1 3 2 0 1 1 2 5 4", "2 3 2 0 1 2 3 6 5"}), 2),
             Catch::Contains("line 15: cell 1 is tangled at its corner node 2"));
  CHECK_THAT(check_message(write_mesh("triangle", square, {"1 2 2 0 1 1 2 5"}), 2),
             Catch::Contains("line 15: element 1 is of Gmsh type 2 (triangle)"));
  CHECK_THAT(check_message(write_mesh("negative-tags", square, {"1 3 -1 0 1 1 2 5 4"}), 2),
             Catch::Contains("element 1 has -1 tags"));
  CHECK_THAT(check_message(write_mesh("unknown-node", square, {"1 3 2 0 1 1 2 5 9"}), 2),
             Catch::Contains("uses node 9, which $Nodes does not declare"));
  CHECK_THAT(check_message(write_mesh("nan-node", {"1 0 0 0", "2 1 nan 0"}, {"1 1 2 0 1 1 2"}), 2),
             Catch::Contains("line 7: a node line must be"));
  CHECK_THAT(check_message(write_mesh("no-cells", square, {"1 1 2 0 1 1 2"}), 2),
             Catch::Contains("no quadrilateral cells"));
  // The unit cube as a hexahedron (Gmsh order) in 3D; a quad mesh is no 3D mesh.
  const std::vector<std::string> cube{"1 0 0 0", "2 1 0 0", "3 1 1 0", "4 0 1 0",
                                      "5 0 0 1", "6 1 0 1", "7 1 1 1", "8 0 1 1"};
  CHECK(check_message(write_mesh("cube", cube, {"1 5 2 0 1 1 2 3 4 5 6 7 8"}), 3) == "accepted");
  CHECK_THAT(check_message(write_mesh("cube-twisted", cube, {"1 5 2 0 1 1 2 3 4 5 6 8 7"}), 3),
             Catch::Contains("is tangled"));
  CHECK_THAT(check_message(write_mesh("hex-in-2d", cube, {"1 5 2 0 1 1 2 3 4 5 6 7 8"}), 2),
             Catch::Contains("of Gmsh type 5"));
  CHECK_THAT(check_message(write_mesh("quads-in-3d", square, {"1 3 2 0 1 1 2 5 4"}), 3),
             Catch::Contains("no hexahedron cells"));
}
