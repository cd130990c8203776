// Mode amplitudes of an interface profile with FFTW: DCT-I or DCT-II for a
// walled box (depending on whether the samples are nodes or cell centres),
// a real-to-complex transform for a periodic one.
#include <granular/analysis/argument_check.h>
#include <granular/analysis/spectrum.h>

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <mutex>
#include <string>

namespace granular::analysis
{
  namespace
  {
    constexpr const char *where = "amplitude_spectrum";

    // FFTW's planner is not thread-safe (its execute is); scenes may analyse
    // snapshots from several threads.
    std::mutex planner_mutex;

    // Plans with `make` (under the planner lock), executes once, destroys.
    template <class MakePlan>
    void transform_once(MakePlan make)
    {
      fftw_plan plan;
      {
        std::lock_guard<std::mutex> lock(planner_mutex);
        plan = make();
      }
      fftw_execute(plan);
      std::lock_guard<std::mutex> lock(planner_mutex);
      fftw_destroy_plan(plan);
    }

    // Grid spacing of the profile's x [m]; rejects a non-uniform grid (the
    // transforms assume equal spacing; 1e-6 relative allows for x computed
    // as x0 + i dx in single steps or by accumulation).
    double uniform_spacing(const InterfaceProfile &p)
    {
      const std::size_t n = p.x.size();
      if (p.z.size() != n)
        reject_input(where, "profile has " + std::to_string(n) + " x and " +
                              std::to_string(p.z.size()) + " z values");
      if (n < 2)
        reject_argument(where, "number of profile points", static_cast<double>(n), "[2, inf)");
      for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(p.x[i]) || !std::isfinite(p.z[i]))
          reject_input(where, "profile point " + std::to_string(i) + " is not finite");
      const double dx = (p.x.back() - p.x.front()) / static_cast<double>(n - 1);
      if (!(dx > 0))
        reject_argument(where, "profile x spacing", dx, "(0, inf) m (x increasing)");
      for (std::size_t i = 0; i + 1 < n; ++i)
        if (std::abs(p.x[i + 1] - p.x[i] - dx) > 1e-6 * dx)
          reject_input(where, "profile x is not uniform at point " + std::to_string(i) +
                                " (spacing " + std::to_string(p.x[i + 1] - p.x[i]) +
                                " m, mean " + std::to_string(dx) + " m)");
      return dx;
    }

    std::vector<double> minus_mean(const std::vector<double> &z)
    {
      double mean = 0;
      for (double v : z)
        mean += v;
      mean /= static_cast<double>(z.size());
      std::vector<double> d(z.size());
      for (std::size_t i = 0; i < z.size(); ++i)
        d[i] = z[i] - mean;
      return d;
    }

    // Real-to-real cosine transform of kind `kind` (FFTW_REDFT00/10).
    std::vector<double> cosine_transform(std::vector<double> in, fftw_r2r_kind kind)
    {
      std::vector<double> out(in.size());
      transform_once([&] {
        return fftw_plan_r2r_1d(static_cast<int>(in.size()), in.data(), out.data(), kind,
                                FFTW_ESTIMATE);
      });
      return out;
    }

    // Cosine basis. FFTW's unnormalised transforms of A cos(mπ(x − x_a)/L)
    // give a coefficient A·N_m: DCT-I (nodes, L = (n−1)dx) N_m = n−1, doubled
    // at the last mode m = n−1; DCT-II (cell centres, L = n dx) N_m = n.
    Spectrum cosine_spectrum(const std::vector<double> &z, double dx, Sampling sampling)
    {
      const std::size_t n     = z.size();
      const bool        nodes = sampling == Sampling::nodes;
      const std::vector<double> c = cosine_transform(z, nodes ? FFTW_REDFT00 : FFTW_REDFT10);
      const double L = nodes ? static_cast<double>(n - 1) * dx : static_cast<double>(n) * dx;
      Spectrum     s;
      for (std::size_t m = 1; m < n; ++m)
        {
          const double norm = nodes ? static_cast<double>(n - 1) * (m == n - 1 ? 2.0 : 1.0)
                                    : static_cast<double>(n);
          s.k.push_back(static_cast<double>(m) / (2.0 * L));
          s.amplitude.push_back(std::abs(c[m]) / norm);
        }
      return s;
    }

    // Periodic basis, L = n dx. r2c gives |Y_m| = A n/2 for 0 < m < n/2 and
    // A n |cos φ| at the Nyquist mode m = n/2 (n even), where only the
    // cosine part can be seen at all.
    Spectrum fourier_spectrum(std::vector<double> z, double dx)
    {
      const std::size_t                 n = z.size();
      std::vector<std::complex<double>> c(n / 2 + 1);
      transform_once([&] {
        return fftw_plan_dft_r2c_1d(static_cast<int>(n), z.data(),
                                    reinterpret_cast<fftw_complex *>(c.data()), FFTW_ESTIMATE);
      });
      const double L = static_cast<double>(n) * dx;
      Spectrum     s;
      for (std::size_t m = 1; m <= n / 2; ++m)
        {
          const bool nyquist = 2 * m == n;
          s.k.push_back(static_cast<double>(m) / L);
          s.amplitude.push_back(std::abs(c[m]) * (nyquist ? 1.0 : 2.0) / static_cast<double>(n));
        }
      return s;
    }
  } // namespace

  Spectrum amplitude_spectrum(const InterfaceProfile &profile, Basis basis)
  {
    const double dx = uniform_spacing(profile);
    // Removing the mean first keeps the round-off of the small modes at the
    // scale of the interface's deflection, not of its height above z = 0.
    std::vector<double> z = minus_mean(profile.z);
    return basis == Basis::cosine ? cosine_spectrum(z, dx, profile.sampling)
                                  : fourier_spectrum(std::move(z), dx);
  }

  double interface_amplitude(const InterfaceProfile &profile)
  {
    if (profile.z.empty())
      reject_input("interface_amplitude", "the profile is empty");
    for (double z : profile.z)
      if (!std::isfinite(z))
        reject_argument("interface_amplitude", "profile height", z, "(-inf, inf) m");
    const auto [lo, hi] = std::minmax_element(profile.z.begin(), profile.z.end());
    return *hi - *lo;
  }
} // namespace granular::analysis
