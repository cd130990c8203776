// The Darcy gas through a two-medium bed (continuum/darcy_gas.h) against
// what a layered bed must give exactly, and the channelling it exists for.
#include "test_support.h"

#include <granular/continuum/darcy_gas.h>

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::continuum;
using namespace dealii;

namespace
{
  constexpr double width = 0.2, height = 0.2, interface = 0.1;

  struct Bed
  {
    // ensure_mpi() runs first: the triangulation's constructor asks MPI for ranks.
    bool                                    mpi = (granular::continuum::testing::ensure_mpi(), true);
    parallel::distributed::Triangulation<2> tria{MPI_COMM_WORLD};
    explicit Bed(unsigned int refinements)
    {
      GridGenerator::subdivided_hyper_rectangle(tria, {4, 4}, Point<2>(0, 0), Point<2>(width, height), true);
      tria.refine_global(refinements);
    }
  };

  // Koch–Hill (a, b) of the thesis' heavy (1.16 mm) and light (1.7 mm) grains at φ = 0.6
  // are of this size; b matters only for the nonlinearity.
  DarcyGasParameters parameters(double b_heavy, double b_light)
  {
    DarcyGasParameters p;
    p.heavy                = {0.6, 3.0e4, b_heavy};
    p.light                = {0.6, 1.4e4, b_light};
    p.superficial_velocity = 0.5;
    p.gas_density          = 1.2;
    p.gravity              = 9.81;
    return p;
  }

  double resistance(const DarcyGasMedium &m, double U)
  {
    const double eps = 1 - m.solid_fraction;
    return m.solid_fraction * (m.drag_a + m.drag_b * U / eps) / (eps * eps);
  }

  using Composition = DarcyGas<2>::CompositionAt;
  Composition layered()
  {
    return [](const auto &, const FEValues<2> &values, std::vector<double> &c) {
      c.resize(values.n_quadrature_points);
      for (unsigned int q = 0; q < c.size(); ++q)
        c[q] = values.quadrature_point(q)[1] > interface ? 1.0 : 0.0;
    };
  }
} // namespace

TEST_CASE("Darcy gas: a layered bed is the column gas, exactly", "[darcy]")
{
  for (const double b : {0.0, 40.0})
    {
      Bed                      bed(2);
      const DarcyGasParameters p = parameters(b, 0.5 * b);
      DarcyGas<2>              gas(bed.tria, {false, false}, p);
      const unsigned int       picard = gas.solve(layered());
      // Each layer: p drops by h (U r_i + ρ_f g), the slip of each at U/ε.
      const double expected = interface * (p.superficial_velocity * resistance(p.heavy, p.superficial_velocity) +
                                           p.gas_density * p.gravity) +
                              interface * (p.superficial_velocity * resistance(p.light, p.superficial_velocity) +
                                           p.gas_density * p.gravity);
      INFO("b = " << b << ", Picard " << picard << ", floor " << gas.floor_pressure() << " Pa, expected " << expected);
      CHECK(std::abs(gas.floor_pressure() / expected - 1) < 1e-8);
      CHECK(gas.maximum_lateral_flux_ratio() < 1e-8);
      CHECK(std::abs(gas.outflow() / (p.superficial_velocity * width) - 1) < 1e-8);
      if (b == 0)
        CHECK(picard == 1);
      else
        CHECK(picard > 1);
    }
}

TEST_CASE("Darcy gas: the force on a layered bed is the column support", "[darcy]")
{
  Bed                      bed(2);
  const DarcyGasParameters p = parameters(0, 0);
  DarcyGas<2>              gas(bed.tria, {false, false}, p);
  const Composition        c = layered();
  gas.solve(c);
  const QGauss<2>     quadrature(3);
  const FE_Q<2>       fe(1);
  FEValues<2>         values(fe, quadrature, update_quadrature_points);
  std::vector<Tensor<1, 2>> force;
  double              worst = 0;
  for (const auto &cell : bed.tria.active_cell_iterators())
    if (cell->is_locally_owned())
      {
        values.reinit(cell);
        gas.force_on_cell(cell, values, c, force);
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          {
            const DarcyGasMedium &m = values.quadrature_point(q)[1] > interface ? p.heavy : p.light;
            const double expected   = p.superficial_velocity * resistance(m, p.superficial_velocity) +
                                    m.solid_fraction * p.gas_density * p.gravity;
            worst = std::max({worst, std::abs(force[q][1] / expected - 1), std::abs(force[q][0] / expected)});
          }
      }
  INFO("largest relative deviation " << worst);
  CHECK(worst < 1e-8);
}

TEST_CASE("Darcy gas: the gas channels through a light column in the heavy layer", "[darcy]")
{
  // A light chimney 40 mm wide in the middle of the heavy layer: the gas
  // leaves through it faster than U, and the flux is conserved.
  Bed                      bed(3);
  const DarcyGasParameters p = parameters(0, 0);
  DarcyGas<2>              gas(bed.tria, {false, false}, p);
  const Composition        chimney = [](const auto &, const FEValues<2> &values, std::vector<double> &c) {
    c.resize(values.n_quadrature_points);
    for (unsigned int q = 0; q < c.size(); ++q)
      {
        const Point<2> &x = values.quadrature_point(q);
        c[q]              = x[1] > interface && std::abs(x[0] - 0.5 * width) > 0.02 ? 1.0 : 0.0;
      }
  };
  gas.solve(chimney);
  CHECK(std::abs(gas.outflow() / (p.superficial_velocity * width) - 1) < 1e-8);
  CHECK(gas.maximum_lateral_flux_ratio() > 0.05);
  // Less resistance on the way: the floor pressure lies below the layered bed's.
  DarcyGas<2> flat(bed.tria, {false, false}, p);
  flat.solve(layered());
  CHECK(gas.floor_pressure() < 0.95 * flat.floor_pressure());
}
