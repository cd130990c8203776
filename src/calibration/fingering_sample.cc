#include <granular/calibration/fingering_sample.h>

#include <granular/analysis/grid_field.h>
#include <granular/cg/coarse_grainer.h>
#include <granular/core/errors.h>

#include <algorithm>
#include <cmath>

namespace granular::calibration
{
  FingeringSampleResult sample_fingering(const cg::Snapshot &frame, const FingeringGrid &g, const double offset)
  {
    const int         up = g.dimension == 2 ? 1 : 2;
    const auto        count = [&](double L, std::size_t minimum) {
      return std::max<std::size_t>(minimum, std::size_t(std::lround(L / g.spacing)));
    };
    const std::size_t nx = count(g.x_hi - g.x_lo, 8), nz = count(g.z_hi - g.z_lo, 4);
    const std::size_t ny = g.dimension == 3 ? count(g.y_hi - g.y_lo, 1) : 1;
    Eigen::Vector3d   lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
    lo[0] = g.x_lo, hi[0] = g.x_hi;
    lo[up] = g.z_lo + offset, hi[up] = g.z_hi + offset;
    std::array<int, 3> n{{int(nx), 1, 1}};
    n[up] = int(nz);
    if (g.dimension == 3)
      lo[1] = g.y_lo, hi[1] = g.y_hi, n[1] = int(ny);

    cg::CoarseGrainingOptions o;
    o.kernel        = cg::KernelType::gaussian;
    o.width         = g.width;
    o.dimension     = g.dimension;
    o.species_types = {g.upper_type};
    const cg::CoarseGrainer   grainer(o, cg::EvaluationSet::grid(lo, hi, n));
    const std::vector<cg::Fields> f = grainer.evaluate(frame);

    // Column-major (i, k) averages over the depth j. Grid order: x fastest,
    // then the second index, then the third (evaluation_set.h).
    const auto at = [&](std::size_t i, std::size_t j, std::size_t k) -> const cg::Fields & {
      return g.dimension == 2 ? f[k * nx + i] : f[(k * ny + j) * nx + i];
    };
    analysis::GridField field;
    field.nx = nx, field.nz = nz;
    field.dx = (g.x_hi - g.x_lo) / double(nx), field.dz = (g.z_hi - g.z_lo) / double(nz);
    field.x0 = g.x_lo + 0.5 * field.dx, field.z0 = g.z_lo + 0.5 * field.dz;
    field.x_sampling = analysis::Sampling::cell_centres;
    field.values.assign(nx * nz, analysis::empty_cell);
    std::vector<double> pressure(nx * nz, 0.0);
    FingeringSampleResult r;
    double                phi_sum = 0;
    std::size_t           filled  = 0;
    double                pk_upper = 0, pk_lower = 0;
    std::size_t           n_upper = 0, n_lower = 0;
    const double          to_pa   = g.dimension == 2 ? 1.0 / g.disk_thickness : 1.0;
    for (std::size_t k = 0; k < nz; ++k)
      for (std::size_t i = 0; i < nx; ++i)
        {
          double phi = 0, phi_u = 0, P = 0, Pk = 0;
          for (std::size_t j = 0; j < ny; ++j)
            {
              const cg::Fields &c = at(i, j, k);
              phi += c.solid_fraction, phi_u += c.species_solid_fraction.at(0), P += c.pressure(g.dimension);
              Pk += c.pressure(g.dimension) - c.contact_pressure(g.dimension);
            }
          phi /= double(ny), phi_u /= double(ny), P /= double(ny), Pk /= double(ny);
          pressure[k * nx + i] = P * to_pa;
          if (phi > g.empty_solid_fraction)
            {
              const double fraction = std::clamp(phi_u / phi, 0.0, 1.0);
              field.values[k * nx + i] = fraction;
              phi_sum += phi, ++filled;
              if (fraction > 0.9)
                pk_upper += Pk * to_pa, ++n_upper;
              else if (fraction < 0.1)
                pk_lower += Pk * to_pa, ++n_lower;
            }
        }
    if (filled == 0)
      throw NumericalFailure("dem_fingering: no grid cell holds particles at t = " + std::to_string(frame.time) +
                             " s (the bed left the analysis grid)");
    r.solid_fraction = phi_sum / double(filled);
    r.kinetic_pressure_upper = n_upper ? pk_upper / double(n_upper) : 0.0;
    r.kinetic_pressure_lower = n_lower ? pk_lower / double(n_lower) : 0.0;
    // Empty cells (voids, above the bed) take the value below them; at the
    // bottom of a column, the first value above.
    for (std::size_t i = 0; i < nx; ++i)
      {
        double last = analysis::empty_cell;
        for (std::size_t k = 0; k < nz; ++k)
          {
            double &v = field.values[k * nx + i];
            if (analysis::is_empty(v))
              v = last;
            else
              last = v;
          }
        for (std::size_t k = nz; k-- > 0;)
          {
            double &v = field.values[k * nx + i];
            if (analysis::is_empty(v))
              v = last;
            else
              last = v;
          }
        if (analysis::is_empty(last))
          for (std::size_t k = 0; k < nz; ++k)
            field.values[k * nx + i] = 1.0; // an empty column: the upper medium
      }
    r.profile  = analysis::extract_interface(field, 0.5, g.wall_margin);
    r.spectrum = analysis::amplitude_spectrum(
      g.spectrum_from_contour ? r.profile : analysis::equivalent_height_interface(field, g.wall_margin),
      analysis::Basis::cosine);
    // The pressure on the interface: linear in z along each column.
    double sum = 0;
    for (std::size_t p = 0; p < r.profile.x.size(); ++p)
      {
        const std::size_t i = std::min(nx - 1, std::size_t(std::lround((r.profile.x[p] - field.x0) / field.dx)));
        const double      s = std::clamp((r.profile.z[p] - field.z0) / field.dz, 0.0, double(nz - 1));
        const std::size_t k = std::min(nz - 2, std::size_t(s));
        const double      a = s - double(k);
        sum += (1 - a) * pressure[k * nx + i] + a * pressure[(k + 1) * nx + i];
      }
    r.pressure = r.profile.x.empty() ? 0.0 : sum / double(r.profile.x.size());
    // Volume-weighted mean heights of the two media.
    double zu = 0, vu = 0, zl = 0, vl = 0;
    for (const cg::Particle &q : frame.particles)
      {
        const double v = g.dimension == 2 ? q.radius * q.radius : q.radius * q.radius * q.radius;
        const double z = q.position[up] - offset;
        (q.type == g.upper_type ? zu : zl) += v * z;
        (q.type == g.upper_type ? vu : vl) += v;
      }
    r.mean_height_upper = vu > 0 ? zu / vu : 0.0;
    r.mean_height_lower = vl > 0 ? zl / vl : 0.0;
    return r;
  }

  double kinetic_energy(const cg::Snapshot &frame)
  {
    double e = 0;
    for (const cg::Particle &q : frame.particles)
      e += 0.5 * q.mass * q.velocity.squaredNorm();
    return e;
  }
} // namespace granular
