// The gas' drag on the grains' motion (FluidizationModel::drag_friction):
// the Koch–Hill drag linearised about grains at rest, with the gas going
// straight up each column.
#include <granular/fluidization/fluidization_model.h>
#include <granular/fluidization/koch_hill.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::fluidization;

namespace
{
  FluidizationModel koch_hill_at(double U)
  {
    FluidizationModel m;
    m.motion_drag          = MotionDrag::koch_hill;
    m.superficial_velocity = U;
    return m;
  }
} // namespace

TEST_CASE("motion drag: Koch-Hill linearised along and across the gas flow", "[fluidization]")
{
  // A region moving with u_z changes the column's gas velocity to
  // (U − φ u_z)/ε, so its slip by −u_z/ε; across, the gas does not move
  // and the slip changes by −u_x. The drag per bulk volume φ f(w)/V then
  // changes by −φ f'(w₀) u_z/ε along and −φ (f(w₀)/w₀) u_x across (the
  // magnitude of a slip vector tilted from w₀ changes only at second order).
  const GasProperties gas;
  for (const Grains g : {Grains{1.16e-3, 6000, 0.6}, Grains{1.7e-3, 2500, 0.6}, Grains{0.5e-3, 2500, 0.55}})
    {
      const double phi = g.solid_fraction, eps = 1 - phi, w0 = 1.13 / eps, dw = 1e-6 * w0;
      const auto   f   = [&](double w) { return koch_hill_drag_per_volume(g.diameter, phi, w, gas); };
      const DragFriction beta = koch_hill_at(1.13).drag_friction(g, true);
      CHECK(beta.vertical == Approx(phi * (f(w0 + dw) - f(w0 - dw)) / (2 * dw) / eps).epsilon(1e-8));
      CHECK(beta.lateral == Approx(phi * f(w0) / w0).epsilon(1e-12));
    }
  // The thesis' grains at U = 1.13 m/s (the values docs/theory/stability.md quotes).
  CHECK(koch_hill_at(1.13).drag_friction({1.16e-3, 6000, 0.6}, true).lateral == Approx(4652).epsilon(5e-4));
  CHECK(koch_hill_at(1.13).drag_friction({1.16e-3, 6000, 0.6}, true).vertical == Approx(17841).epsilon(5e-4));
  CHECK(koch_hill_at(1.13).drag_friction({1.7e-3, 2500, 0.6}, false).lateral == Approx(2704).epsilon(5e-4));
  CHECK(koch_hill_at(1.13).drag_friction({1.7e-3, 2500, 0.6}, false).vertical == Approx(11000).epsilon(5e-4));
}

TEST_CASE("motion drag: none is zero, prescribed is isotropic per medium", "[fluidization]")
{
  FluidizationModel m;
  CHECK(m.drag_friction({}, true).lateral == 0);
  m.motion_drag = MotionDrag::prescribed;
  m.heavy_drag = 3000, m.light_drag = 700;
  CHECK(m.drag_friction({}, true).lateral == 3000);
  CHECK(m.drag_friction({}, true).vertical == 3000);
  CHECK(m.drag_friction({}, false).vertical == 700);
}

TEST_CASE("vibration: the step that resolves the period", "[fluidization]")
{
  FluidizationModel m;
  CHECK(std::isinf(m.vibration_time_step()));
  m.vibration_amplitude = 1e-3, m.vibration_frequency = 10, m.vibration_steps_per_period = 40;
  CHECK(m.vibration_time_step() == Approx(2.5e-3).epsilon(1e-15));
}
