// Lees–Edwards periodic shear (domain.h; LAMMPS fix deform remap v
// convention): the image of the box at +L_z is displaced by +Δ along x and
// moves with +U = γ̇ L_z. Checks: the jump of a particle crossing the z faces;
// a pair in contact across the sheared faces feels exactly the force of the
// same pair in the bulk; a dense frictional assembly develops the linear mean
// profile u_x = γ̇ (z − L_z/2), independently of the thread count.
#include "dem_test_setup.h"

#include <granular/dem/neighbor_list.h>
#include <granular/dem/sheared_assembly.h>

#include <granular/core/errors.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <set>
#include <utility>

using namespace granular::dem;

namespace
{
  Domain sheared_box(double L)
  {
    Domain d;
    d.lo       = Vector3::Zero();
    d.hi       = Vector3::Constant(L);
    d.periodic = {{true, true, true}};
    return d;
  }

  DemSystemOptions sheared_settings(double shear_rate)
  {
    DemSystemOptions s;
    s.gravity      = Vector3::Zero();
    s.lees_edwards = true;
    s.shear_rate   = shear_rate;
    return s;
  }
} // namespace

TEST_CASE("A particle crossing a sheared face jumps by -+Delta in x and -+U in v_x", "[dem][lees-edwards]")
{
  const double L = 0.03, rate = 50.0, U = rate * L, dt = 1e-4; // U = 1.5 m/s, U dt = 0.15 mm
  DemSystemOptions  set = sheared_settings(rate);
  set.time_step    = dt;
  set.max_speed    = 1e3; // the crossings below pile up ±U on v_x
  DemSystem sys(sheared_box(L), {Material{}}, SpringCoefficients{}, {}, set);
  // Particle 0 leaves through the top face at step 6 (z0 + 6 dt v_z = L + 0.25 mm),
  // particle 1 through the bottom face at step 5 (z0 − 5 dt v_z = −0.25 mm).
  // They are 10 mm apart in y: never in contact.
  const Vector3 x0(0.02, 0.01, L - 0.00275), v0(0.1, 0, 5.0);
  const Vector3 x1(0.005, 0.02, 0.00225), v1(-0.2, 0, -5.0);
  sys.add_particle(0, 2.5e-3, x0, v0);
  sys.add_particle(0, 2.5e-3, x1, v1);
  const auto &p = sys.particles();
  sys.run(5);
  // Δ at the crossing is the offset of the images at the end of that step.
  const double delta5 = 5 * U * dt;
  CHECK(sys.domain().shear.offset == Approx(delta5).margin(1e-17));
  CHECK(p.x[1].z() == Approx(x1.z() + 5 * dt * v1.z() + L).margin(1e-17));
  CHECK(p.x[1].x() == Approx(x1.x() + 5 * dt * v1.x() + delta5).margin(1e-17));
  CHECK(p.v[1].x() == Approx(v1.x() + U).margin(1e-15));
  CHECK(p.v[1].z() == v1.z());
  CHECK(p.x[0].z() == Approx(x0.z() + 5 * dt * v0.z()).margin(1e-17)); // not yet across
  CHECK(p.v[0].x() == v0.x());
  sys.step();
  const double delta6 = 6 * U * dt;
  CHECK(p.x[0].z() == Approx(x0.z() + 6 * dt * v0.z() - L).margin(1e-17));
  CHECK(p.x[0].x() == Approx(x0.x() + 6 * dt * v0.x() - delta6).margin(1e-17));
  CHECK(p.v[0].x() == Approx(v0.x() - U).margin(1e-15));
  // Particle 1 now moves with its remapped velocity.
  CHECK(p.x[1].x() == Approx(x1.x() + 5 * dt * v1.x() + delta5 + dt * (v1.x() + U)).margin(1e-17));
  // Δ(t) = U t mod L_x, accumulated step by step (round-off ~ n eps L).
  sys.run(300);
  CHECK(sys.domain().shear.offset == Approx(std::fmod(U * sys.time(), L)).margin(1e-14));
  CHECK(sys.domain().shear.offset < L);
}

