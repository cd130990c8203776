// The transient solver (TimeStepper on a StokesProblem): order of BDF2 and
// BDF1 against the exact Newtonian start-up series, step rejection and
// retry, collapse -> NumericalFailure, and the checkpoint round trip. All on
// the chute set-up (2D, periodic x, no-slip base, traction-free top).
#include "test_support.h"

#include <granular/continuum/chute_problem.h>
#include <granular/continuum/time_stepper.h>
#include <granular/continuum/viscosity_law_material.h>
#include <granular/continuum/boundary_conditions.h>
#include <granular/core/errors.h>
#include <granular/continuum/exact_solutions.h>
#include <granular/rheology/mu_of_i.h>
#include <granular/rheology/newtonian.h>

#include <deal.II/base/mpi.h>

#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace granular;
using namespace granular::continuum;

namespace
{
  constexpr double depth = 0.01, angle = 0.45, eta = 1.95; // [m], [rad], [Pa s]
  const continuum::ChuteGeometry geometry{depth, angle, 0.6, 9.81};
  constexpr double              grain_density = 2450.0;

  ChuteSetup chute_setup(unsigned int cells)
  {
    ChuteSetup s;
    s.depth              = depth;
    s.angle              = angle;
    s.bulk_density       = geometry.solid_fraction * grain_density;
    s.gravity            = geometry.gravity;
    s.cells_across_depth = cells;
    s.cells_along_slope  = 1;
    return s;
  }

  /// Max over the depth of |u_h − u_exact| at t_end, for a fixed step dt.
  double newtonian_error(TimeScheme scheme, double dt, double t_end, unsigned int cells)
  {
    testing::ensure_mpi();
    StokesParameters s = testing::tight_settings();
    auto problem = make_chute_problem(MPI_COMM_WORLD, chute_setup(cells), std::make_shared<rheology::Newtonian>(eta), s);
    TimeSteppingParameters ts;
    ts.scheme            = scheme;
    ts.adaptive          = false;
    ts.initial_time_step = dt;
    ts.minimum_time_step = dt / 4;
    ts.end_time          = t_end;
    TimeStepper<2> stepper(*problem, ts);
    stepper.start_from_rest();
    while (!stepper.finished())
      {
        const StepReport r = stepper.step(t_end);
        REQUIRE(r.rejected_attempts == 0);
      }
    REQUIRE(stepper.time() == t_end);
    const io::Table p = problem->line_profile(dealii::Point<2>(0, 0), dealii::Point<2>(0, depth), 41);
    double          e = 0;
    for (std::size_t i = 0; i < p.n_rows(); ++i)
      {
        const double y = p.at(i, p.column_index("y_m"));
        e = std::max(e, std::abs(p.at(i, p.column_index("u_x_m_per_s")) -
                                 continuum::newtonian_startup_velocity(geometry, grain_density, eta, y, t_end)));
      }
    return e;
  }

  std::unique_ptr<StokesProblem<2>> mu_of_i_chute(unsigned int max_nonlinear_iterations = 30)
  {
    rheology::Regularization reg;
    reg.type    = rheology::RegularizationType::bercovier_engelman;
    reg.epsilon = 1e-3;
    const rheology::MuOfIParameters law;
    ChuteSetup                      setup = chute_setup(8);
    setup.cells_along_slope               = 2;
    setup.bulk_density                    = geometry.solid_fraction * law.grain_density;
    setup.grain_diameter                  = law.grain_diameter;
    StokesParameters s                      = testing::tight_settings();
    s.nonlinear_tolerance                 = 1e-10;
    s.max_nonlinear_iterations            = max_nonlinear_iterations;
    return make_chute_problem(MPI_COMM_WORLD, setup, std::make_shared<rheology::MuOfI>(law, reg), s);
  }

  std::vector<double> surface_profile(const StokesProblem<2> &problem)
  {
    return problem.line_profile(dealii::Point<2>(0.3 * depth / 8, 0), dealii::Point<2>(0.3 * depth / 8, depth), 33)
      .column("u_x_m_per_s");
  }
} // namespace

