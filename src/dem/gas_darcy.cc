// Flow `darcy` of the mean-field gas (gas_mean_field.h): the cells'
// pressure from the mixture's volume balance by finite volumes, a sparse
// Cholesky solve, repeated (Picard) on the slip-dependent Koch–Hill drag.
#include <granular/core/errors.h>
#include <granular/dem/gas_mean_field.h>
#include <granular/dem/particles.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <string>

namespace granular::dem
{
  void GasMeanField::solve_darcy(const ParticleSet &ps, const std::vector<Stencil> &stencils, const double v_box)
  {
    const std::size_t n = phi.size();
    // The mixture's volume flux through the floor (lab frame), and ρ_f g along up.
    const double inflow = s.superficial_velocity + v_box;
    const double rho_g  = s.gas.density * gravity;
    // β of a cell without particles: the gas' own viscous resistance in a
    // channel one cell wide (12 η / h²), so that k stays finite above the bed.
    const double beta_min = 12 * s.gas.viscosity / (s.cell_size * s.cell_size);
    struct Axis
    {
      int         dir;
      std::size_t count, stride;
      double      h, area; ///< cell edge along dir, face area across it
    };
    std::vector<Axis> axes = {{axis_h, n_h, 1, dh, du * dd}, {up, n_up, n_h * n_depth, du, dh * dd}};
    if (dimension == 3)
      axes.push_back({axis_d, n_depth, n_h, dd, dh * du});
    // The neighbour of cell c across its face on `side` (−1, +1) along a, or n at the boundary.
    const auto neighbour = [&](std::size_t c, const Axis &a, int side) {
      const std::size_t at = (c / a.stride) % a.count;
      return (side < 0 ? at > 0 : at + 1 < a.count) ? (side < 0 ? c - a.stride : c + a.stride) : n;
    };

    std::vector<double>  k(n);
    std::vector<Vector3> u_new(n);
    const auto                                         N = Eigen::Index(n);
    Eigen::SparseMatrix<double>                        A(N, N);
    Eigen::VectorXd                                    rhs(N), pressure(N);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> cholesky;
    std::vector<Eigen::Triplet<double>>                entries;
    const double tolerance = 1e-6 * std::max(std::abs(inflow), 1e-3);
    double       change    = 0;
    bool         analysed  = false; // the matrix pattern is the same in every iteration
    // φ at each particle does not change over the iterations, only the gas velocity.
    std::vector<double> phi_at(ps.size(), 0.0);
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.moving(i))
        for (int c = 0; c < stencils[i].n; ++c)
          phi_at[i] += stencils[i].weight[c] * phi[stencils[i].cell[c]];
    for (picard = 1; picard <= 50; ++picard)
      {
        // β per cell: the particles' drag coefficients |F(w)| / |w| at their
        // own slip w, shared with the cloud-in-cell weights.
        std::vector<double> beta(n, 0.0);
        for (std::size_t i = 0; i < ps.size(); ++i)
          if (ps.moving(i))
            {
              const Stencil &st = stencils[i];
              Vector3        u  = Vector3::Zero();
              for (int c = 0; c < st.n; ++c)
                u += st.weight[c] * u_gas[st.cell[c]];
              const Vector3 w   = u - ps.v[i];
              const double  wn  = std::max(w.norm(), 1e-9);
              const Vector3 dir = w.norm() > 0 ? Vector3(w / w.norm()) : Vector3(Vector3::Unit(up));
              const double  d   = 2 * ps.radius[i];
              const double  scale = particle_volume(ps, i) / (M_PI * d * d * d / 6);
              const double  coefficient =
                scale * koch_hill_drag(d, Vector3::Zero(), wn * dir, phi_at[i], s.gas).norm() / wn;
              for (int c = 0; c < st.n; ++c)
                beta[st.cell[c]] += st.weight[c] * coefficient / cell_volume;
            }
        for (std::size_t c = 0; c < n; ++c)
          k[c] = std::pow(1 - phi[c], 2) / std::max(beta[c], beta_min);
        const auto face_k = [&](std::size_t c, std::size_t nb) { return 2 * k[c] * k[nb] / (k[c] + k[nb]); };

        // Σ over the faces of the volume flux out of the cell = 0, the flux
        // being q + ū_p with q·n = −k_f ((p_nb − p_c)/h − ρ_f g·n).
        entries.clear();
        rhs.setZero();
        for (std::size_t c = 0; c < n; ++c)
          for (const Axis &a : axes)
            {
              const double g_a = a.dir == up ? -rho_g : 0.0; // ρ_f g along +dir
              for (const int side : {-1, 1})
                {
                  const std::size_t nb = neighbour(c, a, side);
                  if (nb < n)
                    {
                      const double kf = face_k(c, nb);
                      const double T  = a.area * kf / a.h;
                      entries.emplace_back(long(c), long(c), T);
                      entries.emplace_back(long(c), long(nb), -T);
                      rhs[long(c)] -= a.area * (kf * side * g_a + side * 0.5 * (mean_v[c][a.dir] + mean_v[nb][a.dir]));
                    }
                  else if (a.dir == up && side < 0) // the floor: the inflow enters
                    rhs[long(c)] += a.area * inflow;
                  else if (a.dir == up) // the top of the grid: p = 0 half a cell above the centre
                    {
                      const double T = a.area * k[c] / (0.5 * a.h);
                      entries.emplace_back(long(c), long(c), T);
                      rhs[long(c)] -= a.area * (k[c] * g_a + mean_v[c][a.dir]);
                    }
                  // side walls: nothing crosses them.
                }
            }
        A.setFromTriplets(entries.begin(), entries.end());
        if (!analysed)
          cholesky.analyzePattern(A), analysed = true;
        cholesky.factorize(A);
        if (cholesky.info() != Eigen::Success)
          throw NumericalFailure("gas mean field (Darcy): the pressure matrix could not be factorised");
        pressure = cholesky.solve(rhs);
        if (!pressure.allFinite())
          throw NumericalFailure("gas mean field (Darcy): the pressure solve gave a non-finite value");

        // Per cell: q from the mean of its two face fluxes along every axis,
        // then u_f = ū_p + q / ε and ∇p = −q / k + ρ_f g.
        change = 0;
        for (std::size_t c = 0; c < n; ++c)
          {
            p[c]      = pressure[long(c)];
            Vector3 q = Vector3::Zero();
            for (const Axis &a : axes)
              {
                const double g_a = a.dir == up ? -rho_g : 0.0;
                double       face[2];
                for (const int side : {-1, 1})
                  {
                    const std::size_t nb = neighbour(c, a, side);
                    double           &f  = face[side > 0];
                    if (nb < n)
                      f = -face_k(c, nb) * (side * (pressure[long(nb)] - pressure[long(c)]) / a.h - g_a);
                    else if (a.dir == up && side < 0)
                      f = inflow - mean_v[c][a.dir];
                    else if (a.dir == up)
                      f = -k[c] * ((0.0 - pressure[long(c)]) / (0.5 * a.h) - g_a);
                    else
                      f = -mean_v[c][a.dir]; // no mixture flux through the wall
                  }
                q[a.dir] = 0.5 * (face[0] + face[1]);
              }
            const double eps = 1 - phi[c];
            u_new[c]         = mean_v[c] + q / eps;
            grad_p[c]        = -q / k[c];
            grad_p[c][up] -= rho_g;
            change = std::max(change, (u_new[c] - u_gas[c]).norm());
          }
        u_gas.swap(u_new);
        if (change < tolerance)
          return;
      }
    throw NumericalFailure("gas mean field (Darcy): the drag-pressure iteration did not converge in 50 "
                           "iterations (last change of the gas velocity " + std::to_string(change) +
                           " m/s, tolerance " + std::to_string(tolerance) + " m/s)");
  }
} // namespace granular::dem
