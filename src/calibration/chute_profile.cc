#include <granular/calibration/chute_profile.h>

#include <algorithm>
#include <cmath>

namespace granular::calibration
{
  cg::CoarseGrainer chute_profile_grainer(const dem::ParticleSet &particles, double z_base, double diameter,
                                          double width)
  {
    double z_top = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
      if (particles.moving(i))
        z_top = std::max(z_top, particles.x[i].z());
    const double z_lo = z_base - 0.5 * diameter, z_hi = z_top + 3.0 * diameter;
    cg::CoarseGrainingOptions o;
    o.kernel            = cg::KernelType::gaussian;
    o.width             = width;
    o.velocity_gradient = true;
    const int n_points  = 1 + int(std::ceil((z_hi - z_lo) / (0.25 * diameter)));
    return cg::CoarseGrainer(o, cg::EvaluationSet::profile(2, z_lo, z_hi, n_points));
  }

  ChuteProfile chute_profile(const cg::CoarseGrainer &grainer, const cg::TimeAverage &average)
  {
    const auto  &pts = grainer.evaluation_set().points;
    const std::size_t n = pts.size();
    ChuteProfile p;
    p.z.resize(n);
    p.solid_fraction.resize(n);
    p.velocity.resize(n);
    p.normal_stress.resize(n);
    p.shear_stress.resize(n);
    p.pressure.resize(n);
    p.shear_rate.resize(n);
    const std::size_t c_phi = average.column("phi"), c_u = average.column("ux_m_per_s"),
                      c_szz = average.column("szz_Pa"), c_sxz = average.column("sxz_Pa"),
                      c_P = average.column("P_Pa"), c_g = average.column("dux_dz_per_s");
    for (std::size_t k = 0; k < n; ++k)
      {
        p.z[k]              = pts[k].z();
        p.solid_fraction[k] = average.mean(k, c_phi);
        p.velocity[k]       = average.mean(k, c_u);
        p.normal_stress[k]  = average.mean(k, c_szz);
        p.shear_stress[k]   = -average.mean(k, c_sxz);
        p.pressure[k]       = average.mean(k, c_P);
        p.shear_rate[k]     = average.mean(k, c_g);
      }
    return p;
  }

  double crossing_from_above(const std::vector<double> &z, const std::vector<double> &phi, double level)
  {
    for (std::size_t k = z.size() - 1; k > 0; --k)
      if (phi[k - 1] >= level && phi[k] < level)
        return z[k - 1] + (level - phi[k - 1]) / (phi[k] - phi[k - 1]) * (z[k] - z[k - 1]);
    return z.back();
  }

  ChuteSurface chute_free_surface(const ChuteProfile &profile, double z_base, double margin, double height,
                                  double solid_fraction)
  {
    ChuteSurface s{height, solid_fraction, false};
    const std::vector<double> &z = profile.z, &phi = profile.solid_fraction;
    for (int it = 0; it < 4; ++it)
      {
        double sum = 0;
        int    n   = 0;
        for (std::size_t k = 0; k < z.size(); ++k)
          if (z[k] >= z_base + margin && z[k] <= s.height - margin)
            {
              sum += phi[k];
              ++n;
            }
        if (n == 0)
          return s;
        s.solid_fraction = sum / n;
        s.height         = crossing_from_above(z, phi, 0.5 * s.solid_fraction);
      }
    s.found = true;
    return s;
  }

  ChuteBulk chute_bulk(const ChuteProfile &profile, const ChuteSurface &surface, double z_base, double margin,
                       double diameter, double density, double gravity, double inclination,
                       const rheology::MuOfIParameters &law)
  {
    const ChuteProfile &p = profile;
    const double        h = surface.height, phi_b = surface.solid_fraction;
    ChuteBulk           b;
    int                 n = 0;
    for (std::size_t k = 0; k < p.z.size(); ++k)
      if (p.z[k] >= z_base + margin && p.z[k] <= h - margin)
        {
          const double I = std::abs(p.shear_rate[k]) * diameter / std::sqrt(p.pressure[k] / density);
          b.friction_normal += p.shear_stress[k] / p.normal_stress[k];
          b.friction_pressure += p.shear_stress[k] / p.pressure[k];
          b.inertial_number += I;
          b.friction_residual += p.shear_stress[k] / p.pressure[k] - law.friction(I);
          const double hydro  = density * phi_b * gravity * std::cos(inclination) * (h - p.z[k]);
          b.hydrostatic_error = std::max(b.hydrostatic_error, std::abs(p.normal_stress[k] - hydro) / hydro);
          ++n;
        }
    b.friction_normal /= n;
    b.friction_pressure /= n;
    b.inertial_number /= n;
    b.friction_residual /= n;
    return b;
  }
} // namespace granular::calibration
