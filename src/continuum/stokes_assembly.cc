// StokesProblem: assembly of the residual and of the Picard or Newton
// operator. Weak form (v, q test functions):
//
//   R_u(v) = ∫ 2η D(u):D(v) − ∫ p ∇·v − ∫ f·v,   R_p(q) = −∫ q ∇·u,
//
// with traction-free faces natural (no boundary term). The Newton
// Jacobian in the direction (w, r) adds, with |γ̇| = sqrt(2 D:D),
//
//   ∫ 4 (∂η/∂|γ̇|)/|γ̇| (D:D(w)) (D:D(v)) + ∫ 2 (∂η/∂p) r D:D(v)
//
// to the frozen-η (Picard) operator. The pressure term makes the matrix
// unsymmetric, hence FGMRES. The preconditioner matrix gets the pressure
// mass matrix weighted by 1/η, the Schur complement approximation.
//
// A time stepper adds (TransientTerms in stokes_data.h), with ρ the
// material density, a the BDF mass coefficient and b the history,
//
//   R_u(v) += ∫ ρ (a u − b)·v + [inertia] ∫ ρ ((u·∇)u)·v,
//
// and to the operator ∫ ρ a w·v + [inertia] ∫ ρ ((u·∇)w + [Newton] (w·∇)u)·v.
//
// A material with drag (MaterialOutputs::drag, a friction β_k per
// component) adds R_u(v) += ∫ Σ_k β_k u_k v_k and the same to the operator
// and to the Picard velocity preconditioner: a mass-like term, linear in u.
// The Cahouet–Chabard Laplacian of the Schur preconditioner is then
// weighted by 1/(ρ a + max_k β_k): for ρ a + β ≫ η/h² the velocity block
// is that mass term, whose Schur complement is this Laplacian.
#include "stokes_data.h"

#include <granular/core/errors.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <cmath>

namespace granular::continuum
{
  using namespace dealii;

  template <int dim>
  void StokesProblem<dim>::Data::evaluate_material(const FEValues<dim>  &fe_values,
                                                   MaterialInputs<dim>  &in,
                                                   MaterialOutputs<dim> &out) const
  {
    const FEValuesExtractors::Vector velocities(0);
    const FEValuesExtractors::Scalar pressure(dim);
    in.position = fe_values.get_quadrature_points();
    fe_values[velocities].get_function_values(solution, in.velocity);
    fe_values[velocities].get_function_symmetric_gradients(solution, in.strain_rate);
    fe_values[pressure].get_function_values(solution, in.pressure);
    in.regularization_shear_rate = regularization_shear_rate;
    in.time                      = operator_time;
    if (composition_at)
      composition_at(fe_values.get_cell(), fe_values, in.composition);
    material->evaluate(in, out);
    if (extra_body_force_at)
      {
        thread_local std::vector<Tensor<1, dim>> extra;
        extra_body_force_at(fe_values.get_cell(), fe_values, extra);
        for (unsigned int q = 0; q < out.body_force.size(); ++q)
          out.body_force[q] += extra[q];
      }
  }

  namespace
  {
    // Every viscosity must be finite and positive, or the linear systems
    // are meaningless; say where it went wrong.
    template <int dim>
    void check_viscosity(const MaterialInputs<dim> &in, const MaterialOutputs<dim> &out, unsigned int q)
    {
      const double eta = out.viscosity[q];
      if (!(std::isfinite(eta) && eta > 0) || !std::isfinite(out.d_viscosity_d_shear_rate[q]) ||
          !std::isfinite(out.d_viscosity_d_pressure[q]))
        throw NumericalFailure("Stokes assembly: viscosity " + std::to_string(eta) +
                               " (derivatives " + std::to_string(out.d_viscosity_d_shear_rate[q]) +
                               ", " + std::to_string(out.d_viscosity_d_pressure[q]) +
                               ") at shear rate " + std::to_string(shear_rate(in.strain_rate[q])) +
                               " 1/s, pressure " + std::to_string(in.pressure[q]) + " Pa");
    }

