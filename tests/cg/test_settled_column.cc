// Coarse graining of a settled DEM column (thesis Fig. 3.3–3.4: CG of a
// settled column gives the hydrostatic σ_zz): ~600 frictional
// polydisperse spheres poured under gravity into a box periodic in x and y
// over a flat bottom wall, run until the kinetic energy has decayed, then
// coarse-grained with a Gaussian z-profile. Two checks:
//
//  (a) σ_zz(z) = g ∫_z^∞ ρ(z') dz' with the CG density itself. In static
//      equilibrium the contact forces on each sphere carry its weight, and
//      the profile CG (exact branch integral) turns that into this identity
//      pointwise, walls and layering included: what is left is the residual
//      acceleration of a not quite static packing.
//  (b) the thesis' hydrostatic line σ_zz = ρ_p φ g (h − z) with the measured
//      bulk φ and the free surface h where φ falls to φ/2, in the bulk only:
//      at least 4 d above the wall (the flat wall layers the packing: φ
//      oscillates over ~3 d, thesis Fig. 5.5b excludes ~5 d) and at least
//      3 d below the surface (the loose top layers and the surface smeared
//      over ±3w are not a uniform φ).
#include <granular/calibration/dem_snapshot.h>
#include <granular/cg/coarse_grainer.h>
#include <granular/dem/system.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace granular;
using dem::Vector3;

namespace
{
  constexpr double d = 5e-3, rho_p = 2500, g = 9.81;
  constexpr int    n_side = 5, n_layers = 24; // 600 spheres

  struct SettledColumn
  {
    dem::DemSystem sys;
    double         kinetic_ratio = 0; ///< KE / (N m g d) at the end
    double         settle_time   = 0; ///< [s]
  };

  SettledColumn settle()
  {
    const double L = 6.0 * d;
    dem::Domain  box;
    box.lo       = Vector3(0, 0, 0);
    box.hi       = Vector3(L, L, 40.0 * d);
    box.periodic = {{true, true, false}};
    // Soft LSD so that the automatic dt (0.1 of the contact time) is long: k_n/(P d) ~ 380 at the
    // bottom (P ~ 1 kPa), overlaps ~ 0.3 % of d, still a rigid-grain packing.
    // e = 0.3 settles quickly; μ_p = 0.5 as thesis Table 2.1.
    const dem::Material   material{rho_p, 5e7, 0.3, 0.3, 0.5};
    dem::SpringCoefficients springs;
    springs.k_n = 2e3;
    springs.k_t = 2.0 / 7.0 * springs.k_n;
    dem::DemSystemOptions settings;
    settings.gravity            = Vector3(0, 0, -g);
    settings.time_step_fraction = 0.1;
    settings.skin               = 0.2 * d;
    dem::DemSystem sys(box, {material}, springs, {"hooke", "restitution", "linear_history", "coulomb"},
                       settings);
    dem::PlaneWall floor;
    floor.point  = Vector3(0, 0, 0);
    floor.normal = Vector3::UnitZ();
    sys.add_wall(floor);

    std::mt19937_64                        rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double                           a = L / n_side; // 1.2 d > d_max = 1.1 d
    for (int k = 0; k < n_layers; ++k)
      for (int i = 0; i < n_side; ++i)
        for (int j = 0; j < n_side; ++j)
          {
            const double r = 0.5 * d * (1.0 + 0.1 * u(rng)); // thesis ±0.1 d
            sys.add_particle(0, r, Vector3((i + 0.5 + 0.1 * u(rng)) * a, (j + 0.5 + 0.1 * u(rng)) * a,
                                           0.6 * d + k * 1.2 * d),
                             0.05 * Vector3(u(rng), u(rng), u(rng)));
          }

    // Settle with a background drag −β m v (LIGGGHTS `fix viscous`), which
    // removes the slow creep of a frictional packing but exerts no force at
    // rest; run in chunks of 0.02 s until KE/(N m g d) < 1e-10, then switch
    // the drag off and let the bare packing run 0.05 s more: the state
    // coarse-grained is a static packing under gravity and contacts alone.
    const double beta = 30.0; // [1/s]: terminal speed g/β = 0.33 m/s while pouring
    sys.set_external_force([beta](const dem::ParticleSet &ps, std::size_t i, double) {
      return Vector3(-beta * ps.mass[i] * ps.v[i]);
    });
    const double m     = rho_p * M_PI / 6.0 * d * d * d;
    const double scale = double(sys.particles().size()) * m * g * d;
    const auto   chunk = std::size_t(std::ceil(0.02 / sys.time_step()));
    // Translational KE only: a rattler without contacts keeps its spin
    // forever (the drag acts on v, nothing damps ω), and exerts no force.
    auto ke = [&] { return sys.energy().kinetic / scale; };
    while (sys.time() < 4.0)
      {
        sys.run(chunk);
        if (sys.time() > 0.4 && ke() < 1e-10)
          break;
      }
    sys.set_external_force(nullptr);
    sys.run(std::size_t(std::ceil(0.05 / sys.time_step())));
    const double ratio = ke();
    return {std::move(sys), ratio, sys.time()};
  }
} // namespace

