// Bounded, non-degenerate bases of the layer modes; see layered_system.h
// for why each regime needs its own form.
#include "layer_modes.h"

#include <cmath>
#include <complex>

namespace granular::stability::internal
{
  namespace
  {
    template <class Scalar>
    Scalar sinhc(Scalar x) { return std::abs(x) < 1e-8 ? 1.0 + x * x / 6.0 : std::sinh(x) / x; }
    // expm1(x)/x, → 1 as x → 0
    double phi1(double x) { return std::abs(x) < 1e-12 ? 1.0 + 0.5 * x : std::expm1(x) / x; }
    // The same for complex x (no std::expm1): its Taylor series where
    // exp(x) − 1 would cancel.
    std::complex<double> phi1(std::complex<double> x)
    {
      if (std::abs(x) < 1e-3)
        return 1.0 + x / 2.0 * (1.0 + x / 3.0 * (1.0 + x / 4.0 * (1.0 + x / 5.0 * (1.0 + x / 6.0))));
      return (std::exp(x) - 1.0) / x;
    }

    // (m^k − K^k)/(m − K) = Σ_{j<k} m^j K^{k−1−j}, exact without cancellation.
    template <class Scalar>
    Scalar divided_power(Scalar m, Scalar K, int k)
    {
      Scalar s = 0.0;
      for (int j = 0; j < k; ++j)
        s += std::pow(m, j) * std::pow(K, k - 1 - j);
      return s;
    }

    // e^{−α s}
    template <class Scalar>
    DerivativesT<Scalar> decaying(Scalar alpha, double s)
    {
      const Scalar e = std::exp(-alpha * s);
      return DerivativesT<Scalar>{{e, -alpha * e, alpha * alpha * e, -alpha * alpha * alpha * e}};
    }

    // e^{−α (h − s)} as a function of s
    template <class Scalar>
    DerivativesT<Scalar> growing(Scalar alpha, double h, double s)
    {
      const Scalar e = std::exp(-alpha * (h - s));
      return DerivativesT<Scalar>{{e, alpha * e, alpha * alpha * e, alpha * alpha * alpha * e}};
    }

    // G(s) = (e^{−ms} − e^{−Ks})/δ and its derivatives:
    // G^{(k)} = (−1)^k [m^k G + e^{−Ks} (m^k − K^k)/δ].
    template <class Scalar>
    DerivativesT<Scalar> divided_decaying(Scalar K, Scalar m, Scalar delta, double s)
    {
      const Scalar eK = std::exp(-K * s);
      const Scalar G  = -s * eK * phi1(-delta * s);
      DerivativesT<Scalar> d;
      for (int k = 0; k < 4; ++k)
        d[k] = (k % 2 ? -1.0 : 1.0) * (std::pow(m, k) * G + eK * divided_power(m, K, k));
      return d;
    }

    // G(h − s): derivatives m^k G(t) + e^{−Kt} (m^k − K^k)/δ, t = h − s.
    template <class Scalar>
    DerivativesT<Scalar> divided_growing(Scalar K, Scalar m, Scalar delta, double h, double s)
    {
      const double t  = h - s;
      const Scalar eK = std::exp(-K * t);
      const Scalar G  = -t * eK * phi1(-delta * t);
      DerivativesT<Scalar> d;
      for (int k = 0; k < 4; ++k)
        d[k] = std::pow(m, k) * G + eK * divided_power(m, K, k);
      return d;
    }

    // cosh(Ks) and sinh(Ks)/K
    template <class Scalar>
    DerivativesT<Scalar> hyperbolic_even(Scalar K, double s)
    {
      const Scalar c = std::cosh(K * s), sh = std::sinh(K * s);
      return DerivativesT<Scalar>{{c, K * sh, K * K * c, K * K * K * sh}};
    }
    template <class Scalar>
    DerivativesT<Scalar> hyperbolic_odd(Scalar K, double s)
    {
      const Scalar c = std::cosh(K * s), sh = std::sinh(K * s);
      return DerivativesT<Scalar>{{s * sinhc(K * s), c, K * sh, K * K * c}};
    }