TEST_CASE("Lees-Edwards needs periodic shear and gradient directions", "[dem][lees-edwards]")
{
  Domain d = sheared_box(0.03);
  d.periodic[2] = false;
  CHECK_THROWS_AS(DemSystem(d, {Material{}}, SpringCoefficients{}, {}, sheared_settings(1.0)),
                  granular::InputError);
  DemSystemOptions same = sheared_settings(1.0);
  same.gradient_direction = 0;
  CHECK_THROWS_AS(DemSystem(sheared_box(0.03), {Material{}}, SpringCoefficients{}, {}, same),
                  granular::InputError);
  DemSystem plain(sheared_box(0.03), {Material{}}, SpringCoefficients{}, {}, DemSystemOptions{});
  CHECK_THROWS_AS(plain.set_shear_rate(1.0), granular::InputError);
}

TEST_CASE("A pair in contact across the sheared faces feels the force of the same pair in the bulk", "[dem][lees-edwards]")
{
  const double L = 0.03, rate = 30.0, U = rate * L, r = 2.5e-3;
  // Hertz + Mindlin + Coulomb (defaults: e = 0.88, μ = 0.5): a frictional,
  // damped, oblique collision with spin, so every term of the law is used.
  DemSystem sys(sheared_box(L), {Material{}}, SpringCoefficients{}, {}, sheared_settings(rate));
  const Vector3 n(0.48, 0.36, 0.8);                          // unit, from j to i
  const Vector3 t_hat = Vector3(0, 0.8, -0.36).normalized(); // ⊥ n
  const Vector3 d_ij  = (2 * r + 1e-5) * n;
  const Vector3 w     = -0.3 * n + 0.2 * t_hat; // v_i − v_j
  const Vector3 omega_i(50, -30, 20), omega_j(-10, 40, 0);
  const Vector3 v_j(0, 0, 0.3);
  // Pair A in the bulk.
  const Vector3 xa(0.012, 0.006, 0.012);
  sys.add_particle(0, r, xa + d_ij, v_j + w, omega_i); // 0 = i_A
  sys.add_particle(0, r, xa, v_j, omega_j);            // 1 = j_A
  // Pair B: j just below the top face (it crosses it during the contact);
  // i is the particle whose upper image (x + L e_z + Δ e_x, v + U e_x) sits at
  // x_j + d_ij with velocity v_j + w. At t = 0, Δ = 0.
  const Vector3 xb(0.02, 0.021, L - 3e-5);
  sys.add_particle(0, r, xb + d_ij - Vector3(0, 0, L), v_j + w - Vector3(U, 0, 0), omega_i); // 2 = i_B
  sys.add_particle(0, r, xb, v_j, omega_j);                                                  // 3 = j_B
  const auto &p = sys.particles();
  double f_max = 0, df_max = 0, dt_max = 0, t_contact = 0;
  bool   crossed_in_contact = false;
  for (int s = 0; s < 150; ++s)
    {
      sys.step();
      f_max  = std::max(f_max, p.force[0].norm());
      df_max = std::max({df_max, (p.force[0] - p.force[2]).norm(), (p.force[1] - p.force[3]).norm()});
      dt_max = std::max({dt_max, (p.torque[0] - p.torque[2]).norm(), (p.torque[1] - p.torque[3]).norm()});
      if (p.force[0].norm() > 0)
        {
          t_contact += sys.time_step();
          crossed_in_contact = crossed_in_contact || p.x[3].z() < 0.5 * L;
        }
    }
  INFO("max |F| = " << f_max << " N, max |F_A - F_B| = " << df_max << " N, torque diff "
                    << dt_max << " N m, contact time " << t_contact << " s");
  CHECK(f_max > 0.1);               // a real collision ...
  CHECK(crossed_in_contact);        // ... during which j_B crossed the top face
  CHECK(p.force[0].norm() == 0.0);  // and which is over
  // The two pairs differ only by the L_z and Δ shifts in the separation:
  // round-off of ~eps x 0.03 m on overlaps of ~1e-5 m, i.e. ~1e-12 relative.
  // Measured 1.9e-13 N of 0.255 N (7.5e-13); tolerance 1e-9 of the peak force
  // (torques: times r; measured 3.7e-16 N m).
  CHECK(df_max <= 1e-9 * f_max);
  CHECK(dt_max <= 1e-9 * f_max * r);
  // The relative motion after the collision is the same too (j_B has crossed:
  // both particles of pair B are now near the bottom face, image 0).
  int image = 2;
  sys.domain().minimum_image(p.x[2] - p.x[3], image);
  const Vector3 rel_a = p.v[0] - p.v[1];
  const Vector3 rel_b = p.v[2] + image * Vector3(U, 0, 0) - p.v[3];
  CHECK(image == 0);
  CHECK((rel_a - rel_b).norm() <= 1e-9 * rel_a.norm());
}