    // One cell's matrix, Schur mass matrix and right-hand side, with the
    // shape-function values of the current quadrature point cached. The
    // element is primitive: each shape function is a velocity or a
    // pressure one, and the other component's values stay exactly zero.
    // So the loops run over the blocks that can be nonzero only (a third
    // of the pairs of a Q2/Q1 cell are velocity–velocity); the terms they
    // skip are exact zeros, so the sums are the same numbers.
    template <int dim>
    struct LocalSystem
    {
      explicit LocalSystem(const FiniteElement<dim> &fe)
        : matrix(fe.n_dofs_per_cell(), fe.n_dofs_per_cell()), prec(fe.n_dofs_per_cell(), fe.n_dofs_per_cell())
        , lap(fe.n_dofs_per_cell(), fe.n_dofs_per_cell()), rhs(fe.n_dofs_per_cell())
        , sym_grad_phi(fe.n_dofs_per_cell()), phi_u(fe.n_dofs_per_cell()), grad_phi_u(fe.n_dofs_per_cell())
        , div_phi(fe.n_dofs_per_cell(), 0.0), phi_p(fe.n_dofs_per_cell(), 0.0), grad_phi_p(fe.n_dofs_per_cell())
      {
        for (unsigned int k = 0; k < fe.n_dofs_per_cell(); ++k)
          (fe.system_to_component_index(k).first < dim ? velocity_dofs : pressure_dofs).push_back(k);
      }

      void reset()
      {
        matrix = 0;
        prec   = 0;
        lap    = 0;
        rhs    = 0;
      }

      void cache_shape_functions(const FEValues<dim> &fe_values, unsigned int q)
      {
        const FEValuesExtractors::Vector velocities(0);
        const FEValuesExtractors::Scalar pressure(dim);
        for (const unsigned int k : velocity_dofs)
          {
            sym_grad_phi[k] = fe_values[velocities].symmetric_gradient(k, q);
            phi_u[k]        = fe_values[velocities].value(k, q);
            grad_phi_u[k]   = fe_values[velocities].gradient(k, q);
            div_phi[k]      = fe_values[velocities].divergence(k, q);
          }
        for (const unsigned int k : pressure_dofs)
          {
            phi_p[k]      = fe_values[pressure].value(k, q);
            grad_phi_p[k] = fe_values[pressure].gradient(k, q);
          }
      }

      /// The Cahouet–Chabard Laplacian ∫ (1/ρ) ∇q·∇p + shift (1/ρ) q p at one point.
      void add_schur_laplacian(double inverse_density, double shift, double JxW)
      {
        for (const unsigned int i : pressure_dofs)
          for (const unsigned int j : pressure_dofs)
            lap(i, j) += inverse_density * (grad_phi_p[i] * grad_phi_p[j] + shift * phi_p[i] * phi_p[j]) * JxW;
      }

      struct Coefficients
      {
        double eta, c_rate, c_p; ///< η, 4 (∂η/∂|γ̇|)/|γ̇| and 2 ∂η/∂p (top of file)
      };
      /// The time-dependent part at one point (zero for a steady solve).
      struct Transient
      {
        double         rho_a = 0.0;   ///< ρ a [kg/(m^3 s)]
        Tensor<1, dim> rho_b;         ///< ρ b [N/m^3]
        bool           inertia = false, newton = false;
        Tensor<1, dim> u;             ///< velocity of the iterate
        Tensor<2, dim> grad_u;        ///< ∇u, grad_u[i][j] = ∂u_i/∂x_j
        double         rho = 0.0;
      };
      /// Adds the mass and convective terms of one point.
      void add_transient(const Transient &t, bool with_matrix, double JxW)
      {
        Tensor<1, dim> force = t.rho_a * t.u - t.rho_b; // ρ(a u − b)
        if (t.inertia)
          force += t.rho * (t.grad_u * t.u);
        for (const unsigned int i : velocity_dofs)
          {
            rhs(i) -= (force * phi_u[i]) * JxW;
            if (!with_matrix)
              continue;
            for (const unsigned int j : velocity_dofs)
              {
                double m = t.rho_a * (phi_u[j] * phi_u[i]);
                if (picard_velocity)
                  prec(i, j) += m * JxW;
                if (t.inertia)
                  {
                    m += t.rho * ((grad_phi_u[j] * t.u) * phi_u[i]);
                    if (t.newton)
                      m += t.rho * ((t.grad_u * phi_u[j]) * phi_u[i]);
                  }
                matrix(i, j) += m * JxW;
              }
          }
      }

      /// The drag −β_k u_k of one point (β ≠ 0).
      void add_drag(const Tensor<1, dim> &beta, const Tensor<1, dim> &u, bool with_matrix, double JxW)
      {
        Tensor<1, dim> force;
        for (unsigned int k = 0; k < dim; ++k)
          force[k] = beta[k] * u[k];
        for (const unsigned int i : velocity_dofs)
          {
            rhs(i) -= (force * phi_u[i]) * JxW;
            if (!with_matrix)
              continue;
            for (const unsigned int j : velocity_dofs)
              {
                double m = 0;
                for (unsigned int k = 0; k < dim; ++k)
                  m += beta[k] * phi_u[j][k] * phi_u[i][k];
                matrix(i, j) += m * JxW;
                if (picard_velocity)
                  prec(i, j) += m * JxW;
              }
          }
      }

