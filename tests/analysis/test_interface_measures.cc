// Figures of one interface sample (interface_measures.h) on hand-solvable
// profiles: the mean, the running-mean peak-to-peak, the dominant wavelength.
#include <granular/analysis/interface_measures.h>
#include <granular/core/errors.h>

#include <catch2/catch.hpp>

using namespace granular::analysis;

namespace
{
  /// z at x = 0, 1, 2, ... [m].
  InterfaceProfile profile(const std::vector<double> &z)
  {
    InterfaceProfile p;
    for (std::size_t i = 0; i < z.size(); ++i)
      p.x.push_back(double(i)), p.z.push_back(z[i]);
    return p;
  }
} // namespace

TEST_CASE("mean_height is the mean of z", "[analysis][interface_measures]")
{
  CHECK(mean_height(profile({1, 2, 3, 6})) == 3.0);
  CHECK_THROWS_AS(mean_height(InterfaceProfile{}), granular::InputError);
}

TEST_CASE("smoothed_peak_to_peak: the peak-to-peak height of the running mean", "[analysis][interface_measures]")
{
  const InterfaceProfile spike = profile({0, 0, 4, 0, 0});
  // Half width 0: each point its own mean, the raw peak-to-peak.
  CHECK(smoothed_peak_to_peak(spike, 0.0) == 4.0);
  // Half width 1: means 0, 4/3, 4/3, 4/3, 0 (the ends average two points).
  CHECK(smoothed_peak_to_peak(spike, 1.0) == Approx(4.0 / 3.0).epsilon(1e-15));
  // A window over the whole profile: every mean the same.
  CHECK(smoothed_peak_to_peak(spike, 10.0) == 0.0);
  CHECK_THROWS_AS(smoothed_peak_to_peak(spike, -1.0), granular::InputError);
  CHECK_THROWS_AS(smoothed_peak_to_peak(InterfaceProfile{}, 1.0), granular::InputError);
}

TEST_CASE("dominant_wavelength: 1/k of the largest mode, the first of equal ones", "[analysis][interface_measures]")
{
  Spectrum s;
  s.k         = {5, 10, 20};
  s.amplitude = {0.1, 0.3, 0.3};
  CHECK(dominant_wavelength(s) == 0.1);
  s.amplitude = {0.5, 0.3, 0.3};
  CHECK(dominant_wavelength(s) == 0.2);
  CHECK(dominant_wavelength(Spectrum{}) == 0.0);
}
