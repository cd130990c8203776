// analyse_fingering on a manufactured broadband interface: 40 wall modes of
// equal initial amplitude growing at n(k) = n_c − c (k − k*)², k* = 16 1/m
// between the box modes 15 and 17.5, until the interface's peak-to-peak
// amplitude reaches 0.2 λ; after that every mode grows at a quarter of its
// rate (the nonlinear slow-down a simulation shows). The linear-regime cut
// (0.15 λ) must stop the fits before the slow-down, so the rates and the
// parabola vertex come out exact to round-off; without the cut the same
// fits are biased, which is what the cut is for.
#include <granular/analysis/fingering_analysis.h>
#include <granular/core/errors.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace granular::analysis;

namespace
{
  constexpr double width  = 0.2;   // [m]: k_m = m / (2 width) = 2.5 m 1/m
  constexpr double n_c    = 1.7;   // [1/s]
  constexpr double c      = 0.002; // [s^-1 m^2]
  constexpr double k_star = 16.0;  // [1/m]
  constexpr double dt     = 0.05;  // [s] sampling interval

  double rate(double k) { return n_c - c * (k - k_star) * (k - k_star); }

  struct Record
  {
    InterfaceHistory    history;
    std::vector<double> peak_to_peak;
    double              t_slow = -1; // [s] first sample after which growth slowed
  };

  Record manufactured(std::size_t samples)
  {
    Record   r;
    Spectrum s;
    for (int m = 1; m <= 40; ++m)
      s.k.push_back(m / (2 * width)), s.amplitude.push_back(1e-5);
    for (std::size_t i = 0; i < samples; ++i)
      {
        const double t = dt * static_cast<double>(i);
        double       p2p = 0;
        for (double a : s.amplitude)
          p2p += 2 * a;
        r.history.add(t, s);
        r.peak_to_peak.push_back(p2p);
        std::size_t dominant = 0;
        for (std::size_t m = 0; m < s.k.size(); ++m)
          if (s.amplitude[m] > s.amplitude[dominant])
            dominant = m;
        const bool slow = p2p > 0.2 / s.k[dominant];
        if (slow && r.t_slow < 0)
          r.t_slow = t;
        for (std::size_t m = 0; m < s.k.size(); ++m)
          s.amplitude[m] *= std::exp(rate(s.k[m]) * dt * (slow ? 0.25 : 1.0));
      }
    return r;
  }
} // namespace

TEST_CASE("parabola_vertex finds the maximum of a parabola and clips to the span", "[analysis]")
{
  const double k[3] = {12.5, 15, 17.5};
  double       n[3];
  for (int j = 0; j < 3; ++j)
    n[j] = rate(k[j]);
  CHECK(parabola_vertex(k, n) == Approx(k_star).epsilon(1e-12));
  const double flat[3] = {1, 1, 1}; // no maximum: the middle point
  CHECK(parabola_vertex(k, flat) == 15);
  const double rising[3] = {1.0, 1.5, 1.9}; // vertex beyond the span: clipped
  CHECK(parabola_vertex(k, rising) == 17.5);
}

TEST_CASE("analyse_fingering stops at the end of the linear regime and finds k_c between the modes", "[analysis]")
{
  const Record r = manufactured(81); // 4 s
  REQUIRE(r.t_slow > 1.0);
  FingeringFitParameters o;
  o.fit_start_time = 0.2;
  const FingeringAnalysis a = analyse_fingering(r.history, r.peak_to_peak, o);
  CHECK(a.fit_begin == Approx(0.2).epsilon(1e-12));
  CHECK(a.linear_regime_cut);
  // The cut comes before the slow-down (0.15 λ < 0.2 λ) and not long before.
  CHECK(a.linear_regime_end < r.t_slow);
  CHECK(a.linear_regime_end > r.t_slow - 0.5);
  REQUIRE(a.growing);
  CHECK(a.k[a.mode_c] == Approx(15.0)); // n(15) = 1.698 > n(17.5) = 1.6955
  for (std::size_t m = a.mode_c - 3; m <= a.mode_c + 3; ++m)
    {
      REQUIRE(a.fits[m].valid);
      CHECK(a.fits[m].growth_rate == Approx(rate(a.k[m])).epsilon(1e-9));
    }
  CHECK(a.k_c_interpolated == Approx(k_star).epsilon(1e-7));
  CHECK(a.k_c_interpolated_error < 1e-6);
  for (double k : a.dominant_k)
    CHECK(k == Approx(15.0));

  // Without the cut the fits run into the slow-down: the rate at k_c is
  // off by more than 10 % (the failure the cut removes).
  o.linear_regime_limit     = 0;
  const FingeringAnalysis b = analyse_fingering(r.history, r.peak_to_peak, o);
  CHECK_FALSE(b.linear_regime_cut);
  CHECK(std::abs(b.fits[a.mode_c].growth_rate - rate(15.0)) > 0.1 * rate(15.0));
}

TEST_CASE("analyse_fingering refuses mismatched input ; an empty window is a result", "[analysis]")
{
  const Record     r = manufactured(81);
  FingeringFitParameters o;
  std::vector<double> short_p2p(r.peak_to_peak.begin(), r.peak_to_peak.end() - 1);
  CHECK_THROWS_AS(analyse_fingering(r.history, short_p2p, o), granular::InputError);
  o.fit_start_time          = 3.9; // past the end of the linear regime
  const FingeringAnalysis a = analyse_fingering(r.history, r.peak_to_peak, o);
  CHECK_FALSE(a.growing);
  CHECK_FALSE(a.why_not.empty());
  REQUIRE(a.fits.size() == a.k.size());
  CHECK_FALSE(a.fits[5].valid);
  o.fit_start_time      = 0;
  o.linear_regime_limit = -1;
  CHECK_THROWS_AS(analyse_fingering(r.history, r.peak_to_peak, o), granular::InputError);
}
