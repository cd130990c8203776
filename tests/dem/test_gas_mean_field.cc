// The mean-field gas (gas_mean_field.h): a packed bed's pressure drop
// against the Carman-Kozeny law and the full Koch-Hill expression, the
// force balance at the minimum fluidization velocity, and a settled bed
// of disks that the gas carries above U_mf and does not below it.
#include "cubic_bed.h"

#include <granular/core/errors.h>
#include <granular/dem/bed.h>
#include <granular/dem/gas_mean_field.h>
#include <granular/dem/system.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace granular;
using namespace granular::dem;

using granular::dem::testing::CubicBed;

namespace
{
  constexpr double g = granular::dem::testing::g;

  double total_up_force(const GasMeanField &gas, const DemSystem &sys)
  {
    double sum = 0;
    for (std::size_t i = 0; i < sys.particles().size(); ++i)
      sum += gas.force(sys.particles(), i).z();
    return sum;
  }
} // namespace

TEST_CASE("mean-field gas: a packed bed's pressure drop follows the drag law", "[dem][gas]")
{
  CubicBed          bed;
  const double      phi = M_PI / 6, eps = 1 - phi, d = CubicBed::d, H = CubicBed::H;
  const GasProperties air;
  const double      area = CubicBed::Lx * CubicBed::Ly;
  {
    GasMeanField gas(bed.sys, bed.gas(1e-3));
    gas.update(bed.sys);
    REQUIRE(gas.nx() == 4);
    REQUIRE(gas.ny() == 2);
    REQUIRE(gas.nz() == 6);
    for (std::size_t k = 0; k < gas.nz(); ++k)
      for (std::size_t i = 0; i < gas.nx(); ++i)
        CHECK(gas.solid_fraction(i, 1, k) == Approx(phi).epsilon(1e-12));
    CHECK(gas.gas_velocity(2, 0, 0) == Approx(1e-3 / eps).epsilon(1e-12));
    // Re = eps rho w d / mu = 0.067: the inertial term is 0.07 % of the
    // Stokes term, so Carman-Kozeny (180 mu phi^2 U H / (eps^3 d^2)) holds
    // to 0.2 %; the gas' own weight rho_f g H_grid is 0.35 Pa of 38.
    const double carman_kozeny = 180 * air.viscosity * phi * phi * 1e-3 * H / (eps * eps * eps * d * d);
    const double gas_weight    = air.density * g * CubicBed::H_grid;
    INFO("pressure drop " << gas.pressure_drop() << " Pa, Carman-Kozeny " << carman_kozeny << " Pa");
    CHECK(gas.pressure_drop() - gas_weight == Approx(carman_kozeny).epsilon(2e-3));
  }
  {
    // U = 0.5 m/s, Re = 34: the full correlation, written out here from the
    // published form, per bed volume phi f_d/(V eps) over the bed height.
    const double U = 0.5, w = U / eps, Re = eps * air.density * w * d / air.viscosity;
    GasMeanField gas(bed.sys, bed.gas(U));
    gas.update(bed.sys);
    const double f0 = 10 * phi / (eps * eps * eps);
    const double f3 = 0.0673 + 0.212 * phi + 0.0232 / std::pow(eps, 5);
    const double drag_per_volume = 18 * air.viscosity * eps * eps / (d * d) * (f0 + 0.5 * f3 * Re) * w;
    const double expected        = phi * H * drag_per_volume / eps + air.density * g * CubicBed::H_grid;
    CHECK(gas.pressure_drop() == Approx(expected).epsilon(1e-9));
    // The particles feel what the gas loses: sum F / A = the bed's share of
    // the drop (the gas between the grains keeps its own weight).
    const double particles = phi * H * (drag_per_volume / eps + air.density * g);
    CHECK(total_up_force(gas, bed.sys) / area == Approx(particles).epsilon(1e-9));
  }
  {
    // At U_mf of the model (drag/eps balances the buoyant weight) the gas
    // carries the bed's weight exactly; 10 % below it carries less.
    const double U_mf = minimum_fluidization_velocity(d, CubicBed::rho, phi, g * eps, air);
    GasMeanField gas(bed.sys, bed.gas(U_mf));
    gas.update(bed.sys);
    INFO("U_mf = " << U_mf << " m/s");
    CHECK(total_up_force(gas, bed.sys) / area == Approx(gas.weight_per_area()).epsilon(1e-9));
    GasMeanField slower(bed.sys, bed.gas(0.9 * U_mf));
    slower.update(bed.sys);
    CHECK(total_up_force(slower, bed.sys) / area < 0.95 * slower.weight_per_area());
  }
  CHECK_THROWS_AS(GasMeanField(bed.sys, bed.gas(-1)), InputError);
}

TEST_CASE("mean-field gas: Hoomans' 2D to 3D void fraction maps hexagonal to fcc packing", "[dem][gas]")
{
  CHECK(disk_equivalent_solid_fraction(M_PI / (2 * std::sqrt(3.0))) == Approx(M_PI / (3 * std::sqrt(2.0))).epsilon(1e-12));
  CHECK(disk_equivalent_solid_fraction(0.0) == 0.0);
}