      /// Adds one quadrature point: −R to rhs and, if with_matrix, the operator.
      void add_point(const SymmetricTensor<2, dim> &D, double p, const Tensor<1, dim> &f,
                     const Coefficients &c, bool with_matrix, double JxW)
      {
        const double div_u = trace(D);
        for (const unsigned int i : velocity_dofs)
          {
            const double D_Dv = D * sym_grad_phi[i];
            rhs(i) -= (2.0 * c.eta * D_Dv - p * div_phi[i] - f * phi_u[i]) * JxW;
            if (!with_matrix)
              continue;
            for (const unsigned int j : velocity_dofs)
              {
                const double viscous = 2.0 * c.eta * (sym_grad_phi[j] * sym_grad_phi[i]);
                matrix(i, j) += (viscous + c.c_rate * (D * sym_grad_phi[j]) * D_Dv) * JxW;
                if (picard_velocity)
                  prec(i, j) += viscous * JxW;
              }
            for (const unsigned int j : pressure_dofs)
              matrix(i, j) += (c.c_p * phi_p[j] * D_Dv - phi_p[j] * div_phi[i]) * JxW;
          }
        for (const unsigned int i : pressure_dofs)
          {
            rhs(i) -= (-phi_p[i] * div_u) * JxW;
            if (!with_matrix)
              continue;
            for (const unsigned int j : velocity_dofs)
              matrix(i, j) += (-phi_p[i] * div_phi[j]) * JxW;
            for (const unsigned int j : pressure_dofs)
              prec(i, j) += (phi_p[i] * phi_p[j] / c.eta) * JxW;
          }
      }

      bool                                 picard_velocity = false; ///< prec gets the Picard velocity block
      FullMatrix<double>                   matrix, prec, lap;
      Vector<double>                       rhs;
      std::vector<SymmetricTensor<2, dim>> sym_grad_phi;
      std::vector<Tensor<1, dim>>          phi_u;
      std::vector<Tensor<2, dim>>          grad_phi_u;
      std::vector<double>                  div_phi, phi_p;
      std::vector<Tensor<1, dim>>          grad_phi_p;
      std::vector<unsigned int>            velocity_dofs, pressure_dofs; ///< local indices by component
    };
  } // namespace

