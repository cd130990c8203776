// The explicit table of scenes: one row per scene (name, description, factory).
// Adding a scene: write src/scenes/<name>.cc with a make_<name>_scene()
// factory, declare it below, and add one row.
#include <granular/scenes/scene_table.h>

namespace granular
{
  std::unique_ptr<Scene> make_rayleigh_taylor_scene();
  std::unique_ptr<Scene> make_dispersion_scene();
  std::unique_ptr<Scene> make_chute_flow_scene();
  std::unique_ptr<Scene> make_chute_startup_scene();
  std::unique_ptr<Scene> make_chute_ill_posedness_scene();
  std::unique_ptr<Scene> make_dem_shear_cell_scene();
  std::unique_ptr<Scene> make_dem_chute_scene();
  std::unique_ptr<Scene> make_dem_fingering_scene();
  std::unique_ptr<Scene> make_plane_shear_scene();
  std::unique_ptr<Scene> make_bingham_poiseuille_scene();

  const std::vector<SceneInfo> &scene_table()
  {
    static const std::vector<SceneInfo> table = {
      {"rayleigh_taylor",
       "Two-phase continuum Rayleigh-Taylor fingering of a heavy granular layer over a light one in a "
       "fluidised bed (thesis ch. 6): adaptive FE flow + advected phase, interface spectrum, n(k), "
       "k_c, onset, Y; beside the linear theory for the same box.",
       &make_rayleigh_taylor_scene},
      {"dispersion",
       "Linear stability of the granular Rayleigh-Taylor interface: n(k), lambda_c, "
       "viscosity inversion and calibration, yield criterion (thesis ch. 6, app. 6A).",
       &make_dispersion_scene},
      {"chute_flow",
       "Steady mu(I) flow down an incline (continuum Stokes solver) against the Bagnold "
       "profile; refinement study with error against wall time.",
       &make_chute_flow_scene},
      {"chute_startup",
       "Start-up from rest of the mu(I) chute flow (continuum solver, adaptive BDF2, "
       "checkpoint/restart) against the 1D ARKode reference; time-accuracy study.",
       &make_chute_startup_scene},
      {"chute_ill_posedness",
       "Refinement test of Barker et al. (2015): a perturbed low-I chute flow on finer and "
       "finer meshes; the plain mu(I) law blows up faster, the Barker-Gray law converges.",
       &make_chute_ill_posedness_scene},
      {"dem_shear_cell",
       "Pressure-controlled DEM plane shear between rough walls at a sweep of inertial "
       "numbers, each to steady state; CG bulk -> mu(I), phi(I) fits -> calibration.prm.",
       &make_dem_shear_cell_scene},
      {"dem_chute",
       "DEM flow down a rough incline (Silbert et al. 2001 set-up) to steady state; CG "
       "profiles, Bagnold fit, bulk phi, comparison with the continuum mu(I) chute.",
       &make_dem_chute_scene},
      {"dem_fingering",
       "DEM Rayleigh-Taylor fingering of a heavy-small layer over a light-large one in a vibrated, "
       "gas-fluidized bed (mean-field gas, thesis ch. 6), or of a LIGGGHTS/LAMMPS dump series: "
       "species CG interface, spectrum, n(k), k_c, onset, Y.",
       &make_dem_fingering_scene},
      {"dem_intruder_chute", "Lift on one intruder on a virtual spring in a DEM chute flow (thesis ch. 5): reference and intruder runs, spring force, CG dP/P_0 and dT/T_0, the lift model and the comparison models.", [] { extern std::unique_ptr<Scene> make_dem_intruder_chute_scene(); return make_dem_intruder_chute_scene(); }},
      {"dem_intruder_vibrated", "Buoyancy on one intruder on a virtual spring in a DEM bed vibrated through its side walls (thesis ch. 4), convection-free or with wall friction: spring force, Voronoi phi_I and local phi, the generalised and classic Archimedes models and the hydrostatic one (the CG pressure gradient times the Voronoi volume, Eq. 4.12).", [] { extern std::unique_ptr<Scene> make_dem_intruder_vibrated_scene(); return make_dem_intruder_vibrated_scene(); }},
      {"plane_shear",
       "Simple shear of a mu(I) layer between plates at imposed normal stress (continuum "
       "Stokes solver): uniform I, checks tau/P = mu(I), the linear profile and phi(I).",
       &make_plane_shear_scene},
      {"bingham_poiseuille",
       "Pressure-driven regularised Bingham channel (continuum Stokes solver) against the "
       "exact plug solution; study of the error against epsilon, mesh and wall time.",
       &make_bingham_poiseuille_scene},
    };
    return table;
  }
} // namespace granular
