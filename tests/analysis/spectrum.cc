// amplitude_spectrum: sums of known modes in both bases and both samplings,
// on grids whose size is not a power of two, to round-off.
#include <granular/analysis/spectrum.h>
#include <granular/core/errors.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <vector>

using namespace granular::analysis;

namespace
{
  struct Mode
  {
    std::size_t m;
    double      amplitude; ///< [m], signed
    double      phase = 0; ///< [rad], Fourier only
  };

  // n samples x_i = x0 + i dx of 0.1 m + Σ a cos(2π k_m (x − x_a) + φ).
  InterfaceProfile profile(std::size_t n, double x0, double dx, double x_a, double period_of_mode_1,
                           const std::vector<Mode> &modes, Sampling sampling)
  {
    InterfaceProfile p;
    p.sampling = sampling;
    for (std::size_t i = 0; i < n; ++i)
      {
        const double x = x0 + static_cast<double>(i) * dx;
        double       z = 0.1;
        for (const Mode &q : modes)
          z += q.amplitude * std::cos(2 * M_PI * static_cast<double>(q.m) * (x - x_a) / period_of_mode_1 + q.phase);
        p.x.push_back(x);
        p.z.push_back(z);
      }
    return p;
  }

  // Every bin equals |a| of its mode (0 if none), to 1e-12 of the largest;
  // k_m = m · k_unit.
  void check_spectrum(const Spectrum &s, std::size_t n_modes, double k_unit,
                      const std::vector<Mode> &modes)
  {
    REQUIRE(s.k.size() == n_modes);
    REQUIRE(s.amplitude.size() == n_modes);
    std::map<std::size_t, double> expected;
    double                        largest = 0;
    for (const Mode &q : modes)
      {
        expected[q.m] = std::abs(q.amplitude);
        largest       = std::max(largest, std::abs(q.amplitude));
      }
    double worst = 0;
    for (std::size_t b = 0; b < n_modes; ++b)
      {
        const std::size_t m = b + 1;
        CHECK(s.k[b] == Approx(static_cast<double>(m) * k_unit).epsilon(1e-14));
        worst = std::max(worst, std::abs(s.amplitude[b] - expected[m]));
      }
    CHECK(worst <= 1e-12 * largest);
  }
} // namespace

TEST_CASE("cosine spectrum on 37 nodes (DCT-I) recovers 3 modes including the last")
{
  // Walls at the end nodes: L = 36 dx = 0.36 m, modes cos(mπx/L), k_m = m/(2L).
  const std::vector<Mode> modes = {{1, 3e-3}, {4, -2e-3}, {36, 5e-4}};
  const InterfaceProfile  p     = profile(37, 0.0, 0.01, 0.0, 2 * 0.36, modes, Sampling::nodes);
  check_spectrum(amplitude_spectrum(p, Basis::cosine), 36, 1 / (2 * 0.36), modes);
}

TEST_CASE("cosine spectrum on 45 cell centres (DCT-II) recovers 3 modes including the last")
{
  // Walls half a cell outside the end samples: x_a = 0, L = 45 dx = 0.18 m.
  const double            dx    = 0.004;
  const std::vector<Mode> modes = {{2, -1e-3}, {7, 4e-3}, {44, 2e-4}};
  const InterfaceProfile  p = profile(45, 0.5 * dx, dx, 0.0, 2 * 0.18, modes, Sampling::cell_centres);
  check_spectrum(amplitude_spectrum(p, Basis::cosine), 44, 1 / (2 * 0.18), modes);
}

TEST_CASE("Fourier spectrum recovers 3 phased modes on 45 and on 50 points (Nyquist)")
{
  // Period L = n dx, k_m = m/L; n = 45 has modes 1..22, n = 50 has 1..25,
  // the last (Nyquist) seen only through its cosine part (phase 0 here).
  const double dx = 0.003;
  {
    const std::vector<Mode> modes = {{1, 2e-3, 0.3}, {5, -1e-3, 2.0}, {22, 6e-4, -1.1}};
    const InterfaceProfile  p     = profile(45, 0.02, dx, 0.02, 45 * dx, modes, Sampling::nodes);
    check_spectrum(amplitude_spectrum(p, Basis::fourier), 22, 1 / (45 * dx), modes);
  }
  {
    const std::vector<Mode> modes = {{3, 2e-3, 0.7}, {11, 1e-3, -0.4}, {25, 3e-4, 0.0}};
    const InterfaceProfile  p = profile(50, 0.0, dx, 0.0, 50 * dx, modes, Sampling::cell_centres);
    check_spectrum(amplitude_spectrum(p, Basis::fourier), 25, 1 / (50 * dx), modes);
  }
}

TEST_CASE("interface_amplitude is the peak-to-peak height")
{
  const InterfaceProfile p = profile(41, 0.0, 0.005, 0.0, 0.2, {{1, 0.02}}, Sampling::nodes);
  CHECK(interface_amplitude(p) == Approx(0.04).epsilon(1e-12)); // the nodes include both extremes
  CHECK_THROWS_AS(interface_amplitude(InterfaceProfile{}), granular::InputError);
}

TEST_CASE("amplitude_spectrum rejects short and non-uniform and non-finite profiles")
{
  using granular::InputError;
  CHECK_THROWS_AS(amplitude_spectrum({{0.0}, {1.0}}, Basis::cosine), InputError);
  CHECK_THROWS_AS(amplitude_spectrum({{0.0, 1.0}, {1.0}}, Basis::fourier), InputError);
  CHECK_THROWS_AS(amplitude_spectrum({{0.0, 1.0, 3.0}, {1, 2, 3}}, Basis::cosine), InputError);
  CHECK_THROWS_AS(amplitude_spectrum({{0.0, -1.0}, {1, 2}}, Basis::cosine), InputError);
  CHECK_THROWS_AS(amplitude_spectrum({{0.0, 1.0}, {1, NAN}}, Basis::fourier), InputError);
}
