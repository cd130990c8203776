// calibrate_box (inversion.h): (η, g_eff) for the finite box with drag and
// vibration, checked by recomputing the fitted box's fastest mode.
#include <granular/stability/inversion.h>
#include <granular/stability/root_finding.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

using namespace granular::stability;

namespace
{
  // The thesis' box: 100 mm of each medium, no-slip floor, free-slip lid.
  LayeredProblem box(double beta_H_x, double beta_H_z, double beta_L_x, double beta_L_z, Inertia inertia)
  {
    TwoMedia m;
    m.eta_H = m.eta_L = 1.0;
    LayeredProblem p{m, Layer{0.1, Wall::free_slip, beta_H_x, beta_H_z}, Layer{0.1, Wall::no_slip, beta_L_x, beta_L_z},
                     inertia};
    return p;
  }

  // The fastest mode of the fitted box, found independently (golden section).
  MaximumResult fastest(const LayeredProblem &p, const BoxCalibration &c, const Vibration &v = {})
  {
    LayeredProblem q = p;
    q.media.eta_H = q.media.eta_L = c.eta;
    q.media.g                     = c.g_eff;
    return maximise_log(
      [&](double K) { return v.amplitude > 0 ? floquet_exponent(q, K, v).exponent : growth_rate_layered(q, K); },
      30.0, 300.0, 1e-9);
  }
} // namespace

TEST_CASE("Box calibration without drag reproduces the finite-box (eta, g_eff) and its mode")
{
  const auto           p = box(0, 0, 0, 0, Inertia::included);
  const BoxCalibration c = calibrate_box(p, 0.0666667, 1.67);
  // The dispersion scene's finite-box calibration (docs/theory/two_phase.md).
  CHECK(c.eta == Approx(0.2899).epsilon(2e-4));
  CHECK(c.g_eff == Approx(0.18478).epsilon(2e-4));
  const MaximumResult m = fastest(p, c);
  CHECK(m.argmax == Approx(2 * M_PI / 0.0666667).epsilon(1e-5));
  CHECK(m.value == Approx(1.67).epsilon(1e-9));
}

TEST_CASE("Box calibration with the gas' anisotropic Koch-Hill drag reproduces (lambda_c, n_c)")
{
  // β of the thesis' grains at U = 1.13 m/s, gas straight up (the values
  // fluidization::FluidizationModel::drag_friction gives; its test checks them).
  const auto           p = box(4652, 17841, 2704, 11000, Inertia::included);
  const BoxCalibration c = calibrate_box(p, 0.0666667, 1.67);
  const MaximumResult  m = fastest(p, c);
  CHECK(m.argmax == Approx(2 * M_PI / 0.0666667).epsilon(1e-5));
  CHECK(m.value == Approx(1.67).epsilon(1e-9));
  CHECK(c.curvature < 0);
  std::cout << "drag: eta " << c.eta << " Pa s, g_eff " << c.g_eff << " m/s^2, " << c.iterations << " iterations\n";
}

TEST_CASE("Box calibration with drag and the thesis' vibration reproduces (lambda_c, n_c)")
{
  const auto           p = box(4652, 17841, 2704, 11000, Inertia::included);
  const Vibration      v{1e-3, 10.0};
  const BoxCalibration c = calibrate_box(p, 0.0666667, 1.67, v);
  const MaximumResult  m = fastest(p, c, v);
  CHECK(m.argmax == Approx(2 * M_PI / 0.0666667).epsilon(1e-4));
  CHECK(m.value == Approx(1.67).epsilon(1e-8));
  std::cout << "drag + vibration: eta " << c.eta << " Pa s, g_eff " << c.g_eff << " m/s^2, " << c.iterations
            << " iterations\n";
}
