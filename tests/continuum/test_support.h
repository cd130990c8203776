#ifndef granular_tests_continuum_test_support_h
#define granular_tests_continuum_test_support_h

// Shared by the continuum tests: MPI start-up (Catch2 owns main) and the
// channel set-ups the tests reuse.

#include <granular/continuum/box_geometry.h>
#include <granular/continuum/stokes_problem.h>
#include <granular/continuum/stokes_parameters.h>
#include <granular/io/csv.h>
#include <granular/continuum/exact_solutions.h>
#include <granular/rheology/mu_of_i.h>
#include <granular/rheology/viscosity_law.h>

#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace granular::continuum::testing
{
  /// Initialises MPI (and p4est) once per process; finalised at exit.
  void ensure_mpi();

  /// [0, width] × [0, height] in 2D with `nx` × `ny` coarse cells.
  BoxGeometry box_2d(double width, double height, unsigned int nx, unsigned int ny);

  /// Tight tolerances for the checks against exact solutions.
  StokesParameters tight_settings(NonlinearSolver solver = NonlinearSolver::newton);

  /// Errors of a sequence of meshes, each twice as fine as the last.
  struct RefinementStudy
  {
    std::vector<double> l2, max;
  };

  /**
   * Runs solve(N) for each N (cells across the channel or layer), checks
   * that the last continuation stage converged, and collects the errors.
   */
  RefinementStudy refinement_study(const std::vector<unsigned int> &cells,
                                   const std::function<std::pair<ErrorNorms, SolveReport>(unsigned int)> &solve);

  /// Checks log2(e_{k−1}/e_k) of both norms against the expected orders.
  void check_orders(const RefinementStudy &study, double l2_order, double l2_margin,
                    double max_order, double max_margin);

  /// Errors relative to a velocity scale (L2 also divided by sqrt(area)).
  struct ScaledRun
  {
    ErrorNorms  error;
    SolveReport report;
    io::Table   profile{{"unused"}}; ///< filled by run_chute only
  };

  /**
   * Channel of width 2H between no-slip walls y = 0, 2H, periodic in x,
   * driven by a uniform force G per volume along x (ρ = 1, g = G e_x), on
   * 2 × n_cells square cells. `exact(y − H)` is u_x about the centreline;
   * errors are divided by u_max.
   */
  ScaledRun run_force_driven_channel(std::shared_ptr<const rheology::ViscosityLaw> law,
                                     double half_width, double force, unsigned int n_cells,
                                     const StokesParameters                  &settings,
                                     const std::function<double(double)>   &exact, double u_max);

  /// The glass-bead μ(I) chute of the chute tests (default MuOfIParameters):
  /// h = 10 mm (20 grains), φ = 0.6, g = 9.81 m/s².
  constexpr double        chute_depth = 0.01;
  continuum::ChuteGeometry chute_geometry(double angle);
  /// Bercovier–Engelman ε (default 1e-3 1/s), continuation δ 100 1/s →
  /// final_delta (default 0.01 1/s), Newton to 1e-10; 2 × n_cells square
  /// cells; the velocity AMG kept between Newton iterations if reuse_amg.
  std::unique_ptr<StokesProblem<2>> make_chute(MPI_Comm comm, unsigned int n_cells, double angle,
                                               double epsilon = 1e-3, double final_delta = 1e-2,
                                               bool reuse_amg = false);
  /// make_chute(), run, errors against the Bagnold profile relative to u(h),
  /// and an 11-point profile across the layer at x = length/3.
  ScaledRun run_chute(MPI_Comm comm, unsigned int n_cells, double angle = 0.45, // tanθ = 0.483: I = 0.183
                      double epsilon = 1e-3, double final_delta = 1e-2, bool reuse_amg = false);
} // namespace granular::continuum::testing

#endif