    // Entire divided differences in α² of cosh(αs) and sinh(αs)/α:
    // D3 = [cosh ms − cosh Ks]/(m² − K²), D4 = [S_m − S_K]/(m² − K²),
    // with D4' = D3, D3' = S_m + K² D4, D3'' = C_m + K² D3.
    // Used for m h < 2 only, where the series for D4 converges fast.
    template <class Scalar>
    void entire_pair(Scalar K, Scalar m, Scalar delta, double s, DerivativesT<Scalar> &d3,
                     DerivativesT<Scalar> &d4)
    {
      const Scalar D3 = 0.5 * s * s * sinhc(0.5 * (m + K) * s) * sinhc(0.5 * delta * s);
      // D4 = Σ_{k≥1} c_k s^{2k+1}/(2k+1)!, c_1 = 1, c_{k+1} = m² c_k + K^{2k}
      Scalar c = 1.0, K2k = K * K, D4 = 0.0;
      double term = s * s * s / 6.0;
      for (int k = 1; k < 60; ++k)
        {
          const Scalar add = c * term;
          D4 += add;
          if (std::abs(add) <= 1e-18 * std::abs(D4))
            break;
          c = m * m * c + K2k;
          K2k *= K * K;
          term *= s * s / ((2.0 * k + 2.0) * (2.0 * k + 3.0));
        }
      const Scalar Sm = s * sinhc(m * s), Cm = std::cosh(m * s);
      const Scalar D3p  = Sm + K * K * D4;
      const Scalar D3pp = Cm + K * K * D3;
      const Scalar D3ppp = m * m * Sm + K * K * D3p;
      d3 = DerivativesT<Scalar>{{D3, D3p, D3pp, D3ppp}};
      d4 = DerivativesT<Scalar>{{D4, D3, D3p, D3pp}};
    }
  } // namespace

  // K is the first exponent s₁ and m the second s₂ below (the names of
  // the isotropic case, where s₁ is the potential modes' K).
  template <class Scalar>
  std::vector<ModeT<Scalar>> layer_modes(Scalar K, Scalar m, Scalar delta, double h, bool viscous)
  {
    using Mode = ModeT<Scalar>;
    std::vector<Mode> modes;
    if (!std::isfinite(h))
      {
        // Semi-infinite: the modes that decay away from the interface.
        modes.push_back({decaying(K, 0.0), {}});
        if (viscous)
          modes.push_back({divided_decaying(K, m, delta, 0.0), {}});
        return modes;
      }

    const bool thick = std::real(K) * h >= 1.0;
    if (thick)
      {
        modes.push_back({decaying(K, 0.0), decaying(K, h)});
        modes.push_back({growing(K, h, 0.0), growing(K, h, h)});
      }
    else
      {
        modes.push_back({hyperbolic_even(K, 0.0), hyperbolic_even(K, h)});
        modes.push_back({hyperbolic_odd(K, 0.0), hyperbolic_odd(K, h)});
      }
    if (!viscous)
      return modes;

    if (std::abs(delta) * h >= 1.0)
      {
        // Viscous boundary layers well separated from the potential modes.
        modes.push_back({decaying(m, 0.0), decaying(m, h)});
        modes.push_back({growing(m, h, 0.0), growing(m, h, h)});
      }
    else if (thick)
      {
        modes.push_back({divided_decaying(K, m, delta, 0.0), divided_decaying(K, m, delta, h)});
        modes.push_back({divided_growing(K, m, delta, h, 0.0), divided_growing(K, m, delta, h, h)});
      }
    else
      {
        Mode a, b;
        entire_pair(K, m, delta, 0.0, a.at_interface, b.at_interface);
        entire_pair(K, m, delta, h, a.at_wall, b.at_wall);
        modes.push_back(a);
        modes.push_back(b);
      }
    return modes;
  }

  template std::vector<ModeT<double>> layer_modes(double, double, double, double, bool);
  template std::vector<ModeT<std::complex<double>>> layer_modes(std::complex<double>, std::complex<double>,
                                                                 std::complex<double>, double, bool);
} // namespace granular::stability::internal