TEST_CASE("Newtonian start-up: BDF2 converges at order 2 and BDF1 at order 1 in dt", "[continuum][transient]")
{
  // t_end = 0.1 h²/ν = 7.5 ms (the slowest mode has decayed to 0.78, the
  // third to 2e-3). 16 Q2 cells resolve the surviving modes to far below
  // the time error (the steady parabola exactly), so the error against the
  // exact series is the time error alone.
  const double nu = eta / (geometry.solid_fraction * grain_density), t_end = 0.1 * depth * depth / nu;
  std::vector<double> e2, e1;
  for (const unsigned int n : {8u, 16u, 32u})
    {
      e2.push_back(newtonian_error(TimeScheme::bdf2, t_end / n, t_end, 16));
      e1.push_back(newtonian_error(TimeScheme::bdf1, t_end / n, t_end, 16));
    }
  const double u_steady = continuum::newtonian_startup_velocity(geometry, grain_density, eta, depth, 1e3);
  for (std::size_t k = 1; k < e2.size(); ++k)
    {
      const double p2 = std::log2(e2[k - 1] / e2[k]), p1 = std::log2(e1[k - 1] / e1[k]);
      INFO("dt = t_end/" << (8 << k) << ": BDF2 error " << e2[k] << " order " << p2 << "; BDF1 error " << e1[k]
                         << " order " << p1);
      // Asymptotic orders 2 and 1; the margins cover the pre-asymptotic
      // drift of the first pair (the impulsive start excites modes with
      // ν λ² Δt > 1 that BDF damps but does not resolve).
      CHECK(p2 > 1.8);
      CHECK(p2 < 2.2);
      CHECK(p1 > 0.85);
      CHECK(p1 < 1.15);
    }
  CHECK(e2.back() < 1e-3 * u_steady);
  CHECK(e2.back() < 0.1 * e1.back()); // BDF2 buys accuracy at the same step
}

namespace
{
  /// Newtonian, but the viscosity turns NaN above a shear rate: the
  /// assembly then throws NumericalFailure, as a law would outside its range.
  class RateCappedNewtonian : public MaterialModel<2>
  {
  public:
    RateCappedNewtonian(double cap, const ViscosityLawMaterial<2>::Parameters &p)
      : inner(std::make_shared<rheology::Newtonian>(eta), p), cap(cap)
    {}
    void evaluate(const MaterialInputs<2> &in, MaterialOutputs<2> &out) const override
    {
      inner.evaluate(in, out);
      for (unsigned int q = 0; q < in.size(); ++q)
        if (shear_rate(in.strain_rate[q]) > cap)
          out.viscosity[q] = std::nan("");
    }

  private:
    ViscosityLawMaterial<2> inner;
    double                  cap;
  };
} // namespace

TEST_CASE("a step whose solve fails is retried with dt/2 and then accepted", "[continuum][transient]")
{
  testing::ensure_mpi();
  // One implicit Euler step of length dt from rest gives the base shear rate
  // ≈ g sinθ sqrt(dt/ν): ≈ 26 1/s for dt = 0.05 s, ≈ 13 1/s for dt/4. With
  // the cap at 16 1/s the first attempts must fail and a halved one pass.
  ViscosityLawMaterial<2>::Parameters p;
  p.bulk_density = geometry.solid_fraction * grain_density;
  p.gravity[0]   = geometry.gravity * std::sin(angle);
  p.gravity[1]   = -geometry.gravity * std::cos(angle);
  const double cap = 16.0;
  BoxGeometry  box = testing::box_2d(depth / 8, depth, 1, 8);
  StokesParameters s = testing::tight_settings();
  s.reference_viscosity = eta; // the initial linear solve is then already the step's solution
  StokesProblem<2> problem(MPI_COMM_WORLD, box,
                           parse_boundary_conditions("0: periodic, 1: periodic, 2: no slip, 3: traction free", 2),
                           std::make_shared<RateCappedNewtonian>(cap, p), s);
  TimeSteppingParameters ts;
  ts.scheme            = TimeScheme::bdf1;
  ts.initial_time_step = 0.05;
  ts.maximum_time_step = 0.05;
  ts.minimum_time_step = 1e-6;
  ts.end_time          = 0.05;
  TimeStepper<2> stepper(problem, ts);
  // Misuse by the program is an internal error (exit 1), not bad input.
  CHECK_THROWS_AS(stepper.step(0.05), InternalError); // no start yet
  stepper.start_from_rest();
  CHECK_THROWS_AS(stepper.step(0.0), InternalError);  // stop time not after t = 0
  CHECK_THROWS_AS(problem.line_profile(dealii::Point<2>(0, 0), dealii::Point<2>(0, depth), 1), InternalError);
  CHECK_THROWS_AS(problem.line_profile(dealii::Point<2>(0, 0), dealii::Point<2>(0, 2 * depth), 3), InternalError);
  const StepReport r = stepper.step(0.05);
  INFO("rejected " << r.rejected_attempts << ", dt taken " << r.time_step);
  CHECK(r.rejected_attempts >= 1);
  CHECK(r.rejected_attempts <= 3);
  CHECK(r.time_step == 0.05 * std::pow(0.5, r.rejected_attempts));
  CHECK(stepper.time() == r.time_step);
  const io::Table prof = problem.line_profile(dealii::Point<2>(0, 0), dealii::Point<2>(0, depth), 9);
  const auto      rate = prof.column("shear_rate_per_s");
  CHECK(*std::max_element(rate.begin(), rate.end()) < cap);
  // The accepted step is the exact implicit-Euler solution: the layer moves.
  CHECK(prof.column("u_x_m_per_s").back() > 0.5 * geometry.gravity * std::sin(angle) * r.time_step);
}

