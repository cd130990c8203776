// Floquet exponent of the vibrated two-layer system (floquet.h): against
// the monodromy matrix of the damped Mathieu equation that inviscid layers
// with drag obey, the creeping-flow identity (the modulation averages
// out), the small-amplitude limit and the convergence in the harmonics.
#include <granular/core/errors.h>
#include <granular/stability/floquet.h>

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <cmath>

using namespace granular::stability;

namespace
{
  // The thesis' box with the (η, g_eff) calibration's driving gravity.
  LayeredProblem bed(double eta, double beta, Inertia inertia)
  {
    TwoMedia m;
    m.eta_H = m.eta_L = eta;
    m.g               = 0.18478;
    return {m, Layer{0.1, Wall::free_slip, beta}, Layer{0.1, Wall::free_slip, beta}, inertia};
  }

  // Inviscid layers with drag: a ζ'' + b ζ' = (Δw₀ − c sin ωt) K ζ with
  // a = Σ φρ coth K h, b = Σ β coth K h. The Floquet exponent from the
  // monodromy matrix over one period (RK4, 2e4 steps: error ~1e-12).
  double mathieu_exponent(const LayeredProblem &p, double K, const Vibration &v)
  {
    const double cH = 1 / std::tanh(K * p.heavy.thickness), cL = 1 / std::tanh(K * p.light.thickness);
    const double a  = p.media.bulk_density_H() * cH + p.media.bulk_density_L() * cL;
    const double b  = p.heavy.drag * cH + p.light.drag * cL;
    const double w  = 2 * M_PI * v.frequency, T = 1 / v.frequency;
    const double dw = p.media.density_difference() * p.media.g;
    const double c  = p.media.density_difference() * v.amplitude * w * w;
    auto rhs = [&](double t, const Eigen::Vector2d &y) {
      return Eigen::Vector2d(y[1], ((dw - c * std::sin(w * t)) * K * y[0] - b * y[1]) / a);
    };
    Eigen::Matrix2d Phi;
    const int       n = 20000;
    const double    h = T / n;
    for (int col = 0; col < 2; ++col)
      {
        Eigen::Vector2d y = Eigen::Vector2d::Unit(col);
        for (int i = 0; i < n; ++i)
          {
            const double t = i * h;
            const Eigen::Vector2d k1 = rhs(t, y), k2 = rhs(t + h / 2, y + h / 2 * k1),
                                  k3 = rhs(t + h / 2, y + h / 2 * k2), k4 = rhs(t + h, y + h * k3);
            y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
          }
        Phi.col(col) = y;
      }
    const auto lambda = Phi.eigenvalues();
    return std::log(std::max(std::abs(lambda[0]), std::abs(lambda[1]))) / T;
  }
} // namespace

TEST_CASE("Inviscid layers with drag: Hill's method matches the damped Mathieu monodromy")
{
  const double K = 94.2;
  for (double beta : {0.0, 2000.0, 20000.0})
    for (double A : {2e-4, 1e-3})
      {
        const auto          p = bed(0.0, beta, Inertia::included);
        const Vibration     v{A, 10.0};
        const FloquetResult r = floquet_exponent(p, K, v, 24);
        INFO("beta " << beta << " A " << A << ": Hill " << r.exponent << ", unvibrated " << r.unvibrated);
        CHECK(r.exponent == Approx(mathieu_exponent(p, K, v)).epsilon(1e-8));
      }
}

TEST_CASE("In creeping flow the vibration averages out: the exponent is the unvibrated rate")
{
  for (double beta : {0.0, 5000.0})
    {
      const auto          p = bed(0.29, beta, Inertia::creeping_flow);
      const FloquetResult r = floquet_exponent(p, 94.2, Vibration{1e-3, 10.0}, 24);
      CHECK(r.exponent == Approx(r.unvibrated).epsilon(1e-9));
      CHECK_FALSE(r.subharmonic);
    }
}

TEST_CASE("Viscous layers with inertia: converged in the harmonics, unvibrated at small amplitude")
{
  const double K = 94.2;
  const auto   p = bed(0.29, 5000.0, Inertia::included);
  const double coarse = floquet_exponent(p, K, Vibration{1e-3, 10.0}, 12).exponent;
  const double fine   = floquet_exponent(p, K, Vibration{1e-3, 10.0}, 24).exponent;
  CHECK(coarse == Approx(fine).epsilon(1e-8));
  // The vibration's effect is even in A (A → −A is a half-period shift):
  // halving A quarters the change of the exponent.
  const double n0 = growth_rate_layered(p, K);
  const double d1 = floquet_exponent(p, K, Vibration{2e-5, 10.0}).exponent - n0;
  const double d2 = floquet_exponent(p, K, Vibration{1e-5, 10.0}).exponent - n0;
  CHECK(d1 / d2 == Approx(4.0).epsilon(1e-3));
}

TEST_CASE("Bad vibration input gives a clear InputError")
{
  using granular::InputError;
  const auto p = bed(0.29, 0.0, Inertia::included);
  CHECK_THROWS_AS(floquet_exponent(p, 94.2, Vibration{-1e-3, 10.0}), InputError);
  CHECK_THROWS_AS(floquet_exponent(p, 94.2, Vibration{1e-3, 0.0}), InputError);
  CHECK_THROWS_AS(floquet_exponent(p, 94.2, Vibration{1e-3, 10.0}, 0), InputError);
}
