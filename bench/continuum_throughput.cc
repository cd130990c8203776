// Benchmark of the continuum μ(I) Stokes solver: throughput, parallel efficiency, time to solution (docs/bench/continuum.md).
//
//   bench_continuum_throughput [--mode all|throughput|parallel|chute]
//                              [--min-dofs N] [--max-dofs N] [--cells-2d N] [--cells-3d N]
//
// 1. throughput: one Newton step (Jacobian assembly + linear solve) of the
//    glass-bead μ(I) chute on 2D (n × n cells, n = 32 … 1024) and 3D
//    (n × n × n, n = 8 … 64) meshes with estimated DoFs in [--min-dofs,
//    --max-dofs] (default 0, 2e5; 6e5 reaches 5.9e5 in 2D and 3.7e5 in 3D,
//    1.4e6 adds the 2D 384² mesh of 1.3e6 DoFs), in DoFs per second per
//    core, with the assembly and solve times and the FGMRES iterations.
// 2. parallel: the same step on one fixed 2D and one fixed 3D mesh
//    (--cells-2d, --cells-3d), best of 2; run it with mpirun -np 1 and -np 2
//    (bench/continuum_parallel.sh does, and prints t1/(2 t2)).
// 3. chute: the default chute_flow set-up (params/chute-flow.prm: h = 10 mm,
//    θ = 25.8°, glass-bead μ(I), Bercovier–Engelman ε = 1e-3, continuation
//    δ = 100 → 0.01 1/s, Newton to 1e-10) on meshes of 2, 3, 4, 6, 8, ...
//    cells over h until the max velocity error is below 1e-3 u(h); prints
//    the resolution, the error and the wall time.
//
// Public API only. Timing of the phases inside solve(): the material model
// is wrapped (TimedMaterial) and records, per assembly pass, the times of
// its first and last evaluate() call (a pass starts when the first cell of
// the loop comes round again). solve() with one continuation stage and
// Maximum nonlinear iterations = 1 runs the passes
//   A0 residual, A1 reference matrix, [reference solve], A2 residual,
//   A3 Newton matrix + residual, [Newton linear solve], A4.. line search,
//   A_last Newton matrix + residual,
// and then throws NumericalFailure (not converged after one step), which is
// expected and caught. "assembly" = the A3 cell loop (material evaluation,
// local matrices, distribute_local_to_global); "solve" = from the end of A3
// to the start of A4: matrix compress, AMG set-up, FGMRES, the update.
#include <granular/continuum/boundary_conditions.h>
#include <granular/continuum/box_geometry.h>
#include <granular/continuum/chute_problem.h>
#include <granular/continuum/stokes_problem.h>
#include <granular/continuum/stokes_parameters.h>
#include <granular/continuum/viscosity_law_material.h>
#include <granular/core/errors.h>
#include <granular/continuum/exact_solutions.h>
#include <granular/rheology/rheology_factory.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

using namespace granular;
using namespace granular::continuum;