TEST_CASE("A sheared dense assembly keeps u_x = rate (z - L/2)", "[dem][lees-edwards]")
{
  const double rate = 20.0; // U = rate L = 0.63 m/s
  double       L;
  DemSystem    sys = sheared_assembly(rate, 2, L, true);
  const auto  &p   = sys.particles();
  const double U   = rate * L;
  sys.run(std::size_t(0.5 / rate / sys.time_step())); // strain 0.5: the random start heats up
  // Mean profile over strain 0.5 .. 2.5 in 4 slabs, sampled every 20 steps.
  const int           n_bins = 4;
  std::vector<double> u_sum(n_bins, 0.0), z_sum(n_bins, 0.0), count(n_bins, 0.0);
  double              szz = 0, szu = 0, sz = 0, su = 0, n = 0, t_kin = 0;
  while (rate * sys.time() < 2.5)
    {
      sys.run(20);
      for (std::size_t i = 0; i < p.size(); ++i)
        {
          const double z = p.x[i].z() - 0.5 * L, ux = p.v[i].x();
          const int    b = std::min(n_bins - 1, int(p.x[i].z() / L * n_bins));
          u_sum[b] += ux;
          z_sum[b] += z;
          count[b] += 1;
          szz += z * z;
          szu += z * ux;
          sz += z;
          su += ux;
          n += 1;
          t_kin += std::pow(p.v[i].y(), 2) + std::pow(p.v[i].z(), 2);
        }
    }
  const double slope  = (szu - sz * su / n) / (szz - sz * sz / n);
  const double u_mean = su / n;
  double       worst  = 0; // largest slab deviation from the line, in units of U
  for (int b = 0; b < n_bins; ++b)
    worst = std::max(worst, std::abs(u_sum[b] / count[b] - u_mean - rate * z_sum[b] / count[b]) / U);
  const double v_fluct = std::sqrt(t_kin / n / 2); // rms of v_y, v_z
  INFO("slope / rate = " << slope / rate << ", slab deviation " << worst << " U, mean u "
                         << u_mean / U << " U, rms v_y,z " << v_fluct << " m/s, "
                         << sys.n_neighbor_builds() << " list builds in " << sys.step_count() << " steps");
  // Least-squares slope of u_x(z) over all samples. In a 6.3 d box the
  // profile fluctuates (transient bands, including across the sheared faces):
  // over windows of 0.5 strain the slope varied by ±8 %; over this window of
  // 2 strain units it is within 15 % of the imposed rate, the slab means
  // within 0.1 U of the line (measured: see INFO).
  CHECK(slope == Approx(rate).epsilon(0.15));
  CHECK(worst < 0.1);
  // The shear heats the flow: the velocity fluctuations are of order rate d.
  CHECK(v_fluct > 0.1 * rate * 5e-3);
}

TEST_CASE("Lees-Edwards runs are independent of the thread count", "[dem][lees-edwards][threads]")
{
  double    L;
  DemSystem one = sheared_assembly(200.0, 1, L, true), two = sheared_assembly(200.0, 2, L, true);
  // At 10x the rate Δ sweeps the box once in 3000 steps: many crossings, list rebuilds.
  one.run(3000);
  two.run(3000);
  double dx = 0, dv = 0;
  for (std::size_t i = 0; i < one.particles().size(); ++i)
    {
      dx = std::max(dx, (one.particles().x[i] - two.particles().x[i]).norm());
      dv = std::max(dv, (one.particles().v[i] - two.particles().v[i]).norm());
    }
  CHECK(one.domain().shear.offset == two.domain().shear.offset);
  CHECK(dx == 0.0);
  CHECK(dv == 0.0);
  CHECK(one.n_neighbor_builds() > 20);
}

