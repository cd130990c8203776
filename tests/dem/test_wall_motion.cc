// A vibrated container (WallMotion, wall_motion.h): every wall moves by
// z_f(t) = A sin(ω t), and the contacts see the wall velocity.
//
// The reference is the linear contact (Hooke k, restitution damping
// c = 2 ζ sqrt(k m), ζ = −ln e / sqrt(ln² e + π²)) of a sphere on the
// vibrated floor. In the floor's frame the gap u = z − z_f − r (u = −δ < 0
// in contact) obeys m ü + c u̇ + k u = −m g + m A ω² sin ω t, whose periodic
// solution is
//   u(t) = −δ0 + δ0 Γ [(1 − s²) sin ω t − 2 ζ s cos ω t] / D,
//   δ0 = m g / k, Γ = A ω² / g, s = ω/ω0, ω0² = k/m, D = (1 − s²)² + (2 ζ s)².
// The sphere starts on that solution (u(0), u̇(0)), so there is no transient.
// If the dashpot saw the sphere's absolute velocity instead of the velocity
// relative to the floor, u would be off by c A ω / k = 2 ζ s A = 24 δ0 Γ s
// here: far outside the tolerances below.
#include "dem_test_setup.h"

#include <granular/core/errors.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

using namespace granular::dem;
using namespace granular::dem::testing;

namespace
{
  constexpr double r = 2.5e-3, rho = 2500, g = 9.81, k = 1e4, e = 0.5, f = 25;

  struct VibratedSphere
  {
    double m      = rho * 4.0 / 3.0 * M_PI * r * r * r;
    double omega  = 2 * M_PI * f;
    double omega0 = std::sqrt(k / m);
    double zeta   = -std::log(e) / std::sqrt(std::log(e) * std::log(e) + M_PI * M_PI);
    double s      = omega / omega0;
    double D      = (1 - s * s) * (1 - s * s) + 4 * zeta * zeta * s * s;
    double delta0 = m * g / k;
    double gamma;
    WallMotion motion;

    explicit VibratedSphere(double Gamma)
      : gamma(Gamma)
      , motion(WallMotion::with_peak_acceleration(Gamma, g, f))
    {}

    /// The periodic solution u(t) (gap, negative in contact) and its rate.
    double gap(double t) const
    {
      const double wt = omega * t;
      return -delta0 + delta0 * gamma * ((1 - s * s) * std::sin(wt) - 2 * zeta * s * std::cos(wt)) / D;
    }
    double gap_rate(double t) const
    {
      const double wt = omega * t;
      return delta0 * gamma * omega * ((1 - s * s) * std::cos(wt) + 2 * zeta * s * std::sin(wt)) / D;
    }

    /// Floor at z = 0, lid at z = 5 cm and a side wall at x = 0 (all moving
    /// with the container), one sphere on the periodic solution at t = 0.
    DemSystem system() const
    {
      Domain d;
      d.lo       = Vector3(-0.01, 0, -0.01);
      d.hi       = Vector3(0.02, 0.02, 0.06);
      d.periodic = {{false, true, false}};
      SpringCoefficients springs;
      springs.k_n = k;
      DemSystem sys(d, {Material{rho, 5e7, 0.3, e, 0.5}}, springs, lsd(), DemSystemOptions{});
      PlaneWall floor, lid, side;
      lid.point   = Vector3(0, 0, 0.05);
      lid.normal  = -Vector3::UnitZ();
      side.normal = Vector3::UnitX();
      for (const PlaneWall &w : {floor, lid, side})
        sys.add_wall(w);
      sys.set_wall_motion(motion);
      sys.add_particle(0, r, Vector3(0.01, 0.01, r + gap(0.0)),
                       motion.velocity(0.0) + Vector3(0, 0, gap_rate(0.0)));
      return sys;
    }
  };
} // namespace

