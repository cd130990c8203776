// InterfaceHistory on a manufactured Rayleigh–Taylor interface: three wall
// modes, each on a plateau until its own onset and then growing at its own
// rate. n(k), k_c and the onsets must come out of (1) the exact profiles,
// (2) a continuum-like concentration field and (3) a random point set, the
// last two through the same extract_interface() path, within tolerances
// derived from the resolution of each.
#include <granular/analysis/interface_history.h>
#include <granular/core/errors.h>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace granular::analysis;

namespace
{
  constexpr double width = 0.4; // [m] wall to wall
  constexpr double h0    = 0.4; // [m] mean interface height
  constexpr double z_top = 0.8; // [m] the box is [0, width] x [0, z_top]

  struct GrowingMode
  {
    std::size_t m;       // cos(mπx/width), k = m/(2 width)
    double      plateau; // [m] signed
    double      n;       // [1/s]
    double      t_on;    // [s]

    double k() const { return static_cast<double>(m) / (2 * width); }
    // Hinge, capped just above the fit's limit 0.4/k so the interface stays
    // in the box; the cap is never fitted.
    double amplitude(double t) const
    {
      return std::min(std::abs(plateau) * std::exp(n * std::max(0.0, t - t_on)), 1.05 * 0.4 / k());
    }
  };

  // k = 2.5, 3.75, 6.25 1/m; mode 3 grows fastest: k_c = 3.75 1/m.
  const std::vector<GrowingMode> modes = {
    {2, 3.0e-3, 2.0, 0.33}, {3, -2.6e-3, 3.5, 0.21}, {5, 3.4e-3, 2.5, 0.47}};

  double height(double x, double t)
  {
    double h = h0;
    for (const GrowingMode &q : modes)
      h += std::copysign(q.amplitude(t), q.plateau) * std::cos(M_PI * static_cast<double>(q.m) * x / width);
    return h;
  }

  std::vector<double> sample_times()
  {
    std::vector<double> t;
    for (int i = 0; i <= 50; ++i)
      t.push_back(0.04 * i);
    return t;
  }

  InterfaceProfile exact_profile(double t, std::size_t nodes)
  {
    InterfaceProfile p;
    for (std::size_t i = 0; i < nodes; ++i)
      {
        const double x = width * static_cast<double>(i) / static_cast<double>(nodes - 1);
        p.x.push_back(x);
        p.z.push_back(height(x, t));
      }
    return p;
  }

  // Concentration (1 + tanh((z − h(x))/w))/2 on nodes, w = 2 dz.
  GridField continuum_field(double t, std::size_t nx, std::size_t nz)
  {
    GridField f;
    f.dx = width / static_cast<double>(nx - 1);
    f.dz = z_top / static_cast<double>(nz - 1);
    f.nx = nx;
    f.nz = nz;
    f.values.resize(nx * nz);
    for (std::size_t i = 0; i < nx; ++i)
      {
        const double h = height(f.x(i), t);
        for (std::size_t j = 0; j < nz; ++j)
          f.values[j * nx + i] = 0.5 * (1 + std::tanh((f.z(j) - h) / (2 * f.dz)));
      }
    return f;
  }

  // `count` points, weight 1, uniform in the band |z − h(x)| < band (the
  // cells outside stay empty, which the extraction skips), heavy above h.
  std::vector<TaggedPoint> point_set(double t, std::size_t count, double band, std::mt19937_64 &rng)
  {
    std::uniform_real_distribution<double> ux(0.0, width), uz(-band, band);
    std::vector<TaggedPoint>               points(count);
    for (TaggedPoint &p : points)
      {
        p.x          = ux(rng);
        const double s = uz(rng);
        p.z          = height(p.x, t) + s;
        p.weight     = 1.0;
        p.heavy      = s > 0;
      }
    return points;
  }

  /**
   * First-order tolerances on n and t_on of a mode whose amplitude is known
   * to within ±amplitude_error: ln A is then off by at most ε_i =
   * amplitude_error/A(t_i), and the fitted parameters θ = (ln A_p, n, t_on)
   * by δθ = (JᵀJ)⁻¹Jᵀ δ(ln A) (J = [1, x, −n [x > 0]], x = max(0, t − t_on),
   * the linearisation the fit's standard errors use), so by at most
   * Σ_i |((JᵀJ)⁻¹Jᵀ)_{θ,i}| ε_i.
   */
  struct Tolerance
  {
    double n, t_on;
  };

