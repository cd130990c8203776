// The dim = 3 instantiation on the μ(I) chute: x along the slope and y
// across it, both periodic, z normal to the bed (no-slip base id 4,
// traction-free surface id 5), gravity g (sinθ, 0, −cosθ). The exact state
// is the same 1D Bagnold profile as in 2D, so the 3D solution must match
// it within the 2D run's error on the same cells across the depth.
#include "test_support.h"

#include <granular/continuum/stokes_problem.h>
#include <granular/continuum/viscosity_law_material.h>
#include <granular/continuum/exact_solutions.h>
#include <granular/rheology/mu_of_i.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular;
using namespace granular::continuum;

TEST_CASE("3D mu(I) chute flow matches the Bagnold profile", "[continuum][chute][3d]")
{
  testing::ensure_mpi();
  const unsigned int              n = 8; // cells over h; 2 × 2 × 8 cells
  const double                    angle = 0.45, h = testing::chute_depth, L = 2 * h / n;
  const rheology::MuOfIParameters law;
  const continuum::ChuteGeometry   geo = testing::chute_geometry(angle);
  const continuum::BagnoldProfile  exact(law, geo);

  rheology::Regularization reg; // as testing::make_chute
  reg.type    = rheology::RegularizationType::bercovier_engelman;
  reg.epsilon = 1e-3;
  ViscosityLawMaterial<3>::Parameters p;
  p.bulk_density     = geo.solid_fraction * law.grain_density;
  p.gravity[0]       = geo.gravity * std::sin(angle);
  p.gravity[2]       = -geo.gravity * std::cos(angle);
  p.grain_diameter   = law.grain_diameter;
  p.particle_density = law.grain_density;
  auto material = std::make_shared<ViscosityLawMaterial<3>>(std::make_shared<rheology::MuOfI>(law, reg), p);

  BoxGeometry box;
  box.lower       = {0, 0, 0};
  box.upper       = {L, L, h};
  box.repetitions = {2, 2, n};
  const auto bcs  = parse_boundary_conditions(
    "0: periodic, 1: periodic, 2: periodic, 3: periodic, 4: no slip, 5: traction free", 3);
  StokesParameters s                    = testing::tight_settings();
  s.nonlinear_tolerance               = 1e-10;
  s.initial_regularization_shear_rate = 100;
  s.final_regularization_shear_rate   = 1e-2;
  s.max_nonlinear_iterations          = 40;
  StokesProblem<3>  problem(MPI_COMM_WORLD, box, bcs, material, s);
  const SolveReport report = problem.run();
  const double      u_s    = exact.surface_velocity();
  ErrorNorms        e      = problem.velocity_error(
    [&](const dealii::Point<3> &x) { return dealii::Tensor<1, 3>({exact.velocity(x[2]), 0.0, 0.0}); });
  e.l2 /= std::sqrt(L * L * h) * u_s;
  e.max /= u_s;

  const testing::ScaledRun flat = testing::run_chute(MPI_COMM_WORLD, n, angle);
  INFO("3D: max " << e.max << ", L2 " << e.l2 << " (2D: " << flat.error.max << ", " << flat.error.l2
                  << "), Newton " << report.nonlinear_iterations << ", FGMRES " << report.linear_iterations
                  << ", DoFs " << report.n_dofs << ", wall " << report.wall_time);
  CHECK(report.stages.back().converged);
  // The flow is uniform in x and y: the 3D discrete solution is the 2D one
  // (Q2 tensor product), up to solver tolerance. Measured: max 6.507e-4,
  // L2 9.705e-5 of u(h) in both (1356 DoFs, 13 Newton, 30 FGMRES, 1.8 s).
  CHECK(e.max == Approx(flat.error.max).epsilon(1e-4));
  CHECK(e.l2 == Approx(flat.error.l2).epsilon(1e-4));
  CHECK(e.max < 1e-3);
}
