// Interface + wall conditions of the linearised two-layer problem, solved
// as one dense system (Eigen). See layered_system.h for the formulation.
#include <granular/core/errors.h>
#include <granular/stability/closed_form.h>
#include <granular/stability/layered_system.h>
#include <granular/stability/root_finding.h>

#include "layer_modes.h"

#include <Eigen/Dense>

#include <cmath>
#include <sstream>

namespace granular::stability
{
  namespace
  {
    using internal::Derivatives;
    using internal::Mode;

    // Below this viscosity a medium is treated as exactly inviscid: its
    // viscous mode would need m³ beyond the double range.
    constexpr double inviscid_threshold = 1e-150;

    struct Medium
    {
      double            eta, rho, beta; // viscosity, bulk density, drag per volume
      bool              viscous;
      double            sign;     // d/dz = sign · d/ds (+1 upper, −1 lower layer)
      std::vector<Mode> modes;
    };

    Medium make_medium(double eta, double rho, double sign, const Layer &layer, double K, double n,
                       Inertia inertia)
    {
      Medium med{eta, rho, layer.drag, eta >= inviscid_threshold, sign, {}};
      double m = K, delta = 0.0;
      // ρ n + β: the drag enters where the inertia does (header).
      const double resistance = (inertia == Inertia::included ? rho * n : 0.0) + layer.drag;
      if (med.viscous && resistance > 0)
        {
          const double q = resistance / eta; // m² − K²
          m     = std::sqrt(K * K + q);
          delta = q / (m + K);
        }
      med.modes = internal::layer_modes(K, m, delta, layer.thickness, med.viscous);
      return med;
    }

    // z-derivative of order k at the interface from the layer's s-derivative.
    double dz(const Medium &med, const Mode &mode, int k)
    {
      return (k % 2 ? med.sign : 1.0) * mode.at_interface[k];
    }

    // Perturbation normal stress σ_zz per mode: [−η w''' + (3ηK² + ρn + β) w']/K²
    // (the pressure from the x-momentum balance, where the drag −β u sits
    // beside the inertia ρ n u).
    double normal_stress(const Medium &med, const Mode &mode, double K, double rho_n)
    {
      return (-med.eta * dz(med, mode, 3) + (3.0 * med.eta * K * K + rho_n + med.beta) * dz(med, mode, 1)) /
             (K * K);
    }
  } // namespace

  double layered_residual(const LayeredProblem &p, double K, double n)
  {
    const TwoMedia &tm = p.media;
    const Medium H = make_medium(tm.eta_H, tm.bulk_density_H(), +1.0, p.heavy, K, n, p.inertia);
    const Medium L = make_medium(tm.eta_L, tm.bulk_density_L(), -1.0, p.light, K, n, p.inertia);
    const int    nH = int(H.modes.size()), nL = int(L.modes.size()), N = nH + nL;

    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(N, N);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(N);
    int             row = 0;
    auto for_modes = [&](auto &&entry) {
      for (int j = 0; j < nH; ++j)
        A(row, j) = entry(H, H.modes[j], +1.0);
      for (int j = 0; j < nL; ++j)
        A(row, nH + j) = entry(L, L.modes[j], -1.0);
      ++row;
    };
    // Continuity of w, of u (∝ w'), of the shear stress η(w'' + K² w).
    for_modes([&](const Medium &med, const Mode &mo, double s) { return s * dz(med, mo, 0); });
    if (H.viscous && L.viscous)
      for_modes([&](const Medium &med, const Mode &mo, double s) { return s * dz(med, mo, 1) / K; });
    if (H.viscous || L.viscous)
      for_modes([&](const Medium &med, const Mode &mo, double s) {
        return s * med.eta * (dz(med, mo, 2) + K * K * dz(med, mo, 0)) /
               ((tm.eta_H + tm.eta_L) * K * K);
      });
    // Unit interface velocity (the amplitude normalisation).
    for (int j = 0; j < nH; ++j)
      A(row, j) = H.modes[j].at_interface[0];
    b(row++) = 1.0;
    // Walls: w = 0, and u = 0 (no-slip) or τ = 0 (free-slip) if viscous.
    auto wall_rows = [&](const Medium &med, const Layer &layer, int offset) {
      if (!std::isfinite(layer.thickness))
        return;
      const int n_modes = int(med.modes.size());
      for (int j = 0; j < n_modes; ++j)
        A(row, offset + j) = med.modes[j].at_wall[0];
      ++row;
      if (!med.viscous)
        return;
      const int k = layer.wall == Wall::no_slip ? 1 : 2;
      for (int j = 0; j < n_modes; ++j)
        A(row, offset + j) = med.modes[j].at_wall[k] / std::pow(K, k);
      ++row;
    };
    wall_rows(H, p.heavy, 0);
    wall_rows(L, p.light, nH);
    if (row != N)
      throw std::logic_error("layered_residual: " + std::to_string(row) + " conditions for " +
                             std::to_string(N) + " modes");

    // Equilibrate columns (thin layers give modes of size h, h², h³), then
    // LU with partial pivoting: it has no rank threshold that would mistake
    // a small but genuine pivot for zero, as FullPivLU's does.
    const Eigen::VectorXd scale = A.cwiseAbs().colwise().maxCoeff().transpose();
    const Eigen::MatrixXd As    = A * scale.cwiseInverse().asDiagonal();
    const Eigen::VectorXd c     = scale.cwiseInverse().cwiseProduct(As.partialPivLu().solve(b));
    const bool   inertial = p.inertia == Inertia::included;
    double       sigma_H = 0.0, sigma_L = 0.0;
    for (int j = 0; j < nH; ++j)
      sigma_H += c(j) * normal_stress(H, H.modes[j], K, inertial ? H.rho * n : 0.0);
    for (int j = 0; j < nL; ++j)
      sigma_L += c(nH + j) * normal_stress(L, L.modes[j], K, inertial ? L.rho * n : 0.0);
    return tm.density_difference() * tm.g + n * (sigma_H - sigma_L);
  }