TEST_CASE("settled DEM column: CG sigma_zz is hydrostatic", "[cg][dem][column]")
{
  // Catch runs the test case once per SECTION: settle only once.
  static const SettledColumn col = settle();
  const auto                &sys = col.sys;
  INFO("settled after " << col.settle_time << " s, KE/(N m g d) = " << col.kinetic_ratio);
  REQUIRE(col.kinetic_ratio < 1e-9);
  REQUIRE(sys.lost_particles().empty());

  const cg::Snapshot snap = calibration::dem_snapshot(sys);
  double             z_max = 0;
  for (const auto &p : snap.particles)
    z_max = std::max(z_max, p.position.z());

  // Gaussian of standard deviation w = 0.5 d (the thesis' w_c = d is the
  // Heaviside radius); points every 0.02 d so that the trapezoid integral
  // of ρ is exact to ~1e-5 of the weight.
  cg::CoarseGrainingOptions o;
  o.kernel = cg::KernelType::gaussian;
  o.width  = 0.5 * d;
  const int               n = 1 + int(std::round((z_max + 3.0 * d) / (0.02 * d)));
  const cg::CoarseGrainer grainer(o, cg::EvaluationSet::profile(2, 0.0, z_max + 3.0 * d, n));
  const auto              f = grainer.evaluate(snap);
  const auto             &pts = grainer.evaluation_set().points;
  std::vector<double>     z(f.size()), szz(f.size()), weight(f.size(), 0.0);
  for (std::size_t k = 0; k < f.size(); ++k)
    {
      z[k]   = pts[k].z();
      szz[k] = f[k].stress()(2, 2);
    }
  // weight(z) = g ∫_z^top ρ dz' (trapezoid from the top; ρ = 0 beyond z_max + 1.5 w).
  for (std::size_t k = f.size() - 1; k-- > 0;)
    weight[k] = weight[k + 1] + 0.5 * g * (f[k].density + f[k + 1].density) * (z[k + 1] - z[k]);

  SECTION("(a) sigma_zz = g * integral of the CG density from the top")
  {
    // Above 2 d: no wall contact branch (they end at z = 0, centres < 0.6 d)
    // reaches there with the 3w = 1.5 d cut-off. Errors relative to the
    // total weight per area, σ_zz at the bottom.
    const double W   = weight[std::size_t(std::round(2.0 / 0.02))];
    double       err = 0;
    for (std::size_t k = 0; k < f.size(); ++k)
      if (z[k] >= 2.0 * d)
        err = std::max(err, std::abs(szz[k] - weight[k]) / W);
    INFO("max |sigma_zz - g int rho| / W = " << err);
    // Measured 1.1e-5 (KE < 1e-10 N m g d; trapezoid 0.02 d). A missing wall
    // or glued contact, a wrong branch sign or factor, or forces of a
    // packing still moving give errors of O(1e-2) or more.
    CHECK(err < 1e-4);
  }

  SECTION("(b) sigma_zz = rho_p phi g (h - z) in the bulk")
  {
    // Bulk φ over a first zone guessed from the mass, then the surface h
    // where φ falls (from above) through φ_b / 2, then the final zone.
    double total_mass = 0;
    for (const auto &p : snap.particles)
      total_mass += p.mass;
    const double area = std::pow(6.0 * d, 2);
    double       h    = total_mass / (rho_p * 0.6 * area), phi_b = 0.6;
    for (int it = 0; it < 3; ++it)
      {
        double sum = 0;
        int    cnt = 0;
        for (std::size_t k = 0; k < f.size(); ++k)
          if (z[k] >= 4.0 * d && z[k] <= h - 3.0 * d)
            {
              sum += f[k].solid_fraction;
              ++cnt;
            }
        REQUIRE(cnt > 50);
        phi_b = sum / cnt;
        for (std::size_t k = f.size() - 1; k > 0; --k)
          if (f[k - 1].solid_fraction >= 0.5 * phi_b && f[k].solid_fraction < 0.5 * phi_b)
            {
              const double t = (0.5 * phi_b - f[k - 1].solid_fraction) /
                               (f[k].solid_fraction - f[k - 1].solid_fraction);
              h = z[k - 1] + t * (z[k] - z[k - 1]);
              break;
            }
      }
    INFO("bulk phi = " << phi_b << ", free surface h = " << h / d << " d");
    // Poured frictional spheres (μ_p = 0.5) settle loose: random loose
    // packing, φ ≈ 0.55–0.60 (Silbert et al. 2002; Onoda & Liniger 1990);
    // the thesis' flowing bed has 0.55.
    CHECK(phi_b > 0.55);
    CHECK(phi_b < 0.62);
    CHECK(h / d > 12.0);

    double err = 0;
    for (std::size_t k = 0; k < f.size(); ++k)
      if (z[k] >= 4.0 * d && z[k] <= h - 3.0 * d)
        {
          const double hydro = rho_p * phi_b * g * (h - z[k]);
          err                = std::max(err, std::abs(szz[k] - hydro) / hydro);
        }
    INFO("max relative deviation from rho_p phi g (h - z) = " << err);
    // Tolerance 5 %: σ_zz integrates φ from the surface, so the local
    // fluctuations of φ (± a few % over a kernel width in a 6 d × 6 d
    // column) and the asymmetry of the surface layer (which moves the
    // effective h by ~0.1 d against 3 d of depth) enter at the percent
    // level; measured 0.61 % (bulk φ = 0.576, h = 15.4 d). A wrong density, g, sign or an unbalanced
    // packing misses by far more.
    CHECK(err < 0.05);

    // Thesis Fig. 3.4: the normal stresses are close to isotropic; here the
    // horizontal ones are smaller than σ_zz (a Janssen-like K < 1 of a poured
    // packing). Only a sanity band; measured 0.85.
    double kx = 0;
    int    cnt = 0;
    for (std::size_t k = 0; k < f.size(); ++k)
      if (z[k] >= 4.0 * d && z[k] <= h - 3.0 * d)
        {
          kx += f[k].stress()(0, 0) / szz[k];
          ++cnt;
        }
    kx /= cnt;
    INFO("mean sigma_xx / sigma_zz = " << kx);
    CHECK(kx > 0.2);
    CHECK(kx < 1.2);
  }
}