  Tolerance tolerance(const GrowingMode &q, double amplitude_error)
  {
    std::vector<double> x, eps;
    for (double t : sample_times())
      if (q.amplitude(t) < 0.4 / q.k())
        {
          x.push_back(std::max(0.0, t - q.t_on));
          eps.push_back(amplitude_error / q.amplitude(t));
        }
    Eigen::MatrixXd J(x.size(), 3);
    for (std::size_t i = 0; i < x.size(); ++i)
      J.row(static_cast<long>(i)) << 1.0, x[i], x[i] > 0 ? -q.n : 0.0;
    const Eigen::MatrixXd S = (J.transpose() * J).inverse() * J.transpose();
    Tolerance             tol{0, 0};
    for (std::size_t i = 0; i < x.size(); ++i)
      {
        tol.n += std::abs(S(1, static_cast<long>(i))) * eps[i];
        tol.t_on += std::abs(S(2, static_cast<long>(i))) * eps[i];
      }
    return tol;
  }

  std::size_t mode_index(const GrowingMode &q) { return q.m - 1; } // k[0] is m = 1
} // namespace

TEST_CASE("InterfaceHistory recovers n(k) and the onsets and k_c from exact profiles")
{
  InterfaceHistory history;
  for (double t : sample_times())
    history.add(t, amplitude_spectrum(exact_profile(t, 161), Basis::cosine));
  REQUIRE(history.size() == 51);
  REQUIRE(history.wavenumbers().size() == 160);
  CHECK(history.wavenumbers()[0] == Approx(1 / (2 * width)).epsilon(1e-14));

  const std::vector<GrowthFit> fits = history.growth_rates();
  for (const GrowingMode &q : modes)
    {
      const GrowthFit &f = fits[mode_index(q)];
      REQUIRE(f.valid);
      CHECK(f.growth_rate == Approx(q.n).epsilon(1e-9));
      CHECK(f.onset_time == Approx(q.t_on).epsilon(1e-9));
      CHECK(f.plateau == Approx(std::abs(q.plateau)).epsilon(1e-9));
    }
  // The other 157 modes are round-off only: below the floor, never valid.
  CHECK(std::count_if(fits.begin(), fits.end(), [](const GrowthFit &f) { return f.valid; }) == 3);
  const std::size_t c = history.fastest_growing_mode(fits);
  CHECK(c == mode_index(modes[1]));
  CHECK(history.wavenumbers()[c] == Approx(3.75).epsilon(1e-14));
  // Largest plateau first (mode 5), the fastest-growing mode at the end.
  CHECK(history.dominant_mode(0) == mode_index(modes[2]));
  CHECK(history.dominant_mode(50) == mode_index(modes[1]));
  CHECK(history.amplitude_series(mode_index(modes[1])).at(0) == Approx(2.6e-3).epsilon(1e-9));
}

