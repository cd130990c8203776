// The mean-field gas with flow `darcy` (gas_mean_field.h, gas_darcy.cc):
// in a laterally uniform bed it is the column model; through a bed with a
// loose channel the gas channels, and the flux is conserved.
#include "cubic_bed.h"

#include <granular/dem/gas_mean_field.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular;
using namespace granular::dem;
using granular::dem::testing::CubicBed;

namespace
{
  GasMeanFieldOptions darcy(GasMeanFieldOptions s)
  {
    s.flow = GasFlow::darcy;
    return s;
  }

  double total_force(const GasMeanField &gas, const DemSystem &sys, int axis)
  {
    double sum = 0;
    for (std::size_t i = 0; i < sys.particles().size(); ++i)
      sum += gas.force(sys.particles(), i)[axis];
    return sum;
  }
} // namespace

TEST_CASE("Darcy gas: a laterally uniform bed gives the column model", "[dem][gas][darcy]")
{
  CubicBed bed;
  // Creeping flow (Re 0.07) and U = 0.5 m/s (Re 34: the Koch-Hill
  // inertial term is a large part of the drag).
  for (const double U : {1e-3, 0.5})
    {
      GasMeanField columns(bed.sys, bed.gas(U)), through(bed.sys, darcy(bed.gas(U)));
      columns.update(bed.sys);
      through.update(bed.sys);
      // The iteration starts from the column model's gas velocity, here
      // already the solution: one solve.
      INFO("U = " << U << " m/s: Picard iterations " << through.darcy_iterations());
      CHECK(through.darcy_iterations() == 1);
      CHECK(through.pressure_drop() == Approx(columns.pressure_drop()).epsilon(1e-6));
      for (std::size_t k = 0; k < through.nz(); ++k)
        for (std::size_t i = 0; i < through.nx(); ++i)
          {
            const Vector3 u = through.gas_velocity_vector(i, 1, k);
            CHECK(u.z() == Approx(columns.gas_velocity(i, 1, k)).epsilon(1e-6));
            CHECK(std::abs(u.x()) < 1e-9 * U);
            CHECK(std::abs(u.y()) < 1e-9 * U);
          }
      CHECK(total_force(through, bed.sys, 2) == Approx(total_force(columns, bed.sys, 2)).epsilon(1e-6));
    }
}

TEST_CASE("Darcy gas: the gas channels through a loose column, and its flux is conserved", "[dem][gas][darcy]")
{
  // Lattice columns i = 5..9 (x in 5-10 mm, the second gas column) left
  // empty but for every fourth height: phi ~ pi/24 there against pi/6.
  CubicBed bed([](int i, int, int k) { return i < 5 || i > 9 || k % 4 == 0; });
  const double U = 0.05;
  GasMeanField columns(bed.sys, bed.gas(U)), through(bed.sys, darcy(bed.gas(U)));
  columns.update(bed.sys);
  through.update(bed.sys);
  REQUIRE(through.nx() == 4);
  const auto flux = [&](const GasMeanField &gas, std::size_t i, std::size_t k) {
    double sum = 0;
    for (std::size_t j = 0; j < gas.ny(); ++j)
      sum += (1 - gas.solid_fraction(i, j, k)) * gas.gas_velocity(i, j, k);
    return sum / double(gas.ny());
  };
  for (std::size_t k = 0; k < through.nz(); ++k)
    {
      // The particles are at rest: the superficial gas flux across every
      // height sums to U over the floor (finite volumes conserve it).
      double total = 0;
      for (std::size_t i = 0; i < through.nx(); ++i)
        total += flux(through, i, k);
      CHECK(total / double(through.nx()) == Approx(U).epsilon(1e-9));
      // The column model sends U up every column.
      CHECK(flux(columns, 1, k) == Approx(U).epsilon(1e-9));
    }
  // Mid-height: the loose column carries several times its share.
  const double channel = flux(through, 1, 3), dense = flux(through, 3, 3);
  INFO("superficial flux in the loose column " << channel << " m/s, in a dense one " << dense
       << " m/s; pressure drop " << through.pressure_drop() << " Pa (columns " << columns.pressure_drop()
       << " Pa); Picard iterations " << through.darcy_iterations());
  CHECK(channel > 3 * dense);
  CHECK(through.darcy_iterations() > 1); // the drag depends on the slip: Picard at work
  // The gas goes round the dense bed: a smaller pressure drop.
  CHECK(through.pressure_drop() < 0.8 * columns.pressure_drop());
  // Lateral flow at the bottom, into the channel: from cell 0 towards it (+x).
  CHECK(through.gas_velocity_vector(0, 0, 0).x() > 0);
}