TEST_CASE("WallMotion: sinusoidal offset, velocity, acceleration and peak acceleration",
          "[dem][walls][wall_motion]")
{
  const WallMotion none;
  CHECK(!none.moving());
  CHECK(none.offset(0.3) == Vector3::Zero());
  CHECK(none.velocity(0.3) == Vector3::Zero());
  const WallMotion m = WallMotion::with_peak_acceleration(2.0, g, f);
  const double     w = 2 * M_PI * f, t = 0.0137, h = 1e-7;
  CHECK(m.amplitude == Approx(2.0 * g / (w * w)).epsilon(1e-15));
  CHECK(m.peak_acceleration() == Approx(2.0 * g).epsilon(1e-14));
  CHECK(m.offset(t).z() == Approx(m.amplitude * std::sin(w * t)).epsilon(1e-14));
  // Central differences: errors ~ h² ω³ A / 6, far below 1e-6 relative.
  CHECK(m.velocity(t).z() == Approx((m.offset(t + h).z() - m.offset(t - h).z()) / (2 * h)).epsilon(1e-6));
  CHECK(m.acceleration(t).z() ==
        Approx((m.velocity(t + h).z() - m.velocity(t - h).z()) / (2 * h)).epsilon(1e-6));
}

TEST_CASE("A sphere on a floor vibrated at Gamma = 0.5 stays in contact and rides it",
          "[dem][walls][wall_motion]")
{
  const VibratedSphere ref(0.5);
  DemSystem            sys = ref.system();
  double worst_riding = 0, worst_linear = 0, min_overlap = 1;
  while (sys.time() < 2.0 / f) // two periods
    {
      sys.step();
      const double t = sys.time(), z = sys.particles().x[0].z();
      const double z_floor = ref.motion.offset(t).z();
      worst_riding = std::max(worst_riding, std::abs(z - z_floor - r));
      worst_linear = std::max(worst_linear, std::abs(z - z_floor - r - ref.gap(t)));
      min_overlap  = std::min(min_overlap, r - (z - z_floor));
    }
  const double dynamic = ref.delta0 * ref.gamma; // amplitude of the overlap's variation
  INFO("delta0 = " << ref.delta0 << " m, delta0 Gamma = " << dynamic << " m, s = " << ref.s
                   << ", dt = " << sys.time_step() << " s; riding within " << worst_riding
                   << " m, linear solution within " << worst_linear << " m, min overlap "
                   << min_overlap << " m");
  // Never leaves the floor: the overlap stays near δ0 (1 − Γ) > 0 at its smallest.
  CHECK(min_overlap > 0.9 * ref.delta0 * (1 - ref.gamma));
  // It rides the floor: z − z_f − r stays within the static overlap plus its
  // dynamic variation, δ0 (1 + Γ), with 1 % for the damping lag (2 ζ s = 0.9 %).
  CHECK(worst_riding < 1.01 * ref.delta0 * (1 + ref.gamma));
  // And follows the forced-oscillator solution to 1e-3 of δ0 Γ: velocity
  // Verlet's error is O((ω0 dt)²) = 2e-3 of the oscillating part, which the
  // forcing (s² = 4e-4) hardly excites. Had the walls' velocity been taken at
  // t instead of at the half step of the particle velocities, the dashpot
  // would see a spurious c A ω² dt/2, an offset of ζ Γ g dt/ω0 = 1 % of δ0 Γ.
  CHECK(worst_linear < 1e-3 * dynamic);
  // Observables see the displaced floor: contact point in the middle of the overlap.
  const auto contacts = sys.contacts();
  REQUIRE(contacts.size() == 1);
  CHECK(contacts[0].id2 == -1);
  const double overlap = r - (sys.particles().x[0].z() - ref.motion.offset(sys.time()).z());
  CHECK(contacts[0].point.z() == Approx(ref.motion.offset(sys.time()).z() - 0.5 * overlap).epsilon(1e-9));
  CHECK(contacts[0].force.z() == Approx(k * overlap + 0.0).epsilon(0.05)); // spring ± dashpot
}