  double growth_rate_layered(const LayeredProblem &p, double K)
  {
    p.media.validate();
    if (!(K > 0) || !std::isfinite(K))
      throw InputError("wavenumber K = " + std::to_string(K) + " 1/m must be positive and finite");
    for (const Layer *layer : {&p.heavy, &p.light})
      {
        if (!(layer->thickness > 0))
          throw InputError("layer thickness must be positive (got " +
                           std::to_string(layer->thickness) + " m)");
        if (!(layer->drag >= 0) || !std::isfinite(layer->drag))
          throw InputError("layer drag must be >= 0 and finite (got " + std::to_string(layer->drag) +
                           " kg/(m^3 s))");
      }
    if (!(p.media.rho_H > p.media.rho_L) || !(p.media.g > 0))
      return 0.0;
    auto G = [&](double n) { return layered_residual(p, K, n); };

    if (p.inertia == Inertia::creeping_flow)
      {
        // Without inertia a medium needs viscosity or drag to resist.
        if ((p.media.eta_H < inviscid_threshold && !(p.heavy.drag > 0)) ||
            (p.media.eta_L < inviscid_threshold && !(p.light.drag > 0)))
          throw InputError("creeping flow needs each medium viscous (eta > 0) or with drag (beta > 0)");
        // G is linear in n without inertia: G(n) = φΔρg − n Z.
        const double Z = p.media.density_difference() * p.media.g - G(1.0);
        if (!(Z > 0) || !std::isfinite(Z))
          throw NumericalFailure("creeping-flow resistance is not positive (Z = " +
                                 std::to_string(Z) + ")");
        return p.media.density_difference() * p.media.g / Z;
      }

    // Walls and viscosity only slow the inviscid semi-infinite growth.
    const double hi = growth_rate_inviscid(p.media, K);
    const double G_hi = G(hi);
    if (G_hi > 0.0 && G_hi < 1e-12 * p.media.density_difference() * p.media.g)
      return hi; // inviscid semi-infinite media: the bound is the root
    if (G_hi > 0.0)
    {
      std::ostringstream s;
      s << "layered dispersion: no root below the inviscid bound " << hi << " 1/s at K = " << K;
      throw NumericalFailure(s.str());
    }
    double lo = hi * 1e-3;
    for (int i = 0; i < 100 && G(lo) <= 0.0; ++i)
      lo *= 1e-3;
    return find_root(G, lo, hi).root;
  }

  double growth_rate_darcy(const LayeredProblem &p, double K)
  {
    p.media.validate();
    if (!(K > 0) || !std::isfinite(K))
      throw InputError("wavenumber K = " + std::to_string(K) + " 1/m must be positive and finite");
    if (!(p.heavy.drag > 0) || !(p.light.drag > 0))
      throw InputError("the Darcy limit needs both drags > 0");
    const auto resistance = [K](const Layer &layer) {
      const double Kh = K * layer.thickness;
      return layer.drag * (std::isfinite(Kh) ? 1.0 / std::tanh(Kh) : 1.0);
    };
    const double dw = p.media.density_difference() * p.media.g;
    return dw > 0 ? dw * K / (resistance(p.heavy) + resistance(p.light)) : 0.0;
  }

  double growth_rate_interface_system(const TwoMedia &media, double K)
  {
    return growth_rate_layered({media, Layer{}, Layer{}, Inertia::included}, K);
  }
} // namespace granular::stability