TEST_CASE("Sheared minimum image and linked cells equal brute force over all images", "[dem][lees-edwards][neighbors]")
{
  std::mt19937                           rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Lengths in cutoffs (6 mm): 2.1, 3.5, 8 cells along x; 2.1 and 5 along z.
  for (const double Lx : {0.0126, 0.021, 0.048})
    for (const double Lz : {0.0126, 0.03})
      for (const double f : {0.0, 0.37, 0.999})
        {
          Domain d;
          d.hi           = Vector3(Lx, 0.024, Lz);
          d.periodic     = {{true, true, true}};
          d.shear.active = true;
          d.shear.offset = f * Lx;
          ParticleSet p;
          for (int i = 0; i < 200; ++i)
            p.add(i + 1, 0, 2.5e-3 * (0.9 + 0.1 * u(rng)), 1.0,
                  Vector3(Lx * u(rng), 0.024 * u(rng), Lz * u(rng)));
          NeighborList list(1e-3);
          list.build(p, d);
          std::set<std::pair<std::uint32_t, std::uint32_t>> brute, cells;
          double worst = 0;
          for (std::uint32_t i = 0; i < p.size(); ++i)
            for (std::uint32_t j = i + 1; j < p.size(); ++j)
              {
                // Every image x_j + n (L_z e_z + Δ e_x) + m L_x e_x + k L_y e_y.
                double best = 1e300;
                for (int n = -1; n <= 1; ++n)
                  for (int m = -3; m <= 3; ++m)
                    for (int k = -1; k <= 1; ++k)
                      best = std::min(best, (p.x[i] - p.x[j] -
                                             Vector3(n * d.shear.offset + m * Lx, k * 0.024, n * Lz))
                                              .norm());
                // Within half the shortest length the nearest image is unique and
                // minimum_image must find it (beyond, it picks the nearest z layer
                // first, which need not be the nearest image: never a contact).
                if (best < 0.5 * std::min(Lx, Lz))
                  worst = std::max(worst, std::abs(d.minimum_image(p.x[i] - p.x[j]).norm() - best));
                const double reach = p.radius[i] + p.radius[j] + 1e-3;
                if (best < reach)
                  brute.insert({i, j});
              }
          for (const auto &pair : list.pairs)
            cells.insert({pair.i, pair.j});
          INFO("Lx " << Lx << ", Lz " << Lz << ", offset " << f << " Lx: " << brute.size() << " pairs");
          CHECK(worst < 1e-15); // the minimum image is the nearest of all images
          CHECK(list.pairs.size() == cells.size());
          CHECK(cells == brute);
          CHECK(brute.size() > 20);
        }
}

TEST_CASE("The sheared Verlet list misses no contact", "[dem][lees-edwards][neighbors]")
{
  // At γ̇ = 200 /s the images slide by one skin (0.5 mm) in 16 steps, so the
  // offset terms of the rebuild criterion dominate; every 5 steps the contacts
  // the list found are compared with all overlapping pairs (brute force).
  double      L;
  DemSystem   sys = sheared_assembly(200.0, 2, L, true);
  const auto &p   = sys.particles();
  std::size_t checked = 0, missed = 0;
  for (int s = 0; s < 300; ++s)
    {
      sys.run(5);
      std::size_t overlapping = 0;
      for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j)
          {
            const double reach = p.radius[i] + p.radius[j];
            overlapping += sys.domain().minimum_image(p.x[i] - p.x[j]).squaredNorm() < reach * reach;
          }
      const std::size_t listed = sys.contacts().size();
      missed += overlapping - listed;
      checked += overlapping;
    }
  INFO(checked << " contacts checked, " << sys.n_neighbor_builds() << " builds in "
               << sys.step_count() << " steps");
  CHECK(checked > 1000);
  CHECK(missed == 0);
}
