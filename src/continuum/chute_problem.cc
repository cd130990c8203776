// The inclined-chute set-up (see the header): geometry, boundary ids and
// the tilted gravity in one place for the scene and the tests.
#include <granular/continuum/chute_problem.h>
#include <granular/continuum/gmsh_file.h>
#include <granular/continuum/viscosity_law_material.h>
#include <granular/core/errors.h>
#include <granular/core/parameter_file.h>

#include <deal.II/base/parameter_handler.h>

#include <cmath>

namespace granular::continuum
{
  void ChuteSetup::declare_parameters(dealii::ParameterHandler &prm)
  {
    namespace Patterns = dealii::Patterns;
    prm.declare_entry("Depth", "0.01", Patterns::Double(1e-6, 1e3), "[m] Layer depth h.");
    prm.declare_entry("Inclination", "25.8", Patterns::Double(0, 89),
                      "[deg] Slope angle θ. Steady flow needs μ_s < tanθ < μ_2 (21.3°–32.6° for "
                      "the glass-bead defaults).");
    prm.declare_entry("Solid fraction", "0.6", Patterns::Double(1e-3, 0.999),
                      "[-] Uniform solid fraction φ; bulk density φ ρ_p.");
    prm.declare_entry("Gravity", "9.81", Patterns::Double(0, 1e3), "[m/s^2] |g|.");
    prm.declare_entry("Particle density", "2450", Patterns::Double(1e-3, 1e5),
                      "[kg/m^3] ρ_p for laws other than mu(I) (mu(I) uses its Grain density).");
    prm.declare_entry("Cells across depth", "16", Patterns::Integer(1, 4096),
                      "[-] Cells over h (on the first, coarsest mesh of a study).");
    prm.declare_entry("Cells along slope", "2", Patterns::Integer(1, 1024),
                      "[-] Cells along the periodic direction (square cells).");
    prm.declare_entry("Minimum pressure", "1e-6", Patterns::Double(1e-300, 1e9),
                      "[Pa] Floor applied to the solution pressure before the law sees it "
                      "(the free surface has P = 0).");
    prm.declare_entry("Mesh file", "", Patterns::Anything(),
                      "[-] Gmsh coarse mesh (e.g. ../meshes/chute-graded.msh, relative to the parameter file that sets it) "
                      "spanning [0, h Cells along slope/Cells across depth] x [0, h] with the box's "
                      "face ids as physical tags; empty: uniform square cells. With a file, mesh m of "
                      "a refinement study is it refined m times.");
  }

  void ChuteSetup::parse_parameters(dealii::ParameterHandler &prm, const std::string &section)
  {
    depth              = prm.get_double("Depth");
    angle              = prm.get_double("Inclination") * M_PI / 180;
    solid_fraction     = prm.get_double("Solid fraction");
    gravity            = prm.get_double("Gravity");
    particle_density   = prm.get_double("Particle density");
    cells_across_depth = prm.get_integer("Cells across depth");
    cells_along_slope  = prm.get_integer("Cells along slope");
    minimum_pressure   = prm.get_double("Minimum pressure");
    bulk_density       = solid_fraction * particle_density;
    mesh_file.clear();
    if (const std::string mesh = prm.get("Mesh file"); !mesh.empty())
      {
        mesh_file = input_file_path(mesh, section + "/Mesh file").string();
        check_gmsh_file(mesh_file, 2); // before anything is written
      }
  }

  void ChuteSetup::set_grains(double grain_density, double diameter)
  {
    particle_density = grain_density;
    grain_diameter   = diameter;
    bulk_density     = solid_fraction * particle_density;
  }

  template <int dim>
  typename ViscosityLawMaterial<dim>::Parameters chute_material_parameters(const ChuteSetup &setup)
  {
    typename ViscosityLawMaterial<dim>::Parameters p;
    p.bulk_density         = setup.bulk_density;
    p.gravity[0]           = setup.gravity * std::sin(setup.angle);
    p.gravity[dim - 1]     = -setup.gravity * std::cos(setup.angle);
    p.minimum_pressure     = setup.minimum_pressure;
    p.grain_diameter       = setup.grain_diameter;
    p.particle_density     = setup.particle_density;
    return p;
  }

  template ViscosityLawMaterial<2>::Parameters chute_material_parameters<2>(const ChuteSetup &);
  template ViscosityLawMaterial<3>::Parameters chute_material_parameters<3>(const ChuteSetup &);

  std::unique_ptr<StokesProblem<2>> make_chute_problem(MPI_Comm                                      comm,
                                                       const ChuteSetup                             &setup,
                                                       std::shared_ptr<const rheology::ViscosityLaw> law,
                                                       const StokesParameters                         &settings)
  {
    if (!(setup.depth > 0) || !(setup.angle >= 0 && setup.angle < M_PI / 2) || !(setup.gravity >= 0) ||
        setup.cells_across_depth < 1 || setup.cells_along_slope < 1)
      throw InputError("chute: depth must be > 0 [m], angle in [0, 90) degrees, gravity >= 0 [m/s^2], "
                       "cell counts >= 1");
    auto material = std::make_shared<ViscosityLawMaterial<2>>(std::move(law), chute_material_parameters<2>(setup));

    BoxGeometry box;
    box.lower       = {0.0, 0.0};
    box.upper       = {setup.length(), setup.depth};
    box.repetitions = {setup.cells_along_slope, setup.cells_across_depth};
    box.mesh_file          = setup.mesh_file;
    box.global_refinements = setup.global_refinements;
    const auto bcs = parse_boundary_conditions("0: periodic, 1: periodic, 2: no slip, 3: traction free", 2);
    return std::make_unique<StokesProblem<2>>(comm, box, bcs, material, settings);
  }
} // namespace granular::continuum