TEST_CASE("A sphere on a floor vibrated at Gamma = 2 takes off at sin(omega t) = 1/Gamma",
          "[dem][walls][wall_motion]")
{
  const VibratedSphere ref(2.0);
  DemSystem            sys = ref.system();
  const double         dt  = sys.time_step();
  // First step at which the sphere has left the floor (zero overlap).
  double t_off = -1;
  while (sys.time() < 0.5 / f && t_off < 0)
    {
      sys.step();
      if (sys.particles().x[0].z() - ref.motion.offset(sys.time()).z() >= r)
        t_off = sys.time();
    }
  REQUIRE(t_off > 0);
  // The linear solution's take-off: first zero of u(t), by bisection on the
  // first quarter period (u < 0 at 0, > 0 at T/4 for Γ = 2).
  double a = 0, b = 0.25 / f;
  for (int it = 0; it < 100; ++it)
    (ref.gap(0.5 * (a + b)) < 0 ? a : b) = 0.5 * (a + b);
  const double t_linear = 0.5 * (a + b);
  // The rigid-grain answer: the floor's acceleration −A ω² sin ω t reaches −g.
  const double phase_analytic = std::asin(1.0 / ref.gamma);
  const double phase_off      = ref.omega * t_off;
  INFO("t_off = " << t_off << " s, linear solution " << t_linear << " s, dt = " << dt
                  << " s; phase " << phase_off << " rad, asin(1/Gamma) = " << phase_analytic
                  << " rad, contact lag 2 zeta s = " << 2 * ref.zeta * ref.s << " rad");
  // "To the time step": the DEM follows the linear solution to ~1e-12 m (see
  // above), i.e. its zero to ~1e-8 s, so the first step past it is within dt.
  CHECK(t_off >= t_linear - 0.01 * dt);
  CHECK(t_off <= t_linear + dt);
  // Against sin ω t = 1/Γ: a finite contact lags by 2 ζ s (the phase of the
  // damped contact oscillator, s = ω/ω0 the ratio of the contact-time scale
  // 1/ω0 to that of the vibration) less s² tan(asin 1/Γ); the detection adds
  // up to ω dt. So the rigid answer holds to 2 ζ s + ω dt, and the lag is there.
  const double lag = 2 * ref.zeta * ref.s - ref.s * ref.s * std::tan(phase_analytic);
  CHECK(phase_off - phase_analytic > 0.0);
  CHECK(phase_off - phase_analytic < 2 * ref.zeta * ref.s + ref.omega * dt);
  CHECK(std::abs(phase_off - phase_analytic - lag) < ref.omega * dt);
}

TEST_CASE("The container motion survives a checkpoint; bad motions are InputErrors",
          "[dem][walls][wall_motion]")
{
  const VibratedSphere ref(2.0);
  DemSystem            a = ref.system(), b = ref.system();
  a.run(400);
  const std::filesystem::path file =
    std::filesystem::temp_directory_path() / "granular_test_wall_motion.ckp";
  a.save_checkpoint(file);
  DemSystem c = ref.system();
  c.set_wall_motion(WallMotion{}); // replaced by the file's
  c.load_checkpoint(file);
  std::filesystem::remove(file);
  CHECK(c.wall_motion().moving());
  CHECK(c.wall_motion().amplitude == ref.motion.amplitude);
  a.run(400);
  c.run(400);
  b.run(800);
  CHECK(c.particles().x[0] == a.particles().x[0]);
  CHECK(b.particles().x[0] == a.particles().x[0]);
  CHECK(c.particles().v[0] == a.particles().v[0]);

  CHECK_THROWS_AS(a.set_wall_motion(WallMotion::sinusoidal(-1e-3, 10)), granular::InputError);
  CHECK_THROWS_AS(a.set_wall_motion(WallMotion::sinusoidal(1e-3, NAN)), granular::InputError);
  CHECK_THROWS_AS(a.set_wall_motion(WallMotion::sinusoidal(1e-3, 10, Vector3::Zero())),
                  granular::InputError);
  DemSystemOptions two_d;
  two_d.dimension = 2;
  two_d.gravity   = Vector3(0, -g, 0);
  Domain d;
  d.lo = Vector3(0, 0, -0.01);
  d.hi = Vector3(0.1, 0.1, 0.01);
  DemSystem plane(d, {Material{}}, SpringCoefficients{}, lsd(), two_d);
  CHECK_THROWS_AS(plane.set_wall_motion(WallMotion::sinusoidal(1e-3, 10, Vector3::UnitZ())),
                  granular::InputError);
  plane.set_wall_motion(WallMotion::sinusoidal(1e-3, 10, Vector3(0, 2, 0)));
  CHECK(plane.wall_motion().direction == Vector3::UnitY());
}