TEST_CASE("mean-field gas: a settled bed of disks is carried above U_mf and not below", "[dem][gas][bed]")
{
  // 2D disks d = 1.7 mm +- 10 %, rho = 2500 (the light medium of the
  // fingering runs), 20 d wide, ~12 d deep, settled. Then the gas: the
  // time-averaged gas force on the bed (from 0.1 s on) is compared with
  // its weight. At 1.5 U_mf the bed lifts until the gas carries it; it
  // slugs as a plug (the columns share no gas), the force swinging between
  // 0.5 and 1.5 weights with a period of ~0.16 s, and the floor takes a
  // little at each landing: measured 0.94-0.96 over 0.9 s. Bound 10 %.
  // At 0.5 U_mf the floor keeps the rest. For a uniform bed the gas'
  // share is (a + b w/2)/(2(a + b w)), between 0.25 (fully inertial) and
  // 0.5 (Stokes); here Re ~ 100 and the share measured is 0.34 (binning
  // by centre instead of cloud in cell gave 0.76: the drag is convex in
  // phi and the scatter of the bins raised the mean). Bound (0.25, 0.6):
  // the gas acts, and the bed is clearly not carried.
  const double d = 1.7e-3, width = 20 * d, t = d;
  Domain       box;
  box.lo = Vector3(0, 0, -0.01);
  box.hi = Vector3(width, 0.1, 0.01);
  DemSystemOptions set;
  set.dimension          = 2;
  set.disks              = true;
  set.disk_thickness     = t;
  set.gravity            = Vector3(0, -g, 0);
  set.time_step_fraction = 0.05;
  set.skin               = 0.2 * d;
  SpringCoefficients springs;
  springs.k_n = 2e3;
  springs.k_t = 2.0 / 7.0 * springs.k_n;
  const Material light{2500, 5e7, 0.3, 0.3, 0.3};
  const auto     settled = [&] {
    DemSystem sys(box, {light}, springs, {"hooke", "restitution", "linear_history", "coulomb"}, set);
    add_box_walls(sys, box.lo, box.hi);
    LayeredBed bed;
    bed.lo     = Vector3(0, 0, 0);
    bed.hi     = Vector3(width, 0.1, 0);
    bed.speed  = 0.01;
    bed.layers = {{0, SpeciesSize{d, 0.1}, layer_count(0.8, width, 12 * d, SpeciesSize{d, 0.1}, 2)}};
    std::mt19937_64 rng(11);
    insert_layered_bed(sys, bed, rng);
    SettleOptions o;
    o.kinetic_threshold = 1e-8;
    REQUIRE(settle(sys, o).settled);
    return sys;
  };
  GasMeanFieldOptions s;
  s.lo        = Vector3(0, 0, 0);
  s.hi        = Vector3(width, 0.06, 0);
  s.cell_size = 5e-3;
  // U_mf from the bed's bulk solid fraction (3D-equivalent, cells of the
  // lower half of the bed).
  DemSystem probe = settled();
  double    U_mf  = 0;
  {
    GasMeanField gas(probe, s);
    gas.update(probe);
    double phi = 0;
    int    n   = 0;
    for (std::size_t i = 0; i < gas.nx(); ++i)
      for (std::size_t k = 0; k < 2; ++k)
        phi += gas.solid_fraction(i, 0, k), ++n;
    phi /= n;
    INFO("bulk 3D-equivalent phi " << phi);
    REQUIRE(phi > 0.55);
    REQUIRE(phi < 0.7);
    U_mf = minimum_fluidization_velocity(d, light.density, phi, g * (1 - phi), GasProperties{});
  }
  const auto carried = [&](double U, double end) {
    DemSystem sys = settled();
    s.superficial_velocity = U;
    GasMeanField gas(sys, s);
    gas.update(sys);
    sys.set_external_force(gas.external_force());
    const double dt = sys.time_step();
    const int    chunk = std::max(1, int(std::lround(1e-3 / dt)));
    double       force = 0;
    int          samples = 0;
    while (sys.time() < end)
      {
        sys.run(chunk);
        gas.update(sys);
        if (sys.time() > 0.1)
          {
            double f = 0;
            for (std::size_t i = 0; i < sys.particles().size(); ++i)
              f += gas.force(sys.particles(), i).y();
            force += f / (width * t), ++samples;
            // The particles feel the pressure drop less the weight of the
            // gas between them (at most rho_f g times the grid's height).
            const double dp = gas.pressure_drop(), gas_weight = GasProperties{}.density * g * s.hi.y();
            CHECK(f / (width * t) <= dp * (1 + 1e-12));
            CHECK(f / (width * t) >= dp - gas_weight * (1 + 1e-12));
          }
      }
    return force / samples / gas.weight_per_area();
  };
  const double above = carried(1.5 * U_mf, 1.0), below = carried(0.5 * U_mf, 0.3);
  INFO("U_mf = " << U_mf << " m/s; gas force / weight: " << above << " at 1.5 U_mf, " << below << " at 0.5 U_mf");
  CHECK(std::abs(above - 1) < 0.1);
  CHECK(below > 0.25);
  CHECK(below < 0.6);
}
