#include <granular/dem/bed.h>
#include <granular/dem/rough_base.h>
#include <granular/dem/servo.h>
#include <granular/dem/shear_cell.h>

#include <algorithm>
#include <cmath>

namespace granular::dem
{
  namespace
  {
    double mean_height(const DemSystem &system, std::size_t first, std::size_t count)
    {
      double z = 0;
      for (std::size_t k = 0; k < count; ++k)
        z += system.particles().x[first + k].z();
      return z / double(count);
    }
  } // namespace

  double ShearCell::top_height() const { return mean_height(system, top_members.front(), n_wall); }

  double ShearCell::gap() const { return top_height() - z_bottom; }

  ShearCell build_shear_cell(const ShearCellGeometry &c, const std::vector<Material> &species,
                             const SpeciesSize &size, const SpringCoefficients &springs,
                             const ContactModelKeywords &model, const DemSystemOptions &settings, double speed,
                             std::mt19937_64 &rng)
  {
    const double d = size.diameter, polydispersity = size.polydispersity;
    const double Lx = c.length_x * d, Ly = c.length_y * d;
    const double d_max = d * (1.0 + polydispersity);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);

    Domain box;
    box.lo       = Vector3(0, 0, -2.0 * d);
    box.hi       = Vector3(Lx, Ly, 3.0 * c.height * d + 4.0 * d);
    box.periodic = {{true, true, false}};
    ShearCell  cell{DemSystem(box, species, springs, model, settings), 0, {}, 0, 0, 0.0, 0.0};
    DemSystem &sys = cell.system;

    const int nwx = std::max(1, int(std::round(c.length_x))), nwy = std::max(1, int(std::round(c.length_y)));
    auto add_wall_layer = [&](double z0) {
      return add_staggered_glued_layer(sys, box.lo, box.hi, nwx, nwy, z0, 0.5 * d, c.wall_roughness * d, 0, rng);
    };
    add_wall_layer(0.0);
    const int    nmx = std::max(1, int(std::floor(Lx / (1.05 * d_max))));
    const int    nmy = std::max(1, int(std::floor(Ly / (1.05 * d_max))));
    const double sz  = 1.05 * d_max;
    const int    nmz = std::max(2, int(std::round(c.height * d / sz)));
    const double z_first = (0.5 + c.wall_roughness) * d + 0.5 * d_max + 0.05 * d;
    LooseLattice lattice; // nmx x nmy sites per layer, sz apart
    lattice.lo      = Vector3(0, 0, z_first);
    lattice.hi      = Vector3(Lx, Ly, 0);
    lattice.spacing = sz;
    for (const Vector3 &site : lattice.sites(std::size_t(nmx * nmy * nmz)))
      {
        const double  r = 0.5 * d * (1.0 + polydispersity * unit(rng));
        const Vector3 v = 0.01 * speed * Vector3(unit(rng), unit(rng), unit(rng));
        sys.add_particle(0, r, site, v);
      }
    const double z_top0 = z_first + (nmz - 1) * sz + 0.5 * d_max + (0.5 + c.wall_roughness) * d + 0.05 * d;
    cell.top_members = add_wall_layer(z_top0);
    cell.top_group   = sys.add_glued_group(cell.top_members);
    cell.n_mobile    = std::size_t(nmx * nmy * nmz);
    cell.n_wall      = std::size_t(nwx * nwy);
    cell.z_bottom    = mean_height(sys, 0, cell.n_wall);
    for (const auto i : cell.top_members)
      cell.top_mass += sys.particles().mass[i];
    return cell;
  }

  double advance_with_servo(ShearCell &cell, LoadServo &servo, const std::size_t steps,
                            const std::function<double(double t)> &x_velocity)
  {
    DemSystem   &sys       = cell.system;
    const double dt        = sys.time_step();
    double       mean_load = 0;
    for (std::size_t s = 0; s < steps; ++s)
      {
        sys.step();
        const double f = sys.group_force(cell.top_group).z();
        mean_load += f / double(steps);
        sys.set_group_velocity(cell.top_group, Vector3(x_velocity(sys.time()), 0, servo.update(f, dt)));
      }
    return mean_load;
  }

  double typical_contact_stiffness(const ContactModelKeywords &model, const Material &material,
                                   const SpringCoefficients &springs, double d, double force)
  {
    if (model.normal == "hertz/material")
      {
        const double Y = material.youngs_modulus / (2.0 * (1.0 - material.poisson_ratio * material.poisson_ratio));
        const double R = 0.25 * d, F = force;
        const double delta = std::pow(3.0 * F / (4.0 * Y * std::sqrt(R)), 2.0 / 3.0);
        return 2.0 * Y * std::sqrt(R * delta);
      }
    if (model.normal == "hertz")
      return 1.5 * springs.K_n * std::sqrt(std::pow(force / springs.K_n, 2.0 / 3.0));
    return springs.k_n;
  }
} // namespace granular::dem
