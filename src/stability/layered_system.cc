// Interface + wall conditions of the linearised two-layer problem, solved
// as one dense system (Eigen). See layered_system.h for the formulation.
#include <granular/core/errors.h>
#include <granular/stability/closed_form.h>
#include <granular/stability/layered_system.h>
#include <granular/stability/root_finding.h>

#include "layer_modes.h"

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <sstream>

namespace granular::stability
{
  namespace
  {
    using internal::ModeT;

    // Below this viscosity a medium is treated as exactly inviscid: its
    // viscous mode would need m³ beyond the double range.
    constexpr double inviscid_threshold = 1e-150;

    template <class Scalar>
    struct Medium
    {
      double                     eta, rho; // viscosity, bulk density
      Scalar                     lateral;  // B_x = ρ n + β_x: the x-momentum's resistance (normal stress)
      bool                       viscous;
      double                     sign;     // d/dz = sign · d/ds (+1 upper, −1 lower layer)
      std::vector<ModeT<Scalar>> modes;
    };

    double vertical_drag(const Layer &layer) { return layer.vertical_drag.value_or(layer.drag); }

    // The exponents s₁, s₂ of the layer's modes (header): with B_x = ρn + β_x
    // and B_z = ρn + β_z the roots S = s² of
    //   η S² − (2ηK² + B_x) S + ηK⁴ + B_z K² = 0,
    //   S − K² = [B_x ± sqrt(B_x² + 4ηK²(B_x − B_z))]/(2η);
    // isotropic (B_x = B_z): S₁ = K² exactly and S₂ = m² = K² + B/η. The
    // smaller root is written 2K²(B_z − B_x)/(B_x + sqrt(D)) (no cancellation).
    // An inviscid layer has one pair, s₁ = K sqrt(B_z/B_x).
    template <class Scalar>
    Medium<Scalar> make_medium(double eta, double rho, double sign, const Layer &layer, double K, Scalar n,
                               Inertia inertia)
    {
      const Scalar inertial = inertia == Inertia::included ? Scalar(rho * n) : Scalar(0.0);
      const Scalar B_x = inertial + layer.drag, B_z = inertial + vertical_drag(layer);
      Medium<Scalar> med{eta, rho, B_x, eta >= inviscid_threshold, sign, {}};
      Scalar s1 = K, s2 = K, delta = 0.0;
      const bool isotropic = layer.drag == vertical_drag(layer);
      if (!med.viscous)
        {
          if (!isotropic && B_x != Scalar(0.0))
            s1 = K * std::sqrt(B_z / B_x);
        }
      else if (isotropic)
        {
          // ρ n + β: the drag enters where the inertia does (header).
          if (B_x != Scalar(0.0))
            {
              const Scalar q = B_x / eta; // m² − K²
              s2    = std::sqrt(K * K + q);
              delta = q / (s2 + K);
            }
        }
      else
        {
          const Scalar root = std::sqrt(B_x * B_x + 4.0 * eta * K * K * (B_x - B_z));
          const Scalar q1   = 2.0 * K * K * (B_z - B_x) / (B_x + root);
          const Scalar q2   = (B_x + root) / (2.0 * eta);
          s1    = std::sqrt(K * K + q1);
          s2    = std::sqrt(K * K + q2);
          delta = (q2 - q1) / (s1 + s2);
        }
      med.modes = internal::layer_modes<Scalar>(s1, s2, delta, layer.thickness, med.viscous);
      return med;
    }

    // z-derivative of order k at the interface from the layer's s-derivative.
    template <class Scalar>
    Scalar dz(const Medium<Scalar> &med, const ModeT<Scalar> &mode, int k)
    {
      return (k % 2 ? med.sign : 1.0) * mode.at_interface[k];
    }

    // Perturbation normal stress σ_zz per mode: [−η w''' + (3ηK² + ρn + β_x) w']/K²
    // (the pressure from the x-momentum balance, where the drag −β_x u sits
    // beside the inertia ρ n u).
    template <class Scalar>
    Scalar normal_stress(const Medium<Scalar> &med, const ModeT<Scalar> &mode, double K)
    {
      return (-med.eta * dz(med, mode, 3) + (3.0 * med.eta * K * K + med.lateral) * dz(med, mode, 1)) / (K * K);
    }

