// Mean-field gas through a DEM bed (gas_mean_field.h): binned void
// fraction, interstitial velocity, Koch–Hill drag and column pressures.
#include <granular/core/errors.h>
#include <granular/dem/bed.h>
#include <granular/dem/gas_mean_field.h>
#include <granular/dem/particles.h>
#include <granular/dem/system.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace granular::dem
{
  double disk_equivalent_solid_fraction(const double area_fraction)
  {
    const double a = std::max(0.0, area_fraction);
    return 2.0 / std::sqrt(M_PI * std::sqrt(3.0)) * a * std::sqrt(a);
  }

  GasMeanField::GasMeanField(const DemSystem &system, const GasMeanFieldOptions &settings) : s(settings)
  {
    if (!(std::isfinite(s.superficial_velocity) && s.superficial_velocity >= 0))
      throw InputError("gas mean field: superficial velocity must be finite and >= 0, got " +
                       std::to_string(s.superficial_velocity) + " m/s");
    if (!(s.cell_size > 0 && std::isfinite(s.cell_size)))
      throw InputError("gas mean field: cell size must be > 0, got " + std::to_string(s.cell_size) + " m");
    if (!(s.maximum_solid_fraction > 0 && s.maximum_solid_fraction < 1))
      throw InputError("gas mean field: maximum solid fraction must lie in (0, 1)");
    dimension = system.settings().dimension;
    up        = up_axis(system);
    gravity   = system.settings().gravity.norm();
    for (const Material &m : system.species())
      density.push_back(m.density);
    std::vector<int> horizontal;
    for (int a = 0; a < dimension; ++a)
      if (a != up)
        horizontal.push_back(a);
    axis_h = horizontal.at(0);
    axis_d = dimension == 3 ? horizontal.at(1) : 2;
    const auto cells = [&](int a) {
      const double L = s.hi[a] - s.lo[a];
      if (!(L > 0))
        throw InputError("gas mean field: the container's extent along axis " + std::to_string(a) +
                         " must be > 0");
      return std::max<std::size_t>(1, std::size_t(std::lround(L / s.cell_size)));
    };
    n_h  = cells(axis_h);
    n_up = cells(up);
    dh   = (s.hi[axis_h] - s.lo[axis_h]) / double(n_h);
    du   = (s.hi[up] - s.lo[up]) / double(n_up);
    if (dimension == 3)
      {
        n_depth = cells(axis_d);
        dd      = (s.hi[axis_d] - s.lo[axis_d]) / double(n_depth);
      }
    else
      {
        n_depth   = 1;
        thickness = system.settings().disks ? system.settings().disk_thickness : 0.0;
        dd        = thickness;
        if (!(dd > 0))
          throw InputError("gas mean field: Dimension 2 needs disks (their thickness sets the cell volume)");
      }
    cell_volume = dh * du * dd;
    const std::size_t n = n_h * n_depth * n_up;
    phi.assign(n, 0.0), p.assign(n, 0.0);
    u_gas.assign(n, Vector3::Zero()), grad_p.assign(n, Vector3::Zero()), mean_v.assign(n, Vector3::Zero());
    volume_scale.assign(n, 1.0);
  }

  double GasMeanField::particle_volume(const ParticleSet &particles, std::size_t i) const
  {
    return particles.mass[i] / density[particles.species[i]];
  }

  GasMeanField::Stencil GasMeanField::stencil(const Vector3 &x_lab) const
  {
    // Cloud in cell: linear weights between the two nearest cell centres
    // along every axis; outside the outermost centres all weight goes to
    // the outermost cell (a uniform bed stays uniform up to the walls).
    const Vector3 x = x_lab - offset;
    const auto    axis = [](double s, std::size_t n, std::size_t &i0, double &f) {
      s -= 0.5;
      if (!(s > 0) || n == 1)
        i0 = 0, f = 0;
      else if (s >= double(n - 1))
        i0 = n - 1, f = 0;
      else
        i0 = std::size_t(s), f = s - double(i0);
    };
    std::size_t i0, j0 = 0, k0;
    double      fi, fj = 0, fk;
    axis((x[axis_h] - s.lo[axis_h]) / dh, n_h, i0, fi);
    axis((x[up] - s.lo[up]) / du, n_up, k0, fk);
    if (dimension == 3)
      axis((x[axis_d] - s.lo[axis_d]) / dd, n_depth, j0, fj);
    Stencil st;
    for (int c = 0; c < 8; ++c)
      {
        const int    a = c & 1, b = (c >> 1) & 1, e = (c >> 2) & 1;
        const double w = (a ? fi : 1 - fi) * (b ? fj : 1 - fj) * (e ? fk : 1 - fk);
        if (w > 0)
          st.cell[st.n] = index(i0 + a, j0 + b, k0 + e), st.weight[st.n++] = w;
      }
    return st;
  }

  Vector3 GasMeanField::drag(const ParticleSet &ps, std::size_t i, const Stencil &st) const
  {
    double  phi_i = 0;
    Vector3 u     = Vector3::Zero();
    for (int c = 0; c < st.n; ++c)
      phi_i += st.weight[c] * phi[st.cell[c]], u += st.weight[c] * u_gas[st.cell[c]];
    const double d = 2 * ps.radius[i];
    return particle_volume(ps, i) / (M_PI * d * d * d / 6) * koch_hill_drag(d, ps.v[i], u, phi_i, s.gas);
  }

  void GasMeanField::update(const DemSystem &system)
  {
    const ParticleSet &ps   = system.particles();
    const double       t    = system.time();
    offset                  = system.wall_motion().offset(t);
    const double v_box      = system.wall_motion().velocity(t)[up];
    const std::size_t n     = phi.size();
    std::vector<double>  volume(n, 0.0), drag_up(n, 0.0);
    std::vector<Vector3> momentum(n, Vector3::Zero());
    std::vector<Stencil> stencils(ps.size());
    double              weight = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.moving(i))
        {
          stencils[i]    = stencil(ps.x[i]);
          const double V = particle_volume(ps, i);
          for (int c = 0; c < stencils[i].n; ++c)
            {
              volume[stencils[i].cell[c]] += stencils[i].weight[c] * V;
              momentum[stencils[i].cell[c]] += stencils[i].weight[c] * V * ps.v[i];
            }
          weight += ps.mass[i] * gravity;
        }
    weight_area = weight / (dh * double(n_h) * dd * double(n_depth));
    for (std::size_t c = 0; c < n; ++c)
      {
        const double f = volume[c] / cell_volume;
        phi[c]         = std::min(s.maximum_solid_fraction, dimension == 2 ? disk_equivalent_solid_fraction(f) : f);
        // The particles of the cell fill φ of it for the gas (3D-equivalent,
        // capped) but f of it in volume: their pressure-gradient force is
        // scaled by φ/f, so that it sums to φ/ε times the cell's drag and
        // the bed feels exactly the pressure drop minus the gas' weight.
        volume_scale[c] = f > 0 ? phi[c] / f : 1.0;
        mean_v[c]      = volume[c] > 0 ? Vector3(momentum[c] / volume[c]) : Vector3::Zero();
        u_gas[c]       = Vector3::Zero();
        u_gas[c][up]   = (s.superficial_velocity + v_box - phi[c] * mean_v[c][up]) / (1 - phi[c]);
      }
    if (s.flow == GasFlow::darcy)
      {
        solve_darcy(ps, stencils, v_box);
        return;
      }
    picard = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.moving(i))
        {
          const double f = drag(ps, i, stencils[i])[up];
          for (int c = 0; c < stencils[i].n; ++c)
            drag_up[stencils[i].cell[c]] += stencils[i].weight[c] * f;
        }
    // ε ∂p/∂z = −Σ f_d / V_cell − ε ρ_f g, from p = 0 at the top of each column.
    const double rho_g = s.gas.density * gravity;
    for (std::size_t j = 0; j < n_depth; ++j)
      for (std::size_t i = 0; i < n_h; ++i)
        {
          double p_top = 0;
          for (std::size_t k = n_up; k-- > 0;)
            {
              const std::size_t c   = index(i, j, k);
              const double      eps = 1 - phi[c];
              grad_p[c]             = Vector3::Zero();
              grad_p[c][up]         = -drag_up[c] / (cell_volume * eps) - rho_g;
              p[c]                  = p_top - 0.5 * du * grad_p[c][up];
              p_top -= du * grad_p[c][up];
            }
        }
  }

  Vector3 GasMeanField::force(const ParticleSet &ps, std::size_t i) const
  {
    const Stencil st = stencil(ps.x[i]);
    Vector3       f  = drag(ps, i, st);
    if (s.pressure_gradient_force)
      {
        Vector3 g = Vector3::Zero();
        for (int c = 0; c < st.n; ++c)
          g += st.weight[c] * volume_scale[st.cell[c]] * grad_p[st.cell[c]];
        f -= particle_volume(ps, i) * g;
      }
    return f;
  }

  std::function<Vector3(const ParticleSet &, std::size_t, double)> GasMeanField::external_force() const
  {
    return [this](const ParticleSet &ps, std::size_t i, double) { return force(ps, i); };
  }

  double GasMeanField::pressure_drop() const
  {
    double sum = 0;
    for (std::size_t j = 0; j < n_depth; ++j)
      for (std::size_t i = 0; i < n_h; ++i)
        sum += p[index(i, j, 0)] - 0.5 * du * grad_p[index(i, j, 0)][up];
    return sum / double(n_h * n_depth);
  }
} // namespace granular::dem
