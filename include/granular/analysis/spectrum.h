#ifndef granular_analysis_spectrum_h
#define granular_analysis_spectrum_h

/**
 * @file
 * Mode amplitudes of an interface profile, the quantity whose growth gives
 * n(k). Two bases: `cosine` for a box with walls at both ends (the
 * interface meets a wall at zero slope, so its modes are cos(mπ(x−x_a)/L)),
 * `fourier` for a periodic box. Wavenumbers are ordinary, k = 1/λ, as the
 * thesis quotes them (K = 2πk in the stability module).
 */

#include <granular/analysis/interface.h>

#include <vector>

namespace granular::analysis
{
  enum class Basis
  {
    /// Walls at both ends of the profile's span [x_a, x_a + L]:
    /// modes cos(mπ(x − x_a)/L), k_m = m/(2L), m = 1 .. n−1.
    /// Span: nodes x_a = x_0, L = (n−1)dx (DCT-I, FFTW REDFT00);
    /// cell centres x_a = x_0 − dx/2, L = n dx (DCT-II, FFTW REDFT10).
    cosine,
    /// Periodic with period L = n dx: modes cos(2πm(x − x_0)/L + φ),
    /// k_m = m/L, m = 1 .. n/2 (FFTW r2c).
    fourier
  };

  /// Mode amplitudes of one profile.
  struct Spectrum
  {
    std::vector<double> k;         ///< [1/m] ordinary wavenumber 1/λ; k[0] is the first nonzero mode
    std::vector<double> amplitude; ///< [m] ≥ 0: z = A cos(...) puts A in its bin
  };

  /**
   * Amplitude spectrum of `profile` in `basis`, mean (m = 0) removed. The
   * normalisation makes a profile z = A cos(2πk_m x + ...) give amplitude
   * |A| at k_m and zero elsewhere, to round-off, including the last (Nyquist)
   * mode. The sign (cosine) or phase (Fourier) is dropped. Throws InputError
   * for fewer than 2 points, x and z of different sizes, a non-uniform or
   * decreasing x, or a non-finite value.
   */
  Spectrum amplitude_spectrum(const InterfaceProfile &profile, Basis basis);

  /// Peak-to-peak height max(z) − min(z) [m] (2A for z = A cos(...)).
  /// Throws InputError for an empty profile or a non-finite z.
  double interface_amplitude(const InterfaceProfile &profile);
} // namespace granular::analysis

#endif
