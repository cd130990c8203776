// A viscosity contrast of 1e6 inside one domain (a stiff, extreme case):
// two Newtonian layers, η_1 below y = a and η_2 above,
// with the interface on a mesh line. The exact solutions are piecewise
// linear (Couette) and piecewise parabolic (force-driven Poiseuille), so
// Q2 holds them exactly and any error is the solver's: the block
// preconditioner (AMG on the velocity block, 1/η-weighted pressure mass
// matrix) must converge although η jumps by 1e6 across one face.
#include "test_support.h"

#include <granular/continuum/material_model.h>
#include <granular/continuum/stokes_problem.h>

#include <catch2/catch.hpp>

#include <array>
#include <memory>

using namespace granular;
using namespace granular::continuum;

namespace
{
  /// Two Newtonian layers, η_1 for y < a and η_2 above, driven by a
  /// uniform force f e_x per volume. Quadrature points never lie on the
  /// interface (it is a mesh line), so every cell sees one viscosity.
  class TwoLayerMaterial : public MaterialModel<2>
  {
  public:
    TwoLayerMaterial(double a, double eta_1, double eta_2, double force)
      : a(a), eta_1(eta_1), eta_2(eta_2), force(force)
    {}
    void evaluate(const MaterialInputs<2> &in, MaterialOutputs<2> &out) const override
    {
      for (unsigned int q = 0; q < in.size(); ++q)
        {
          out.density[q]       = 1.0;
          out.viscosity[q]     = in.position[q][1] < a ? eta_1 : eta_2;
          out.body_force[q][0] = force;
        }
    }

  private:
    double a, eta_1, eta_2, force;
  };

  constexpr double L = 1.0, a = 0.5; // walls y = 0 and y = L, interface y = a [m]
  constexpr unsigned int n_cells = 8; // a = 4 h: a mesh line

  /**
   * u(y) = ∫_0^y (τ_0 − f s)/η(s) ds with the wall shear stress τ_0 fixed
   * by u(L) = U: τ_0 ∫_0^L 1/η = U + f ∫_0^L s/η. f = 0 is Couette, U = 0
   * the two-layer Poiseuille flow. Both layers' integrals in closed form.
   */
  struct TwoLayerExact
  {
    double eta_1, eta_2, force, wall_velocity;
    double tau_0() const
    {
      const double A = a / eta_1 + (L - a) / eta_2;
      const double B = 0.5 * a * a / eta_1 + 0.5 * (L * L - a * a) / eta_2;
      return (wall_velocity + force * B) / A;
    }
    double operator()(double y) const
    {
      const double t = tau_0();
      if (y < a)
        return (t * y - 0.5 * force * y * y) / eta_1;
      return (t * a - 0.5 * force * a * a) / eta_1 + (t * (y - a) - 0.5 * force * (y * y - a * a)) / eta_2;
    }
  };

  /// Runs both orders of the layers (stiff below, stiff above) and checks
  /// convergence and the error against the exact two-layer profile.
  void check_both_orders(double force, double wall_velocity, const std::string &top)
  {
    const auto bcs = parse_boundary_conditions("0: periodic, 1: periodic, 2: no slip, 3: " + top, 2);
    StokesParameters settings        = testing::tight_settings();
    settings.max_linear_iterations = 2000;
    for (const std::array<double, 2> eta : {std::array<double, 2>{{1e6, 1.0}}, std::array<double, 2>{{1.0, 1e6}}})
      {
        const TwoLayerExact exact{eta[0], eta[1], force, wall_velocity};
        StokesProblem<2>    problem(MPI_COMM_WORLD, testing::box_2d(2 * L / n_cells, L, 2, n_cells), bcs,
                                 std::make_shared<TwoLayerMaterial>(a, eta[0], eta[1], force), settings);
        const SolveReport report = problem.run();
        double            u_max  = 0;
        for (int i = 0; i <= 100; ++i)
          u_max = std::max(u_max, std::abs(exact(L * i / 100.0)));
        const double error = problem.velocity_error([&](const dealii::Point<2> &x) {
                               return dealii::Tensor<1, 2>({exact(x[1]), 0.0});
                             }).max / u_max;
        INFO("eta_1 = " << eta[0] << ", eta_2 = " << eta[1] << ": max error " << error << ", Newton "
                        << report.nonlinear_iterations << ", FGMRES " << report.linear_iterations);
        CHECK(report.stages.back().converged);
        // Solver tolerances 1e-11 (nonlinear), 1e-10 (FGMRES). Measured over
        // the four two-layer cases: ≤ 2.0e-12 of max |u|, 1–2 Newton steps,
        // 2–3 FGMRES iterations each.
        CHECK(error < 1e-9);
      }
  }
} // namespace

TEST_CASE("Two-layer Couette flow with a viscosity contrast of 1e6 is exact", "[continuum][contrast]")
{
  testing::ensure_mpi();
  // Stiff layer below, then above the soft one: the shear concentrates in
  // the soft layer (1e6 times the rate of the stiff one).
  check_both_orders(0.0, 1.0, "velocity 1 0");
}

TEST_CASE("Two-layer Poiseuille flow with a viscosity contrast of 1e6 is exact", "[continuum][contrast]")
{
  testing::ensure_mpi();
  check_both_orders(1.0, 0.0, "no slip");
}
