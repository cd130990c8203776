#include <granular/dem/bed.h>
#include <granular/dem/chute.h>

#include <algorithm>
#include <cmath>

namespace granular::dem
{
  Chute build_chute(const ChuteGeometry &c, const std::vector<Material> &species, const SpeciesSize &bed_size,
                    const SpringCoefficients &springs, const ContactModelKeywords &model,
                    const DemSystemOptions &settings_in, std::mt19937_64 &rng, double extra_height)
  {
    const double d = bed_size.diameter, d_max = d * (1.0 + bed_size.polydispersity);
    const double g = settings_in.gravity.norm(), theta = c.inclination * M_PI / 180.0;
    const double Lx = c.length * d, Ly = c.width * d, A = Lx * Ly;
    const double d_w = c.base_diameter * d;
    std::uniform_real_distribution<double> unit(-1.0, 1.0);

    // Touching square lattice of the base (holes of (√2 − 1) d_w, too small
    // for a sphere of d for d_w ≤ 2 d) or random placement; a flat wall
    // under it so that nothing can leave the box.
    const std::size_t n_mobile = std::size_t(
      std::round(c.initial_solid_fraction * A * c.depth * d / (M_PI / 6.0 * d * d * d)));
    const double sz = 1.05 * d_max; // loose lattice spacing
    const int    nmx = std::max(1, int(std::floor(Lx / sz))), nmy = std::max(1, int(std::floor(Ly / sz)));
    const int    nmz = int((n_mobile + std::size_t(nmx * nmy) - 1) / std::size_t(nmx * nmy));
    const double z_floor0 = d_w * (1.0 + c.base_roughness); // base sphere tops at most here
    Domain box;
    box.lo       = Vector3(0, 0, -0.5 * d);
    box.hi       = Vector3(Lx, Ly, z_floor0 + (nmz + 2) * sz + 2.0 * c.depth * d + 10.0 * d + extra_height);
    box.periodic = {{true, true, false}};

    DemSystemOptions settings = settings_in;
    settings.gravity     = g * Vector3(std::sin(theta), 0.0, -std::cos(theta));
    Chute chute{DemSystem(box, species, springs, model, settings), {}, n_mobile, d, Lx, Ly};
    DemSystem &sys = chute.system;
    PlaneWall  floor;
    floor.point  = Vector3::Zero();
    floor.normal = Vector3::UnitZ();
    sys.add_wall(floor);
    RoughBase base;
    base.kind      = c.base;
    base.diameter  = d_w;
    base.roughness = c.base_roughness;
    base.coverage  = c.base_coverage;
    chute.base     = add_rough_base(sys, box.lo, box.hi, base, rng);
    LooseLattice lattice; // nmx x nmy sites per layer, sz apart
    lattice.lo      = Vector3(0, 0, z_floor0 + 0.5 * sz + 0.05 * d);
    lattice.hi      = Vector3(Lx, Ly, 0);
    lattice.spacing = sz;
    for (const Vector3 &site : lattice.sites(n_mobile))
      sys.add_particle(0, 0.5 * bed_size.sample_diameter(rng), site,
                       0.05 * std::sqrt(g * d) * Vector3(unit(rng), unit(rng), unit(rng)));
    return chute;
  }

  FlowState mean_flow_state(const ParticleSet &p)
  {
    double m = 0, px = 0, e = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.moving(i))
        {
          m += p.mass[i];
          px += p.mass[i] * p.v[i].x();
          e += 0.5 * p.mass[i] * p.v[i].squaredNorm();
        }
    return {px / m, e / m};
  }
} // namespace granular::dem