TEST_CASE("a continuum-like field and a point set give the same k_c and n and onset")
{
  // Continuum: nodes dx = 2.5 mm, dz = 1 mm, tanh width 2 dz. Every column
  // is within 0.0578 dz of h (the interpolation bound of the extraction
  // test); a DCT-I amplitude is off by at most twice the largest column
  // error.
  const std::size_t nz_c = 801;
  const double      dz_c = z_top / (nz_c - 1), error_c = 2 * 0.0578 * dz_c;
  // Points: cells dx = 5 mm, dz = 1 mm, 40 points per cell in the band.
  // Column error: the bias of the binned flat interface, ≤ (3/2 − √2) dz,
  // plus the counting noise of the crossing cell, ≤ dz/sqrt(N_c) per column,
  // which averages over the 80 columns into an amplitude noise
  // sqrt(2/80) dz/sqrt(N_c) (taken at 4 standard deviations).
  const std::size_t nx_p = 80, nz_p = 800;
  const double      dx_p = width / nx_p, dz_p = z_top / nz_p, band = 0.04, per_cell = 40;
  const auto        count  = static_cast<std::size_t>(per_cell * width * 2 * band / (dx_p * dz_p));
  const double      error_p = 2 * (1.5 - std::sqrt(2.0)) * dz_p +
                         4 * std::sqrt(2.0 / nx_p) * dz_p / std::sqrt(per_cell);

  InterfaceHistory continuum, particles;
  std::mt19937_64  rng(42);
  for (double t : sample_times())
    {
      continuum.add(t, amplitude_spectrum(extract_interface(continuum_field(t, 161, nz_c)),
                                          Basis::cosine));
      particles.add(t, amplitude_spectrum(extract_interface(point_set(t, count, band, rng), 0,
                                                            width, nx_p, 0, z_top, nz_p),
                                          Basis::cosine));
    }
  const std::vector<GrowthFit> fits_c = continuum.growth_rates(), fits_p = particles.growth_rates();
  auto valid = [](const std::vector<GrowthFit> &fits) {
    return std::count_if(fits.begin(), fits.end(), [](const GrowthFit &f) { return f.valid; });
  };
  // Only the three modes stand above the broadband level. The binning noise
  // of the points grows with the steepness of the interface (1e-5 to 3e-4 m
  // over the run), so without the resolution test most of the 76 noise
  // modes pass for growth, some faster than k_c.
  CHECK(valid(fits_c) == 3);
  CHECK(valid(fits_p) == 3);
  CHECK(valid(particles.growth_rates(0.4, {}, 0.0)) > 20);

  const std::size_t kc_c = continuum.fastest_growing_mode(fits_c);
  const std::size_t kc_p = particles.fastest_growing_mode(fits_p);
  CHECK(continuum.wavenumbers()[kc_c] == Approx(3.75).epsilon(1e-14));
  CHECK(particles.wavenumbers()[kc_p] == Approx(3.75).epsilon(1e-14));

  for (const GrowingMode &q : modes)
    {
      const GrowthFit &c = fits_c[mode_index(q)], &p = fits_p[mode_index(q)];
      const Tolerance  tc = tolerance(q, error_c), tp = tolerance(q, error_p);
      INFO("mode m = " << q.m << ": n = " << c.growth_rate << " / " << p.growth_rate
                       << ", t_on = " << c.onset_time << " / " << p.onset_time
                       << " (continuum / points), tolerances n " << tc.n << " / " << tp.n
                       << ", t_on " << tc.t_on << " / " << tp.t_on);
      REQUIRE(c.valid);
      REQUIRE(p.valid);
      CHECK(std::abs(c.growth_rate - q.n) <= tc.n);
      CHECK(std::abs(p.growth_rate - q.n) <= tp.n);
      CHECK(std::abs(c.growth_rate - p.growth_rate) <= tc.n + tp.n);
      CHECK(std::abs(c.onset_time - q.t_on) <= tc.t_on);
      CHECK(std::abs(p.onset_time - q.t_on) <= tp.t_on);
      CHECK(std::abs(c.onset_time - p.onset_time) <= tc.t_on + tp.t_on);
    }
}

TEST_CASE("InterfaceHistory rejects inconsistent spectra and reports no valid mode")
{
  using granular::InputError;
  InterfaceHistory h;
  h.add(0.0, {{1, 2}, {1e-3, 1e-3}});
  CHECK_THROWS_AS(h.add(0.0, {{1, 2}, {1e-3, 1e-3}}), InputError);      // not later
  CHECK_THROWS_AS(h.add(1.0, {{1, 2, 3}, {1, 1, 1}}), InputError);       // other size
  CHECK_THROWS_AS(h.add(1.0, {{1, 2.1}, {1e-3, 1e-3}}), InputError);     // other k
  CHECK_THROWS_AS(h.add(1.0, {{1, 2}, {1e-3}}), InputError);             // k and A differ
  CHECK_THROWS_AS(h.amplitude_series(2), InputError);
  CHECK_THROWS_AS(h.dominant_mode(1), InputError);
  h.add(1.0, {{1, 2}, {1e-3, 1e-3}});
  h.add(2.0, {{1, 2}, {1e-3, 1e-3}});
  const std::vector<GrowthFit> flat = h.growth_rates();
  CHECK_THROWS_AS(h.fastest_growing_mode(flat), granular::NumericalFailure);
  CHECK_THROWS_AS(h.fastest_growing_mode({}), InputError);
  CHECK_THROWS_AS(h.growth_rates(0.0), InputError);
}
