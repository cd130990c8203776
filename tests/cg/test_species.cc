// Per-species solid fractions (CoarseGrainingOptions::species_types): each
// particle adds the same V_i G to its type's φ_s as to φ, so Σ_s φ_s = φ up
// to the order of the additions (round-off, ~1e-16 relative), for every
// kernel and evaluation mode; and a lattice of two species in two halves has
// φ_s = the lattice's φ and heavy fraction 1 or 0 in the bulk of each half.
#include <granular/cg/coarse_grainer.h>
#include <granular/cg/time_average.h>
#include <granular/core/errors.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace granular::cg;
using Eigen::Vector3d;

namespace
{
  constexpr double pi = 3.14159265358979323846;
  constexpr double d  = 2e-3; // m

  /// n particles at random in a periodic box of side 10 d (z = 0 for disks),
  /// d (1 ± 0.1), types 1..3 at random.
  Snapshot random_particles(int dim, int n, unsigned seed)
  {
    std::mt19937_64                        rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::uniform_int_distribution<int>     type(1, 3);
    Snapshot                               s;
    s.box.lo       = Vector3d::Zero();
    s.box.hi       = Vector3d::Constant(10 * d);
    s.box.periodic = {{true, true, dim == 3}};
    for (int i = 0; i < n; ++i)
      {
        Particle p;
        p.id       = i + 1;
        p.type     = type(rng);
        p.position = 10 * d * Vector3d(u(rng), u(rng), dim == 3 ? u(rng) : 0.0);
        p.velocity = Vector3d(u(rng), u(rng), dim == 3 ? u(rng) : 0.0);
        p.radius   = 0.5 * d * (0.9 + 0.2 * u(rng));
        p.mass     = 1e-5 * p.radius / d;
        s.particles.push_back(p);
      }
    return s;
  }
} // namespace

TEST_CASE("cg species: per-species solid fractions sum to the total to 1e-12", "[cg][species]")
{
  for (const int dim : {3, 2})
    for (const KernelType kernel : {KernelType::gaussian, KernelType::heaviside})
      {
        const Snapshot snap = random_particles(dim, dim == 3 ? 600 : 100, 11 + dim); // mean phi 0.3, 0.8
        const EvaluationSet sets[] = {
          EvaluationSet::grid(Vector3d::Zero(), Vector3d::Constant(10 * d),
                              {{5, 5, dim == 3 ? 5 : 1}}),
          EvaluationSet::profile(1, 0.0, 10 * d, 40),
          EvaluationSet::fully_averaged(Vector3d::Constant(2 * d), Vector3d::Constant(7 * d))};
        for (const EvaluationSet &set : sets)
          {
            CoarseGrainingOptions o;
            o.kernel        = kernel;
            o.width         = (kernel == KernelType::gaussian ? 0.5 : 1.5) * d;
            o.dimension     = dim;
            o.species_types = {1, 2, 3};
            const CoarseGrainer cg(o, set);
            const auto          fields = cg.evaluate(snap);
            // Only the first two types: their entries are the same numbers.
            o.species_types = {2, 1};
            const auto partial = CoarseGrainer(o, set).evaluate(snap);
            double     worst = 0, worst_fraction = 0, phi_max = 0;
            for (std::size_t k = 0; k < fields.size(); ++k)
              {
                const Fields &f = fields[k];
                REQUIRE(f.species_solid_fraction.size() == 3);
                const double sum = f.species_solid_fraction[0] + f.species_solid_fraction[1] +
                                   f.species_solid_fraction[2];
                worst   = std::max(worst, std::abs(sum - f.solid_fraction));
                phi_max = std::max(phi_max, f.solid_fraction);
                if (f.solid_fraction > 0)
                  worst_fraction = std::max(
                    worst_fraction,
                    std::abs(f.species_fraction(0) + f.species_fraction(1) + f.species_fraction(2) - 1));
                CHECK(partial[k].species_solid_fraction[0] == f.species_solid_fraction[1]);
                CHECK(partial[k].species_solid_fraction[1] == f.species_solid_fraction[0]);
                CHECK(partial[k].solid_fraction == f.solid_fraction);
              }
            INFO("dim " << dim << ", " << cg.kernel_name() << ", " << set.mode_name() << ": max phi "
                        << phi_max << ", max |sum phi_s - phi| " << worst
                        << ", max |sum fractions - 1| " << worst_fraction);
            CHECK(phi_max > 0.1);
            CHECK(worst < 1e-12);
            CHECK(worst_fraction < 1e-12);
          }
      }
}

