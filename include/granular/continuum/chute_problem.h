#ifndef granular_continuum_chute_problem_h
#define granular_continuum_chute_problem_h

/**
 * @file
 * The steady inclined-chute set-up shared by the chute_flow scene and the
 * tests: a 2D layer of depth h, x along the slope (periodic), y normal to
 * it, no-slip base (id 2), traction-free surface (id 3), gravity
 * g (sinθ, −cosθ), square cells (cells_along_slope × cells_across_depth).
 * The pressure entering the law is the full solution pressure — no
 * lithostatic split — floored at minimum_pressure (viscosity_law_material.h).
 */

#include <granular/continuum/stokes_problem.h>
#include <granular/continuum/viscosity_law_material.h>
#include <granular/continuum/exact_solutions.h>
#include <granular/rheology/viscosity_law.h>

#include <memory>
#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace granular::continuum
{
  struct ChuteSetup
  {
    double       depth              = 0.01;   ///< h [m]
    double       angle              = 0.45;   ///< θ [rad]
    double       bulk_density       = 1470.0; ///< φ ρ_p [kg/m^3]
    double       gravity            = 9.81;   ///< |g| [m/s^2]
    unsigned int cells_across_depth = 16;
    unsigned int cells_along_slope  = 2;
    double       minimum_pressure   = 1e-6;   ///< P_min [Pa]
    double       grain_diameter     = 0.0;    ///< d [m], for the I output only
    double       particle_density   = 2500.0; ///< ρ_p [kg/m^3], for the I output only
    /// Gmsh coarse mesh of [0, length()] × [0, depth] (meshes/); empty: the
    /// uniform cells_along_slope × cells_across_depth box.
    std::string  mesh_file;
    unsigned int global_refinements = 0;
    double       solid_fraction     = 0.6; ///< φ [-]; bulk_density = φ ρ_p
    /// Length of the box along the slope [m]; 0: square cells (the default
    /// of every scene, see length()). A scene that needs long boxes on few
    /// cells sets it (cells then are not square).
    double       box_length         = 0.0;

    /// Declares the layer's entries (Depth, Inclination, Solid fraction,
    /// Gravity, Particle density, Cells across depth, Cells along slope,
    /// Minimum pressure, Mesh file) in the current subsection: one set of
    /// names and ranges for every chute scene.
    static void declare_parameters(dealii::ParameterHandler &prm);
    /// Reads them from the current subsection, named `section` in messages
    /// (the mesh file resolved as input_file_path does); bulk_density =
    /// φ · Particle density.
    void parse_parameters(dealii::ParameterHandler &prm, const std::string &section);
    /// The grains of a μ(I) law replace Particle density (and give d).
    void set_grains(double grain_density, double diameter);
    continuum::ChuteGeometry geometry() const { return {depth, angle, solid_fraction, gravity}; }

    /// Length of the periodic box along the slope [m]: box_length if set,
    /// else the one that makes the cells square.
    double length() const { return box_length > 0 ? box_length : depth * cells_along_slope / cells_across_depth; }
  };

  /// The chute's material data: bulk density, gravity g (sinθ along x,
  /// −cosθ along the bed normal, axis dim − 1), pressure floor, grains.
  template <int dim>
  typename ViscosityLawMaterial<dim>::Parameters chute_material_parameters(const ChuteSetup &setup);

  /// A ready-to-run chute problem; throws InputError for bad values.
  std::unique_ptr<StokesProblem<2>> make_chute_problem(MPI_Comm                                      comm,
                                                       const ChuteSetup                             &setup,
                                                       std::shared_ptr<const rheology::ViscosityLaw> law,
                                                       const StokesParameters                         &settings);
} // namespace granular::continuum

#endif