namespace
{
  double now()
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }

  // ---- timing wrapper ------------------------------------------------------
  struct Pass
  {
    double       first = 0, last = 0;
    unsigned int calls = 0;
  };

  template <int dim>
  class TimedMaterial : public MaterialModel<dim>
  {
  public:
    explicit TimedMaterial(std::shared_ptr<const MaterialModel<dim>> m) : inner(std::move(m)) {}
    void evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const override
    {
      const double t = now();
      if (in.size() > 0)
        {
          if (!have_first)
            {
              first_point = in.position[0];
              have_first  = true;
            }
          if (passes.empty() || (in.position[0] - first_point).norm_square() == 0.0)
            passes.push_back({t, t, 0});
        }
      inner->evaluate(in, out);
      if (!passes.empty())
        {
          passes.back().last = now();
          ++passes.back().calls;
        }
    }
    void reset() const
    {
      passes.clear();
      have_first = false;
    }
    mutable std::vector<Pass> passes;

  private:
    std::shared_ptr<const MaterialModel<dim>> inner;
    mutable bool                              have_first = false;
    mutable dealii::Point<dim>                first_point;
  };

  // ---- the default chute set-up (params/chute-flow.prm) ----------------------
  struct Defaults
  {
    std::shared_ptr<const rheology::ViscosityLaw> law;
    rheology::MuOfIParameters                     mu;
    StokesParameters                                settings;
    double                                        solid_fraction = 0.6;
    double                                        angle          = 25.8 * M_PI / 180;
    double                                        depth          = 0.01;
  };

  Defaults chute_defaults()
  {
    dealii::ParameterHandler prm;
    StokesParameters::declare_parameters(prm);
    rheology::declare_rheology_parameters(prm);
    prm.parse_input_from_string("subsection Stokes solver\n"
                                "  set Nonlinear solver                  = newton\n"
                                "  set Nonlinear tolerance               = 1e-10\n"
                                "  set Linear tolerance                  = 1e-8\n"
                                "  set Initial regularization shear rate = 100\n"
                                "  set Final regularization shear rate   = 0.01\n"
                                "  set Regularization reduction factor   = 0.1\n"
                                "end\n"
                                "subsection Rheology\n"
                                "  set Law                       = mu(I)\n"
                                "  set Regularization            = bercovier-engelman\n"
                                "  set Regularization shear rate = 0.001\n"
                                "end\n");
    Defaults d;
    d.settings.parse_parameters(prm);
    d.law = rheology::create_viscosity_law(prm);
    d.mu  = rheology::parse_mu_of_i_parameters(prm);
    return d;
  }

  ChuteSetup chute_setup(const Defaults &d, unsigned int across, unsigned int along)
  {
    ChuteSetup s;
    s.depth              = d.depth;
    s.angle              = d.angle;
    s.particle_density   = d.mu.grain_density;
    s.grain_diameter     = d.mu.grain_diameter;
    s.bulk_density       = d.solid_fraction * d.mu.grain_density;
    s.cells_across_depth = across;
    s.cells_along_slope  = along;
    s.minimum_pressure   = 1e-6;
    return s;
  }

  /// One Newton step: one stage at δ = 100 1/s (the first stage of the
  /// default continuation), stopped after one iteration.
  StokesParameters one_step_settings(const Defaults &d)
  {
    StokesParameters s                     = d.settings;
    s.initial_regularization_shear_rate = 100.0;
    s.final_regularization_shear_rate   = 100.0;
    s.max_nonlinear_iterations          = 1;
    s.nonlinear_tolerance               = 1e-8;
    s.linear_tolerance                  = 1e-8;
    return s;
  }

  template <int dim>
  std::unique_ptr<StokesProblem<dim>> make_problem(MPI_Comm comm, const Defaults &d, unsigned int n,
                                                   std::shared_ptr<TimedMaterial<dim>> &timed);

  // 2D: the chute of make_chute_problem, with n × n square cells
  // (the box is as long as deep), material wrapped.
  template <>
  std::unique_ptr<StokesProblem<2>> make_problem<2>(MPI_Comm comm, const Defaults &d, unsigned int n,
                                                    std::shared_ptr<TimedMaterial<2>> &timed)
  {
    const ChuteSetup               cs = chute_setup(d, n, n);
    timed = std::make_shared<TimedMaterial<2>>(
      std::make_shared<ViscosityLawMaterial<2>>(d.law, chute_material_parameters<2>(cs)));
    BoxGeometry box;
    box.lower       = {0.0, 0.0};
    box.upper       = {cs.length(), cs.depth};
    box.repetitions = {n, n};
    const auto bcs  = parse_boundary_conditions("0: periodic, 1: periodic, 2: no slip, 3: traction free", 2);
    return std::make_unique<StokesProblem<2>>(comm, box, bcs, timed, one_step_settings(d));
  }

  // 3D: the same chute, x along the slope (periodic), y across (periodic
  // too), z normal to the bed (no-slip base id 4, free surface id 5).
  template <>
  std::unique_ptr<StokesProblem<3>> make_problem<3>(MPI_Comm comm, const Defaults &d, unsigned int n,
                                                    std::shared_ptr<TimedMaterial<3>> &timed)
  {
    const ChuteSetup               cs = chute_setup(d, n, n);
    timed = std::make_shared<TimedMaterial<3>>(
      std::make_shared<ViscosityLawMaterial<3>>(d.law, chute_material_parameters<3>(cs)));
    BoxGeometry box;
    box.lower       = {0.0, 0.0, 0.0};
    box.upper       = {cs.depth, cs.depth, cs.depth};
    box.repetitions = {n, n, n};
    const auto bcs  = parse_boundary_conditions(
      "0: periodic, 1: periodic, 2: periodic, 3: periodic, 4: no slip, 5: traction free", 3);
    return std::make_unique<StokesProblem<3>>(comm, box, bcs, timed, one_step_settings(d));
  }

  struct StepResult
  {
    unsigned long n_dofs = 0;
    double        setup = 0, assembly = 0, solve = 0, step = 0;
    unsigned int  linear_iterations = 0, passes = 0, fallbacks = 0;
  };

  double max_over_ranks(MPI_Comm comm, double x)
  {
    return dealii::Utilities::MPI::max(x, comm);
  }

  template <int dim>
  StepResult newton_step(MPI_Comm comm, const Defaults &d, unsigned int n)
  {
    std::shared_ptr<TimedMaterial<dim>> timed;
    StepResult                          r;
    MPI_Barrier(comm);
    const double t0      = now();
    auto         problem = make_problem<dim>(comm, d, n, timed);
    problem->setup_system();
    r.setup  = max_over_ranks(comm, now() - t0);
    r.n_dofs = problem->n_dofs();
    timed->reset();
    MPI_Barrier(comm);
    try
      {
        problem->solve();
      }
    catch (const NumericalFailure &)
      {
        // expected: one iteration does not reach the tolerance
      }
    const SolveReport &rep = problem->report();
    if (!rep.stages.empty())
      {
        r.linear_iterations = rep.stages.back().linear_iterations;
        r.fallbacks         = rep.stages.back().picard_fallbacks;
      }
    const auto &P = timed->passes;
    r.passes      = P.size();
    double assembly = 0, solve = 0;
    if (P.size() >= 5)
      {
        assembly = P[3].last - P[3].first;
        solve    = P[4].first - P[3].last;
      }
    r.assembly = max_over_ranks(comm, assembly);
    r.solve    = max_over_ranks(comm, solve);
    r.step     = r.assembly + r.solve;
    r.passes   = dealii::Utilities::MPI::min(r.passes, comm);
    return r;
  }

  // Q2/Q1 on n^dim cells, periodic along the bed: 2D 2(2n)(2n+1) + n(n+1),
  // 3D 3(2n)²(2n+1) + n²(n+1).
  double estimate_dofs(int dim, unsigned int n)
  {
    const double m = n;
    return dim == 2 ? 2 * (2 * m) * (2 * m + 1) + m * (m + 1) :
                      3 * (2 * m) * (2 * m) * (2 * m + 1) + m * m * (m + 1);
  }

  template <int dim>
  void print_step(int n_ranks, unsigned int n, const StepResult &r, const char *tag)
  {
    const double rate = r.step > 0 ? r.n_dofs / (r.step * n_ranks) : 0.0;
    std::printf("%s dim=%d ranks=%d cells=%u^%d dofs=%lu setup_s=%.3f assembly_s=%.3f solve_s=%.3f "
                "step_s=%.3f linear_its=%u dofs_per_s_per_core=%.4g passes=%u fallbacks=%u\n",
                tag, dim, n_ranks, n, dim, r.n_dofs, r.setup, r.assembly, r.solve, r.step,
                r.linear_iterations, rate, r.passes, r.fallbacks);
    std::fflush(stdout);
  }

  template <int dim>
  void throughput(MPI_Comm comm, const Defaults &d, double min_dofs, double max_dofs, bool root, int n_ranks)
  {
    const std::vector<unsigned int> ns =
      dim == 2 ? std::vector<unsigned int>{32, 64, 128, 256, 384, 512, 1024} :
                 std::vector<unsigned int>{8, 12, 16, 24, 32, 48, 64};
    for (const unsigned int n : ns)
      {
        if (estimate_dofs(dim, n) > max_dofs)
          break;
        if (estimate_dofs(dim, n) < min_dofs)
          continue;
        const StepResult r = newton_step<dim>(comm, d, n);
        if (root)
          print_step<dim>(n_ranks, n, r, "THROUGHPUT");
      }
  }

  template <int dim>
  void parallel(MPI_Comm comm, const Defaults &d, unsigned int n, bool root, int n_ranks)
  {
    StepResult best;
    for (int rep = 0; rep < 2; ++rep)
      {
        const StepResult r = newton_step<dim>(comm, d, n);
        if (rep == 0 || r.step < best.step)
          best = r;
      }
    if (root)
      print_step<dim>(n_ranks, n, best, "PARALLEL");
  }

  void chute(MPI_Comm comm, const Defaults &d, bool root)
  {
    const continuum::BagnoldProfile exact(
      d.mu, continuum::ChuteGeometry{d.depth, d.angle, d.solid_fraction, 9.81});
    const double u_h = exact.surface_velocity();
    if (root)
      std::printf("CHUTE exact: I = %.4f, u(h) = %.5f m/s; target max error < 1e-3 u(h)\n",
                  exact.inertial_number(), u_h);
    for (const unsigned int n : {2u, 3u, 4u, 6u, 8u, 12u, 16u, 24u, 32u, 48u, 64u})
      {
        MPI_Barrier(comm);
        const double t0      = now();
        auto         problem = make_chute_problem(comm, chute_setup(d, n, 2), d.law, d.settings);
        const SolveReport rep   = problem->run();
        const double      total = max_over_ranks(comm, now() - t0);
        const auto        e     = problem->velocity_error([&](const dealii::Point<2> &x) {
          return dealii::Tensor<1, 2>({exact.velocity(x[1]), 0.0});
        });
        const double rel_max = e.max / u_h;
        if (root)
          std::printf("CHUTE cells_across_depth=%u h=%.4g m dofs=%lu max_error_rel=%.3e nonlinear_its=%u "
                      "linear_its=%u solve_wall_s=%.3f total_wall_s=%.3f%s\n",
                      n, d.depth / n, problem->n_dofs(), rel_max, rep.nonlinear_iterations,
                      rep.linear_iterations, rep.wall_time, total, rel_max < 1e-3 ? "  <- below 1e-3" : "");
        std::fflush(stdout);
        if (rel_max < 1e-3)
          return;
      }
    if (root)
      std::printf("CHUTE: error still above 1e-3 u(h) at 64 cells over h\n");
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  MPI_Comm                                 comm    = MPI_COMM_WORLD;
  const int                                n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
  const bool                               root    = dealii::Utilities::MPI::this_mpi_process(comm) == 0;

  std::string  mode     = "all";
  double       max_dofs = 2e5, min_dofs = 0;
  unsigned int cells_2d = 128, cells_3d = 16;
  for (int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      auto              value = [&]() -> std::string {
        if (i + 1 >= argc)
          {
            if (root)
              std::fprintf(stderr, "%s needs a value\n", a.c_str());
            std::exit(2);
          }
        return argv[++i];
      };
      if (a == "--mode")
        mode = value();
      else if (a == "--max-dofs")
        max_dofs = std::atof(value().c_str());
      else if (a == "--min-dofs")
        min_dofs = std::atof(value().c_str());
      else if (a == "--cells-2d")
        cells_2d = std::atoi(value().c_str());
      else if (a == "--cells-3d")
        cells_3d = std::atoi(value().c_str());
      else
        {
          if (root)
            std::fprintf(stderr,
                         "usage: %s [--mode all|throughput|parallel|chute] [--min-dofs N] [--max-dofs N] "
                         "[--cells-2d N] [--cells-3d N]\n",
                         argv[0]);
          return 2;
        }
    }
  if (mode != "all" && mode != "throughput" && mode != "parallel" && mode != "chute")
    {
      if (root)
        std::fprintf(stderr, "unknown --mode %s\n", mode.c_str());
      return 2;
    }

  try
    {
      const Defaults d = chute_defaults();
      if (root)
        std::printf("continuum_throughput: %d rank(s), one thread each; one Newton step = Jacobian "
                    "assembly + FGMRES/AMG solve, glass-bead mu(I) chute, delta = 100 1/s\n",
                    n_ranks);
      if (mode == "all" || mode == "throughput")
        {
          throughput<2>(comm, d, min_dofs, max_dofs, root, n_ranks);
          throughput<3>(comm, d, min_dofs, max_dofs, root, n_ranks);
        }
      if (mode == "all" || mode == "parallel")
        {
          parallel<2>(comm, d, cells_2d, root, n_ranks);
          parallel<3>(comm, d, cells_3d, root, n_ranks);
        }
      if (mode == "all" || mode == "chute")
        chute(comm, d, root);
    }
  catch (const std::exception &e)
    {
      std::fprintf(stderr, "continuum_throughput: %s\n", e.what());
      return 1;
    }
  return 0;
}