TEST_CASE("a collapsing time step ends with NumericalFailure naming t, dt and the residuals", "[continuum][transient]")
{
  testing::ensure_mpi();
  // One Newton iteration never reaches 1e-10 from rest: every attempt fails.
  auto                 problem = mu_of_i_chute(1);
  TimeSteppingParameters ts;
  ts.initial_time_step = 1e-3;
  ts.minimum_time_step = 2e-4;
  TimeStepper<2> stepper(*problem, ts);
  stepper.start_from_rest();
  try
    {
      stepper.step(1.0);
      FAIL("no NumericalFailure");
    }
  catch (const NumericalFailure &e)
    {
      const std::string m = e.what();
      INFO(m);
      CHECK(m.find("time step collapsed at t = 0 s") != std::string::npos);
      CHECK(m.find("Minimum time step") != std::string::npos);
      CHECK(m.find("residual") != std::string::npos);
      CHECK(m.find("rejected 3 times") != std::string::npos); // 1e-3, 5e-4, 2.5e-4; 1.25e-4 < 2e-4
    }
  CHECK(stepper.time() == 0.0);
}

TEST_CASE("2M steps equal M steps, checkpoint, restart and M steps", "[continuum][transient][checkpoint]")
{
  testing::ensure_mpi();
  const std::filesystem::path dir = "test_transient_checkpoint";
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::filesystem::remove_all(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  TimeSteppingParameters ts;
  ts.initial_time_step = 2e-3; // adaptive: the state includes a growing dt
  ts.end_time          = 1.0;
  constexpr unsigned int M = 4;

  auto           straight = mu_of_i_chute();
  TimeStepper<2> a(*straight, ts);
  a.start_from_rest();
  for (unsigned int k = 0; k < 2 * M; ++k)
    a.step(1.0);

  std::vector<double> at_checkpoint;
  double              t_checkpoint = 0;
  {
    auto           first = mu_of_i_chute();
    TimeStepper<2> b(*first, ts);
    b.start_from_rest();
    for (unsigned int k = 0; k < M; ++k)
      b.step(1.0);
    b.save_checkpoint(dir, {{"answer", 42.5}}, {{"notes.txt", "the caller's file\n"}});
    at_checkpoint = surface_profile(*first);
    t_checkpoint  = b.time();
  }
  REQUIRE(TimeStepper<2>::has_checkpoint(dir));
  auto           resumed = mu_of_i_chute();
  TimeStepper<2> c(*resumed, ts);
  std::map<std::string, std::string> files;
  const auto     extra = c.load_checkpoint(dir, &files);
  CHECK(extra.at("answer") == 42.5);
  CHECK(files == std::map<std::string, std::string>{{"notes.txt", "the caller's file\n"}});
  CHECK(c.time() == t_checkpoint);
  CHECK(c.step_number() == M);
  CHECK(surface_profile(*resumed) == at_checkpoint); // bit-exact restore
  for (unsigned int k = 0; k < M; ++k)
    c.step(1.0);

  CHECK(c.time() == a.time());
  CHECK(c.next_time_step() == a.next_time_step());
  const std::vector<double> ua = surface_profile(*straight), uc = surface_profile(*resumed);
  double                    diff = 0, size = 0;
  for (std::size_t i = 0; i < ua.size(); ++i)
    diff = std::max(diff, std::abs(ua[i] - uc[i])), size = std::max(size, std::abs(ua[i]));
  INFO("max |u_straight - u_restarted| = " << diff << ", max |u| = " << size);
  CHECK(size > 0.01);            // the layer is moving
  CHECK(diff <= 1e-12 * size);   // same arithmetic after the restart

  // No checkpoint in an empty directory: InputError.
  auto           other = mu_of_i_chute();
  TimeStepper<2> e(*other, ts);
  CHECK_THROWS_AS(e.load_checkpoint(dir / "nothing-here"), InputError);
}

namespace
{
  namespace fs = std::filesystem;

  std::string read_text(const fs::path &file)
  {
    std::ifstream      in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  void write_text(const fs::path &file, const std::string &text)
  {
    std::ofstream(file, std::ios::binary) << text;
  }

  /// What read_checkpoint says of a copy of `good` after `damage` is done
  /// to the copy's checkpoint directory ("accepted" if nothing).
  template <typename Damage>
  std::string after(const fs::path &good, const std::string &name, Damage damage)
  {
    const fs::path copy = good.string() + "-" + name;
    fs::remove_all(copy);
    fs::create_directories(copy);
    fs::copy(good / "checkpoint", copy / "checkpoint", fs::copy_options::recursive);
    damage(copy / "checkpoint");
    try
      {
        TimeStepper<2>::read_checkpoint(copy);
        return "accepted";
      }
    catch (const InputError &e)
      {
        return e.what();
      }
  }

  /// The state file with the line of `key` replaced by "key value" (the
  /// values are checked before the sizes and checksums, so the message
  /// names the value).
  void set_state(const fs::path &checkpoint, const std::string &key, const std::string &value)
  {
    std::string       text = read_text(checkpoint / "state");
    const std::size_t at = text.find(key + " "), end = text.find('\n', at);
    REQUIRE(at != std::string::npos);
    text.replace(at, end - at, key + " " + value);
    write_text(checkpoint / "state", text);
  }
} // namespace

TEST_CASE("a damaged checkpoint is refused naming the file and the fault", "[continuum][transient][checkpoint]")
{
  testing::ensure_mpi();
  const bool     root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  const fs::path dir  = "test_transient_damaged_checkpoint";
  if (root)
    fs::remove_all(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  {
    auto                 problem = mu_of_i_chute();
    TimeSteppingParameters ts;
    ts.initial_time_step = 2e-3;
    TimeStepper<2> stepper(*problem, ts);
    stepper.start_from_rest();
    stepper.step(1.0);
    stepper.save_checkpoint(dir, {{"answer", 42.5}}, {{"notes.txt", "abc"}}); // collective
  }
  if (!root)
    return; // read_checkpoint only reads files: one rank damages and checks copies
  const auto nothing = [](const fs::path &) {};
  CHECK(after(dir, "intact", nothing) == "accepted");
  CHECK(TimeStepper<2>::read_checkpoint(dir).at("step_number") == 1);

  using Catch::Contains;
  CHECK_THAT(after(dir, "truncated", [](const fs::path &c) {
               fs::resize_file(c / "mesh_fixed.data", fs::file_size(c / "mesh_fixed.data") / 2);
             }),
             Contains("checkpoint/mesh_fixed.data: ") && Contains("bytes, the manifest says"));
  CHECK_THAT(after(dir, "empty-mesh", [](const fs::path &c) { write_text(c / "mesh", ""); }),
             Contains("checkpoint/mesh: 0 bytes"));
  CHECK_THAT(after(dir, "garbage-mesh", [](const fs::path &c) {
               std::string t = read_text(c / "mesh");
               for (std::size_t i = 0; i < t.size(); i += 7)
                 t[i] = 'x';
               write_text(c / "mesh", t);
             }),
             Contains("checkpoint/mesh: checksum"));
  CHECK_THAT(after(dir, "caller-file", [](const fs::path &c) { write_text(c / "notes.txt", "abd"); }),
             Contains("checkpoint/notes.txt: checksum"));
  CHECK_THAT(after(dir, "missing-info", [](const fs::path &c) { fs::remove(c / "mesh.info"); }),
             Contains("checkpoint/mesh.info: missing"));
  CHECK_THAT(after(dir, "time-abc", [](const fs::path &c) { set_state(c, "time", "abc"); }),
             Contains("checkpoint/state: time = 'abc' is not a finite number"));
  CHECK_THAT(after(dir, "time-step-nan", [](const fs::path &c) { set_state(c, "time_step", "nan"); }),
             Contains("checkpoint/state: time_step = 'nan' is not a finite number"));
  CHECK_THAT(after(dir, "negative-step", [](const fs::path &c) { set_state(c, "step_number", "-5"); }),
             Contains("checkpoint/state: step_number = -5.000000 is outside the whole numbers"));
  CHECK_THAT(after(dir, "no-scheme", [](const fs::path &c) { set_state(c, "scheme", ""); }),
             Contains("checkpoint/state: scheme = '' is not a finite number"));
  CHECK_THAT(after(dir, "manifest-version", [](const fs::path &c) {
               std::string t = read_text(c / "manifest");
               t.replace(0, t.find('\n'), "granular-checkpoint 7");
               write_text(c / "manifest", t);
             }),
             Contains("checkpoint/manifest: first line 'granular-checkpoint 7'"));
  CHECK_THAT(after(dir, "manifest-garbage", [](const fs::path &c) { write_text(c / "manifest", "\x01\x02"); }),
             Contains("checkpoint/manifest: first line"));
  CHECK_THAT(after(dir, "no-manifest", [](const fs::path &c) { fs::remove(c / "manifest"); }),
             Contains("holds no complete checkpoint") && Contains("incomplete, or written by a version before checksums"));
  // checkpoint.old is taken only when checkpoint itself is incomplete.
  CHECK(after(dir, "old-only", [](const fs::path &c) { fs::rename(c, c.string() + ".old"); }) == "accepted");
}

TEST_CASE("Taylor-Green vortex: the convective term carries the exact pressure", "[continuum][transient][inertia]")
{
  testing::ensure_mpi();
  // Exact Navier–Stokes solution on the doubly periodic unit square, k = 2π:
  //   u = U (sin kx cos ky, −cos kx sin ky) e^{−2νk²t},
  //   p = (ρU²/4)(cos 2kx + cos 2ky) e^{−4νk²t}   ((u·∇)u = (kU²/2)(sin 2kx, sin 2ky) e^{..}).
  // (u·∇)u = ∇ of a potential, balanced entirely by p: with Inertia = false
  // the same u is exact with p = 0. So p tests the convective term (and its
  // Newton linearisation, through convergence), u the unsteady Stokes part.
  const double k = 2 * M_PI, rho = 1.0, nu = 0.01, U = 1.0, t_end = 0.5;
  ViscosityLawMaterial<2>::Parameters p;
  p.bulk_density = rho; // gravity zero
  StokesParameters s = testing::tight_settings();
  auto           u0 = [&](const dealii::Point<2> &x) {
    return dealii::Tensor<1, 2>({U * std::sin(k * x[0]) * std::cos(k * x[1]), -U * std::cos(k * x[0]) * std::sin(k * x[1])});
  };
  for (const bool inertia : {true, false})
    {
      StokesProblem<2> problem(MPI_COMM_WORLD, testing::box_2d(1.0, 1.0, 16, 16),
                               parse_boundary_conditions("0: periodic, 1: periodic, 2: periodic, 3: periodic", 2),
                               std::make_shared<ViscosityLawMaterial<2>>(std::make_shared<rheology::Newtonian>(nu * rho), p),
                               s);
      TimeSteppingParameters ts;
      ts.inertia           = inertia;
      ts.adaptive          = false;
      ts.initial_time_step = 0.025;
      ts.minimum_time_step = 1e-4;
      ts.end_time          = t_end;
      TimeStepper<2> stepper(problem, ts);
      stepper.start_from(u0);
      while (!stepper.finished())
        REQUIRE(stepper.step(t_end).rejected_attempts == 0);
      const io::Table prof = problem.line_profile(dealii::Point<2>(0, 0.3), dealii::Point<2>(1, 0.3), 41);
      const double    decay_u = std::exp(-2 * nu * k * k * t_end), decay_p = std::exp(-4 * nu * k * k * t_end);
      double          eu = 0, ep = 0, p0 = 0;
      for (std::size_t i = 0; i < prof.n_rows(); ++i)
        {
          const double x  = prof.at(i, prof.column_index("x_m")), y = 0.3;
          const double ux = U * std::sin(k * x) * std::cos(k * y) * decay_u;
          const double pe = rho * U * U / 4 * (std::cos(2 * k * x) + std::cos(2 * k * y)) * decay_p;
          eu = std::max(eu, std::abs(prof.at(i, prof.column_index("u_x_m_per_s")) - ux));
          ep = std::max(ep, std::abs(prof.at(i, prof.column_index("p_Pa")) - (inertia ? pe : 0.0)));
          p0 = std::max(p0, std::abs(pe));
        }
      INFO("inertia " << inertia << ": max velocity error " << eu / (U * decay_u) << " (rel.), pressure error "
                      << ep / p0 << " (rel. to max |p_exact| = " << p0 << ")");
      // Measured (16² Q2/Q1, Δt = 25 ms): velocity 1.9e-3 (inertia) and
      // 4.3e-4 (Stokes); pressure 3.1e-2, the Q1 error of cos(4πx) on
      // h = 1/16, and 2e-12 without inertia. A missing or wrong convective
      // term gives an O(1) pressure error in either case.
      CHECK(eu < 1e-2 * U * decay_u);
      CHECK(ep < 5e-2 * p0);
    }
}