    // G(n) of layered_residual for a real or complex n.
    template <class Scalar>
    Scalar residual(const LayeredProblem &p, double K, Scalar n)
    {
      using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
      using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
      const TwoMedia &tm = p.media;
      const auto H = make_medium<Scalar>(tm.eta_H, tm.bulk_density_H(), +1.0, p.heavy, K, n, p.inertia);
      const auto L = make_medium<Scalar>(tm.eta_L, tm.bulk_density_L(), -1.0, p.light, K, n, p.inertia);
      const int  nH = int(H.modes.size()), nL = int(L.modes.size()), N = nH + nL;

      Matrix A = Matrix::Zero(N, N);
      Vector b = Vector::Zero(N);
      int    row = 0;
      auto for_modes = [&](auto &&entry) {
        for (int j = 0; j < nH; ++j)
          A(row, j) = entry(H, H.modes[j], +1.0);
        for (int j = 0; j < nL; ++j)
          A(row, nH + j) = entry(L, L.modes[j], -1.0);
        ++row;
      };
      using Med  = Medium<Scalar>;
      using Mode = ModeT<Scalar>;
      // Continuity of w, of u (∝ w'), of the shear stress η(w'' + K² w).
      for_modes([&](const Med &med, const Mode &mo, double s) { return s * dz(med, mo, 0); });
      if (H.viscous && L.viscous)
        for_modes([&](const Med &med, const Mode &mo, double s) { return s * dz(med, mo, 1) / K; });
      if (H.viscous || L.viscous)
        for_modes([&](const Med &med, const Mode &mo, double s) {
          return s * med.eta * (dz(med, mo, 2) + K * K * dz(med, mo, 0)) / ((tm.eta_H + tm.eta_L) * K * K);
        });
      // Unit interface velocity (the amplitude normalisation).
      for (int j = 0; j < nH; ++j)
        A(row, j) = H.modes[j].at_interface[0];
      b(row++) = 1.0;
      // Walls: w = 0, and u = 0 (no-slip) or τ = 0 (free-slip) if viscous.
      auto wall_rows = [&](const Med &med, const Layer &layer, int offset) {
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
      const Matrix          As    = A * scale.cwiseInverse().template cast<Scalar>().asDiagonal();
      const Vector c = scale.cwiseInverse().template cast<Scalar>().cwiseProduct(As.partialPivLu().solve(b));
      Scalar sigma_H = 0.0, sigma_L = 0.0;
      for (int j = 0; j < nH; ++j)
        sigma_H += c(j) * normal_stress(H, H.modes[j], K);
      for (int j = 0; j < nL; ++j)
        sigma_L += c(nH + j) * normal_stress(L, L.modes[j], K);
      return tm.density_difference() * tm.g + n * (sigma_H - sigma_L);
    }
  } // namespace

  double layered_residual(const LayeredProblem &p, double K, double n)
  {
    // Anisotropic drag may make the exponents a complex pair even at a
    // real n: then the residual is the real part of the complex one.
    const bool isotropic = p.heavy.drag == vertical_drag(p.heavy) && p.light.drag == vertical_drag(p.light);
    return isotropic ? residual<double>(p, K, n) : residual<std::complex<double>>(p, K, n).real();
  }

  std::complex<double> layered_residual(const LayeredProblem &p, double K, std::complex<double> n)
  {
    return residual<std::complex<double>>(p, K, n);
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
        for (const double beta : {layer->drag, vertical_drag(*layer)})
          if (!(beta >= 0) || !std::isfinite(beta))
            throw InputError("layer drag must be >= 0 and finite (got " + std::to_string(beta) +
                             " kg/(m^3 s))");
      }
    if (!(p.media.rho_H > p.media.rho_L) || !(p.media.g > 0))
      return 0.0;
    auto G = [&](double n) { return layered_residual(p, K, n); };

    if (p.inertia == Inertia::creeping_flow)
      {
        // Without inertia a medium needs viscosity or drag to resist.
        const auto resists = [](double eta, const Layer &l) {
          return eta >= inviscid_threshold || (l.drag > 0 && vertical_drag(l) > 0);
        };
        if (!resists(p.media.eta_H, p.heavy) || !resists(p.media.eta_L, p.light))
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
    for (const Layer *l : {&p.heavy, &p.light})
      if (!(l->drag > 0) || !(vertical_drag(*l) > 0))
        throw InputError("the Darcy limit needs every drag > 0");
    const auto resistance = [K](const Layer &layer) {
      const double bx = layer.drag, bz = vertical_drag(layer);
      const double sh = K * std::sqrt(bz / bx) * layer.thickness;
      return std::sqrt(bx * bz) * (std::isfinite(sh) ? 1.0 / std::tanh(sh) : 1.0);
    };
    const double dw = p.media.density_difference() * p.media.g;
    return dw > 0 ? dw * K / (resistance(p.heavy) + resistance(p.light)) : 0.0;
  }

  double growth_rate_interface_system(const TwoMedia &media, double K)
  {
    return growth_rate_layered({media, Layer{}, Layer{}, Inertia::included}, K);
  }
} // namespace granular::stability
