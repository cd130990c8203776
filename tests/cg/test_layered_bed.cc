// A layered bed (dem/bed.h) settled under gravity and coarse grained per
// species (cg species_types): the fingering set-up of a heavy-small layer
// over a light-large one, here in 2D disks for speed. Light: d = 2 mm ± 10 %,
// ρ = 2500; heavy: d = 1.4 mm ± 10 %, ρ = 6000 (the thesis' media have
// d_heavy/d_light = 0.68 and ρ ratio 2.4). Each layer is given by the solid
// fraction φ_set and the thickness h_set it should have when settled
// (layer_count), inserted on loose lattices, then settled with a background
// drag until the kinetic energy is 1e-9 of the bed's weight times d.
#include <granular/calibration/dem_snapshot.h>
#include <granular/cg/coarse_grainer.h>
#include <granular/dem/bed.h>
#include <granular/dem/system.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace granular;
using dem::Vector3;

namespace
{
  constexpr double d_light = 2e-3, d_heavy = 1.4e-3, g = 9.81;
  constexpr double width   = 20 * d_light; // between the side walls
  constexpr double h_set   = 8 * d_light;  // settled thickness of each layer
  // A settled random packing of frictional (μ = 0.3) disks polydisperse by
  // ±10 %: between random loose (~0.77 for frictional disks) and random close
  // packing (0.84, frictionless); the layers are set to 0.80 and the bulk
  // of each is tested against it ±0.03 (the spread of that range).
  constexpr double phi_set = 0.80;

  struct SettledBed
  {
    dem::DemSystem    sys;
    dem::BedInsertion layers;
    dem::SettleResult settling;
  };

  SettledBed settle_bed()
  {
    dem::Domain box;
    box.lo = Vector3(0, 0, -0.01);
    box.hi = Vector3(width, 6 * h_set, 0.01);
    dem::DemSystemOptions set;
    set.dimension          = 2;
    set.disks              = true;
    set.disk_thickness     = d_light;
    set.gravity            = Vector3(0, -g, 0);
    set.time_step_fraction = 0.05;
    set.skin               = 0.2 * d_heavy;
    dem::SpringCoefficients springs;
    springs.k_n = 1e3; // overlaps ~0.2 % of d at the bottom
    springs.k_t = 2.0 / 7.0 * springs.k_n;
    const dem::Material light{2500, 5e7, 0.3, 0.3, 0.3}, heavy{6000, 5e7, 0.3, 0.3, 0.3};
    dem::DemSystem sys(box, {light, heavy}, springs,
                       {"hooke", "restitution", "linear_history", "coulomb"}, set);
    dem::add_box_walls(sys, box.lo, box.hi);
    dem::LayeredBed bed;
    bed.lo = box.lo;
    bed.hi = box.hi;
    bed.lo.y() = 0;
    bed.speed  = 0.02;
    for (const auto &[species, d] : {std::pair{0, d_light}, std::pair{1, d_heavy}})
      {
        const dem::SpeciesSize size{d, 0.1};
        bed.layers.push_back({species, size, dem::layer_count(phi_set, width, h_set, size, 2)});
      }
    std::mt19937_64 rng(3);
    auto            layers = dem::insert_layered_bed(sys, bed, rng);
    dem::SettleOptions o;
    o.kinetic_threshold = 1e-9;
    o.check_interval    = 0.01;
    const auto result   = dem::settle(sys, o);
    return {std::move(sys), layers, result};
  }
} // namespace

TEST_CASE("layered bed: heavy over light settles with the heavy layer on top and each phi as set",
          "[cg][dem][species][bed]")
{
  const SettledBed bed = settle_bed();
  const auto      &sys = bed.sys;
  const auto      &p   = sys.particles();
  INFO(bed.layers.count[0] << " light + " << bed.layers.count[1] << " heavy disks; settled "
                           << bed.settling.settled << " after " << bed.settling.time
                           << " s, KE/(sum m g d) = " << bed.settling.kinetic_ratio);
  REQUIRE(bed.settling.settled);
  REQUIRE(sys.lost_particles().empty());
  CHECK(bed.settling.kinetic_ratio < 1e-8);

  // Mean heights of the two species: heavy above light by about h_set.
  double y_mean[2] = {0, 0};
  for (int s = 0; s < 2; ++s)
    {
      for (std::size_t k = 0; k < bed.layers.count[s]; ++k)
        y_mean[s] += p.x[bed.layers.first[s] + k].y();
      y_mean[s] /= double(bed.layers.count[s]);
    }
  INFO("mean heights: light " << y_mean[0] / d_light << " d, heavy " << y_mean[1] / d_light
                              << " d (d = light diameter)");
  CHECK(y_mean[1] - y_mean[0] == Approx(h_set).epsilon(0.1));

  // Species CG: a Gaussian profile along y (w = d_light / 2, averaged over
  // the width between the walls) with phi per species (types 1 light, 2 heavy).
  cg::CoarseGrainingOptions o;
  o.kernel        = cg::KernelType::gaussian;
  o.width         = 0.5 * d_light;
  o.dimension     = 2;
  o.species_types = {1, 2};
  const cg::CoarseGrainer grainer(o, cg::EvaluationSet::profile(1, 0.0, 3 * h_set, 120));
  const auto              f   = grainer.evaluate(calibration::dem_snapshot(sys));
  const auto             &pts = grainer.evaluation_set().points;
  // Bulk of each layer: one light diameter plus the kernel's reach (3 w)
  // from the floor, the interface (at h_set) and the surface (at 2 h_set).
  const double margin = d_light + 3 * o.width;
  double       phi_light = 0, phi_heavy = 0, c_low = 1, c_high = 0;
  int          n_light = 0, n_heavy = 0;
  for (std::size_t k = 0; k < f.size(); ++k)
    {
      const double y = pts[k].y();
      if (y > margin && y < h_set - margin)
        {
          phi_light += f[k].species_solid_fraction[0];
          c_low = std::min(c_low, 1 - f[k].species_fraction(1));
          ++n_light;
        }
      else if (y > h_set + margin && y < 2 * h_set - margin)
        {
          phi_heavy += f[k].species_solid_fraction[1];
          c_high = std::max(c_high, 1 - f[k].species_fraction(1));
          ++n_heavy;
        }
    }
  phi_light /= n_light;
  phi_heavy /= n_heavy;
  INFO("bulk phi: light " << phi_light << " (" << n_light << " points), heavy " << phi_heavy << " ("
                          << n_heavy << " points); light fraction in the lower bulk >= " << c_low
                          << ", in the upper bulk <= " << c_high);
  REQUIRE(n_light >= 10);
  REQUIRE(n_heavy >= 10);
  // Heavy fraction φ_heavy/φ: ~0 in the lower bulk, ~1 in the upper.
  CHECK(c_low > 0.99);
  CHECK(c_high < 0.01);
  CHECK(std::abs(phi_light - phi_set) < 0.03);
  CHECK(std::abs(phi_heavy - phi_set) < 0.03);
}
