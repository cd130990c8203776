#include <granular/analysis/argument_check.h>
#include <granular/analysis/interface_measures.h>

#include <algorithm>
#include <cmath>

namespace granular::analysis
{
  double mean_height(const InterfaceProfile &profile)
  {
    if (profile.z.empty())
      reject_input("mean_height", "the profile is empty");
    double mean = 0;
    for (const double z : profile.z)
      mean += z;
    return mean / double(profile.z.size());
  }

  double smoothed_peak_to_peak(const InterfaceProfile &profile, const double half_width)
  {
    if (profile.z.empty() || profile.x.size() != profile.z.size())
      reject_input("smoothed_peak_to_peak", "the profile is empty or its x and z differ in size");
    if (!(half_width >= 0))
      reject_argument("smoothed_peak_to_peak", "half width", half_width, "[0, inf) m");
    std::vector<double> smooth(profile.z.size());
    for (std::size_t i = 0; i < smooth.size(); ++i)
      {
        double sum = 0;
        int    n   = 0;
        for (std::size_t j = 0; j < smooth.size(); ++j)
          if (std::abs(profile.x[j] - profile.x[i]) <= half_width)
            sum += profile.z[j], ++n;
        smooth[i] = sum / n;
      }
    const auto [lo, hi] = std::minmax_element(smooth.begin(), smooth.end());
    return *hi - *lo;
  }

  double dominant_wavelength(const Spectrum &spectrum)
  {
    if (spectrum.k.empty())
      return 0.0;
    const auto largest = std::max_element(spectrum.amplitude.begin(), spectrum.amplitude.end());
    return 1.0 / spectrum.k[std::size_t(largest - spectrum.amplitude.begin())];
  }
} // namespace granular::analysis
