#ifndef granular_dem_contact_submodels_impl_h
#define granular_dem_contact_submodels_impl_h

// Private to src/dem: the concrete sub-model classes, seen by
// contact_submodels.cc (definitions), contact_registry.cc (the table) and
// contact_law.h (the force loop). The per-contact functions are defined here,
// inline, and the classes are final: the force loop, which knows the concrete
// types (contact_law.h), calls them without a virtual call.

#include <granular/dem/contact_submodels.h>

#include <cmath>
#include <limits>

namespace granular::dem
{
  /// Linear spring, F = k_n δ (thesis Eq. 2.3, Table 2.1 LSD).
  class HookeNormal final : public NormalModel
  {
  public:
    std::string name() const override { return "hooke"; }
    NormalResponse response(const ContactGeometry &g, const PairCoefficients &c) const override
    {
      return {c.springs.k_n * g.overlap, c.springs.k_n};
    }
    double energy(const ContactGeometry &g, const PairCoefficients &c) const override;
    double contact_time(double m_eff, double r_eff, const PairCoefficients &c,
                        double v) const override;
  };

  /// Hertz, F = K δ^3/2 with K = K_n (Table 2.1 HSD) or 4/3 Y* sqrt(R*) (Eq. 2.6).
  class HertzNormal : public NormalModel
  {
  public:
    explicit HertzNormal(bool material) : use_material(material) {}
    std::string name() const override { return use_material ? "hertz/material" : "hertz"; }
    NormalResponse response(const ContactGeometry &g, const PairCoefficients &c) const override
    {
      return use_material ? response_of<true>(g, c) : response_of<false>(g, c);
    }
    double energy(const ContactGeometry &g, const PairCoefficients &c) const override;
    double contact_time(double m_eff, double r_eff, const PairCoefficients &c,
                        double v) const override;

  protected:
    template <bool material>
    static double prefactor_of(const ContactGeometry &g, const PairCoefficients &c)
    {
      return material ? 4.0 / 3.0 * c.youngs_eff * std::sqrt(g.r_eff) : c.springs.K_n;
    }
    template <bool material>
    static NormalResponse response_of(const ContactGeometry &g, const PairCoefficients &c)
    {
      const double k = prefactor_of<material>(g, c) * std::sqrt(g.overlap); // K δ^1/2
      return {k * g.overlap, 1.5 * k};
    }
    double prefactor(const ContactGeometry &g, const PairCoefficients &c) const
    {
      return use_material ? prefactor_of<true>(g, c) : prefactor_of<false>(g, c);
    }
    bool use_material;
  };

  /// The registered Hertz models: the choice of K is part of the type, so
  /// that the force loop has no select on it (it would not vectorise).
  template <bool material>
  class HertzNormalOf final : public HertzNormal
  {
  public:
    HertzNormalOf() : HertzNormal(material) {}
    NormalResponse response(const ContactGeometry &g, const PairCoefficients &c) const override
    {
      return response_of<material>(g, c);
    }
  };

  class NoDamping final : public DampingModel
  {
  public:
    std::string name() const override { return "none"; }
    void prepare(PairCoefficients &) const override {}
    double coefficient(const ContactGeometry &, const PairCoefficients &, double) const override
    {
      return 0.0;
    }
  };

  /// c_n = 2 γ_n sqrt(m*) with γ_n given (thesis Eq. 2.10).
  class LinearDamping final : public DampingModel
  {
  public:
    std::string name() const override { return "linear"; }
    void prepare(PairCoefficients &) const override {}
    double coefficient(const ContactGeometry &g, const PairCoefficients &c, double) const override
    {
      return 2.0 * c.springs.gamma_n * std::sqrt(g.m_eff);
    }
  };

  /// c_n = -2 β sqrt(S_n m*): exact restitution for the linear spring (Eq. 2.4).
  class RestitutionDamping : public DampingModel
  {
  public:
    std::string name() const override { return "restitution"; }
    void prepare(PairCoefficients &c) const override;
    double coefficient(const ContactGeometry &g, const PairCoefficients &c,
                       double normal_stiffness) const final
    {
      return c.damping_prefactor * std::sqrt(normal_stiffness * g.m_eff);
    }
  };

  /// LIGGGHTS hertz: c_n = -2 sqrt(5/6) β sqrt(S_n m*), S_n = 2 Y* sqrt(R* δ).
  class HertzLiggghtsDamping final : public RestitutionDamping
  {
  public:
    std::string name() const override { return "hertz/liggghts"; }
    void prepare(PairCoefficients &c) const override;
  };

  class NoTangential final : public TangentialModel
  {
  public:
    std::string name() const override { return "none"; }
    bool active() const override { return false; }
    void prepare(PairCoefficients &) const override {}
    double stiffness(const ContactGeometry &, const PairCoefficients &) const override { return 0; }
    double damping(const ContactGeometry &, const PairCoefficients &, double) const override
    {
      return 0.0;
    }
  };

  /// k_t and c_t = 2 γ_t sqrt(m*) given (thesis Eq. 2.12, Table 2.1).
  class LinearTangential final : public TangentialModel
  {
  public:
    std::string name() const override { return "linear_history"; }
    void prepare(PairCoefficients &) const override {}
    double stiffness(const ContactGeometry &, const PairCoefficients &c) const override
    {
      return c.springs.k_t;
    }
    double damping(const ContactGeometry &g, const PairCoefficients &c, double) const override
    {
      return 2.0 * c.springs.gamma_t * std::sqrt(g.m_eff);
    }
  };

  /// Mindlin k_t = 8 G* sqrt(R* δ), c_t = -2 sqrt(5/6) β sqrt(k_t m*) (LIGGGHTS "history").
  class MindlinTangential final : public TangentialModel
  {
  public:
    std::string name() const override { return "mindlin"; }
    void prepare(PairCoefficients &c) const override;
    double stiffness(const ContactGeometry &g, const PairCoefficients &c) const override
    {
      return 8.0 * c.shear_eff * std::sqrt(g.r_eff * g.overlap);
    }
    double damping(const ContactGeometry &g, const PairCoefficients &c,
                   double tangential_stiffness) const override
    {
      return c.tangential_prefactor * std::sqrt(tangential_stiffness * g.m_eff);
    }
  };

  /// |F_t| ≤ μ |F_n| (thesis Eq. 2.14).
  class CoulombFriction final : public FrictionModel
  {
  public:
    std::string name() const override { return "coulomb"; }
    double limit(double normal_force, const PairCoefficients &c) const override
    {
      return c.friction * normal_force;
    }
  };
} // namespace granular::dem

#endif