TEST_CASE("cg species: two species in two halves of a lattice", "[cg][species]")
{
  // Simple-cubic stack of touching spheres (φ = π/6), 6 x 6 per layer,
  // periodic in x and y, 16 layers at z = (k + 1/2) d: type 2 ("heavy") in
  // the upper 8, type 1 below. A Heaviside profile of half-width d averages
  // the layer comb exactly (tests/cg/test_lattice.cc: its Fourier transform
  // vanishes at the lattice wavenumbers), so the bulk values are round-off
  // exact; a Gaussian of w = d leaves a ripple below 2.1e-3 of φ (same file).
  constexpr int nxy = 6, nz = 16;
  Snapshot      s;
  s.box.lo       = Vector3d::Zero();
  s.box.hi       = Vector3d(nxy * d, nxy * d, nz * d);
  s.box.periodic = {{true, true, false}};
  long id        = 0;
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nxy; ++i)
      for (int j = 0; j < nxy; ++j)
        s.particles.push_back(
          {++id, k < nz / 2 ? 1 : 2, Vector3d((i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d),
           Vector3d::Zero(), 0.5 * d, 1e-5});
  const double phi_lattice = pi / 6;
  const double mid         = 0.5 * nz * d;
  for (const KernelType kernel : {KernelType::heaviside, KernelType::gaussian})
    {
      CoarseGrainingOptions o;
      o.kernel        = kernel;
      o.width         = d;
      o.species_types = {1, 2};
      const double reach = kernel == KernelType::gaussian ? 3 * d : d; // the cut-off
      const double tol   = kernel == KernelType::gaussian ? 2.1e-3 : 1e-12;
      // Points every d/8 from the bottom to the top.
      const CoarseGrainer cg(o, EvaluationSet::profile(2, 0.0, nz * d, 8 * nz));
      const auto          f   = cg.evaluate(s);
      const auto         &pts = cg.evaluation_set().points;
      int                 n_low = 0, n_high = 0;
      double              worst_phi = 0;
      for (std::size_t k = 0; k < f.size(); ++k)
        {
          const double z = pts[k].z();
          // Bulk of a half: the kernel reaches neither the wall nor the other half.
          const bool low  = z > reach && z < mid - reach;
          const bool high = z > mid + reach && z < nz * d - reach;
          if (!low && !high)
            continue;
          (low ? n_low : n_high)++;
          const double phi_own   = f[k].species_solid_fraction[low ? 0 : 1];
          const double phi_other = f[k].species_solid_fraction[low ? 1 : 0];
          worst_phi = std::max(worst_phi, std::abs(phi_own / phi_lattice - 1));
          CHECK(phi_other == 0.0);                            // compact support: exactly
          CHECK(f[k].species_fraction(high ? 1 : 0) == 1.0);  // heavy fraction 1 above, 0 below
          CHECK(f[k].species_fraction(high ? 0 : 1) == 0.0);
        }
      INFO(cg.kernel_name() << ": " << n_low << " + " << n_high << " bulk points, max |phi_s/phi - 1| "
                            << worst_phi);
      CHECK(n_low >= 10);
      CHECK(n_high >= 10);
      CHECK(worst_phi < tol);
      // At the mid-plane the halves are mirror images: heavy fraction 1/2.
      const auto at_mid = CoarseGrainer(o, EvaluationSet::profile_at(2, {mid})).evaluate(s);
      CHECK(at_mid[0].species_fraction(1) == Approx(0.5).epsilon(1e-12));
    }
}

TEST_CASE("cg species: columns, time average and bad input", "[cg][species]")
{
  CHECK(field_names(3, false, {1, 2}).back() == "fraction_type2");
  const auto names = field_names(2, true, {4});
  CHECK(names[names.size() - 2] == "phi_type4");
  CHECK(field_names(3).size() + 4 == field_names(3, false, {1, 2}).size());
  CoarseGrainingOptions o;
  o.width         = d;
  o.species_types = {1, 2, 1};
  CHECK_THROWS_AS(CoarseGrainer(o, EvaluationSet::profile(2, 0.0, 1.0, 4)), granular::InputError);

  o.species_types = {1, 2, 3};
  o.dimension     = 2;
  const CoarseGrainer         cg(o, EvaluationSet::profile(0, 0.0, 10 * d, 10));
  const std::vector<Snapshot> frames{random_particles(2, 200, 1), random_particles(2, 200, 2)};
  const TimeAverage           avg = time_average(cg, frames);
  const std::size_t           c1 = avg.column("phi_type1"), c2 = avg.column("phi_type2"),
                    c3 = avg.column("phi_type3"), c = avg.column("phi");
  for (std::size_t k = 0; k < avg.n_points(); ++k)
    CHECK(std::abs(avg.mean(k, c1) + avg.mean(k, c2) + avg.mean(k, c3) - avg.mean(k, c)) < 1e-12);
  // Fields computed without the species cannot be flattened with them.
  CHECK_THROWS(flatten(Fields{}, 3, false, {1}));
}