  template <int dim>
  double StokesProblem<dim>::Data::assemble(AssemblyMode mode, bool assemble_matrix)
  {
    // The Cahouet–Chabard Laplacian comes with the transient terms; a
    // shift of 1e-8/diameter² keeps it invertible when no boundary fixes
    // the pressure (pure Neumann), without changing it where it matters.
    // It is assembled wherever the velocity block has a mass-like part
    // (transient terms or drag); whether any point had drag is known only
    // after the loop.
    const bool transient_mass = transient.active && transient.mass_coefficient > 0;
    bool       any_drag       = false;
    if (assemble_matrix)
      {
        system_matrix         = 0;
        preconditioner_matrix = 0;
        schur_laplacian       = 0;
      }
    double diameter2 = 0;
    for (unsigned int k = 0; k < geometry.lower.size(); ++k)
      diameter2 += (geometry.upper[k] - geometry.lower[k]) * (geometry.upper[k] - geometry.lower[k]);
    const double laplacian_shift = 1e-8 / diameter2;
    system_rhs = 0;

    const QGauss<dim> quadrature(fe.degree + 1); // degree 3: exact for Q2 products
    FEValues<dim>     fe_values(fe, quadrature,
                            update_values | update_gradients | update_quadrature_points |
                              update_JxW_values);
    const unsigned int n_q = quadrature.size(), n_dofs = fe.n_dofs_per_cell();
    LocalSystem<dim>                     local(fe);
    local.picard_velocity = settings.picard_velocity_preconditioner;
    std::vector<types::global_dof_index> dof_indices(n_dofs);
    MaterialInputs<dim>                  in(n_q);
    MaterialOutputs<dim>                 out(n_q);
    const bool                           newton = mode == AssemblyMode::newton;
    const FEValuesExtractors::Vector     velocities(0);
    std::vector<Tensor<1, dim>>          history(n_q);
    std::vector<Tensor<2, dim>>          grad_u(n_q);
    typename LocalSystem<dim>::Transient tr;
    tr.inertia = transient.active && transient.inertia;
    tr.newton  = newton;
    if (transient.active && transient.history == nullptr)
      throw NumericalFailure("Stokes assembly: transient terms without a history vector");

    // A failure on one rank (e.g. a non-finite viscosity) must reach every
    // rank before the collective compress(), or the others would wait there
    // forever; so it is caught here and re-thrown after an MPI reduction.
    std::string local_failure;
    try
      {
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          evaluate_material(fe_values, in, out);
          if (transient.active)
            {
              fe_values[velocities].get_function_values(*transient.history, history);
              if (tr.inertia)
                fe_values[velocities].get_function_gradients(solution, grad_u);
            }
          local.reset();
          bool cell_mass_like = false; // the cell adds to the Schur Laplacian
          for (unsigned int q = 0; q < n_q; ++q)
            {
              check_viscosity(in, out, q);
              const double rate = shear_rate(in.strain_rate[q]);
              // Newton terms; the rate term is bounded as |γ̇| → 0 because
              // D:D(w) ~ |γ̇| there, so dropping it at |γ̇| = 0 loses nothing.
              const typename LocalSystem<dim>::Coefficients c{
                mode == AssemblyMode::reference ? settings.reference_viscosity : out.viscosity[q],
                newton && rate > 0 ? 4.0 * out.d_viscosity_d_shear_rate[q] / rate : 0.0,
                newton ? 2.0 * out.d_viscosity_d_pressure[q] : 0.0};
              local.cache_shape_functions(fe_values, q);
              local.add_point(in.strain_rate[q], in.pressure[q], out.body_force[q], c, assemble_matrix,
                              fe_values.JxW(q));
              double beta_max = 0;
              for (unsigned int k = 0; k < dim; ++k)
                beta_max = std::max(beta_max, out.drag[q][k]);
              if (beta_max > 0)
                {
                  local.add_drag(out.drag[q], in.velocity[q], assemble_matrix, fe_values.JxW(q));
                  any_drag = true;
                }
              if (transient.active)
                {
                  tr.rho    = out.density[q];
                  tr.rho_a  = out.density[q] * transient.mass_coefficient;
                  tr.rho_b  = out.density[q] * history[q];
                  tr.u      = in.velocity[q];
                  tr.grad_u = grad_u[q];
                  local.add_transient(tr, assemble_matrix, fe_values.JxW(q));
                }
              const double mass_like = (transient_mass ? tr.rho_a : 0.0) + beta_max;
              if (assemble_matrix && mass_like > 0)
                {
                  local.add_schur_laplacian(1.0 / mass_like, laplacian_shift, fe_values.JxW(q));
                  cell_mass_like = true;
                }
            }
          cell->get_dof_indices(dof_indices);
          if (assemble_matrix)
            {
              zero_constraints.distribute_local_to_global(local.matrix, local.rhs, dof_indices,
                                                          system_matrix, system_rhs);
              zero_constraints.distribute_local_to_global(local.prec, dof_indices, preconditioner_matrix);
              if (cell_mass_like) // steady solves without drag add nothing here
                zero_constraints.distribute_local_to_global(local.lap, dof_indices, schur_laplacian);
            }
          else
            zero_constraints.distribute_local_to_global(local.rhs, dof_indices, system_rhs);
        }
      }
    catch (const NumericalFailure &e)
      {
        local_failure = e.what();
      }
    if (Utilities::MPI::max(local_failure.empty() ? 0 : 1, comm) > 0)
      throw NumericalFailure(local_failure.empty() ? "Stokes assembly failed on another rank" : local_failure);
    if (assemble_matrix)
      {
        system_matrix.compress(VectorOperation::add);
        preconditioner_matrix.compress(VectorOperation::add);
        schur_laplacian.compress(VectorOperation::add);
        schur_laplacian_assembled =
          transient_mass || Utilities::MPI::max(any_drag ? 1 : 0, comm) > 0;
      }
    system_rhs.compress(VectorOperation::add);
    const double norm = system_rhs.l2_norm();
    if (!std::isfinite(norm))
      throw NumericalFailure("Stokes assembly: residual norm is not finite");
    return norm;
  }

  template double StokesProblem<2>::Data::assemble(AssemblyMode, bool);
  template double StokesProblem<3>::Data::assemble(AssemblyMode, bool);
  template void StokesProblem<2>::Data::evaluate_material(const FEValues<2> &, MaterialInputs<2> &,
                                                          MaterialOutputs<2> &) const;
  template void StokesProblem<3>::Data::evaluate_material(const FEValues<3> &, MaterialInputs<3> &,
                                                          MaterialOutputs<3> &) const;
} // namespace granular::continuum
