#include <granular/core/errors.h>
#include <granular/rheology/bingham.h>
#include <granular/rheology/herschel_bulkley.h>
#include <granular/rheology/newtonian.h>
#include <granular/rheology/rheology_factory.h>

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace granular::rheology
{
  using dealii::ParameterHandler;
  using dealii::Patterns::Double;
  using dealii::Patterns::Selection;

  namespace
  {
    // Per-law subsections are named in prose ("Herschel-Bulkley", not the
    // selector value "herschel_bulkley"): deal.II 9.4 cannot read back a JSON
    // subsection whose name contains '_' (tested in test_factory.cc).

    /// Enters a subsection and leaves it again even if parsing throws, so a
    /// caller that catches InputError gets the handler back at top level.
    struct Subsection
    {
      Subsection(ParameterHandler &prm_, const std::string &name)
        : prm(prm_)
      {
        prm.enter_subsection(name);
      }
      ~Subsection() { prm.leave_subsection(); }
      Subsection(const Subsection &) = delete;
      Subsection &operator=(const Subsection &) = delete;
      ParameterHandler &prm;
    };

    void declare_yield_stress_laws(ParameterHandler &prm)
    {
      prm.enter_subsection("Newtonian");
      prm.declare_entry("Viscosity", "1.95", Double(1e-12, 1e12),
                        "[Pa s] Dynamic viscosity. Default: the effective viscosity of the thesis' "
                        "granular beds, ch. 6 (eta = 1.95 Pa s).");
      prm.leave_subsection();

      // Both yield-stress laws share τ_y; they differ in the rate-dependent part.
      const auto declare_yield_stress_law = [&prm](const char *law, const char *entry, const char *doc) {
        prm.enter_subsection(law);
        prm.declare_entry("Yield stress", "1.0", Double(0, 1e12),
                          "[Pa] Yield stress tau_y. Default: chosen (order one), no source.");
        prm.declare_entry(entry, "1.0", Double(1e-12, 1e12), doc);
      };
      declare_yield_stress_law("Bingham", "Plastic viscosity",
                               "[Pa s] Plastic viscosity mu_p. Default: chosen (order one), no source.");
      prm.leave_subsection();
      declare_yield_stress_law("Herschel-Bulkley", "Consistency",
                               "[Pa s^n] Consistency K of tau = tau_y + K |rate|^n. Default: chosen, no source.");
      prm.declare_entry("Flow index", "0.5", Double(1e-3, 10),
                        "[-] Flow index n (n < 1 shear thinning). Default: typical drilling-mud value, "
                        "cf. thesis Fig. 6.11 insert (Saasen & Ytrehus 2018).");
      prm.leave_subsection();
    }

    void declare_mu_of_i(ParameterHandler &prm)
    {
      // Entry names are read by the DEM calibration fragment: keep them stable.
      prm.enter_subsection("mu(I)");
      prm.declare_entry("Static friction coefficient", "0.38", Double(0, 10),
                        "[-] mu_s, friction at I -> 0. Default: glass beads, Jop, Forterre & "
                        "Pouliquen (2006, Nature 441).");
      prm.declare_entry("Limiting friction coefficient", "0.64", Double(0, 10),
                        "[-] mu_2 > mu_s, friction at I -> infinity. Default: glass beads, Jop et al. (2006).");
      prm.declare_entry("Reference inertial number", "0.279", Double(1e-6, 100),
                        "[-] I_0 of mu(I) = mu_s + (mu_2 - mu_s)/(I_0/I + 1). Default: glass beads, "
                        "Jop et al. (2006).");
      prm.declare_entry("Grain diameter", "0.0005", Double(1e-9, 1),
                        "[m] Grain diameter d in I = |rate| d / sqrt(P/rho_p). Default: the 0.5 mm glass "
                        "beads of Jop et al. (2006).");
      prm.declare_entry("Grain density", "2450", Double(1, 1e5),
                        "[kg/m^3] Grain (intrinsic) density rho_p. Default: glass, Jop et al. (2006).");
      prm.declare_entry("Pressure floor", "0.01", Double(1e-12, 1e9),
                        "[Pa] P_min: pressures P <= P_min (including P <= 0) are replaced by P_min, with "
                        "dEta/dP = 0 there. Default: chosen far below rho_p g d ~ 12 Pa of one grain layer.");
      prm.leave_subsection();

      prm.enter_subsection("Dilatancy");
      prm.declare_entry("Maximum solid fraction", "0.6", Double(0, 1),
                        "[-] phi_max of phi(I) = max(phi_max - b I, phi_min). Default: order of magnitude "
                        "of GDR MiDi (2004) and Forterre & Pouliquen (2008); calibrate with DEM.");
      prm.declare_entry("Dilatancy slope", "0.2", Double(0, 100),
                        "[-] b of phi(I) = max(phi_max - b I, phi_min). Default: order of magnitude of "
                        "GDR MiDi (2004); calibrate with DEM.");
      prm.declare_entry("Minimum solid fraction", "0.5", Double(0, 1),
                        "[-] phi_min < phi_max, where the linear law is clipped. Default: chosen.");
      prm.leave_subsection();
    }

    // The readers below are called inside subsection Rheology.

    Regularization parse_regularization(ParameterHandler &prm)
    {
      Regularization reg;
      reg.type    = regularization_from_string(prm.get("Regularization"));
      reg.epsilon = prm.get_double("Regularization shear rate");
      reg.eta_max = prm.get_double("Maximum viscosity");
      reg.alpha   = prm.get_double("Barker-Gray alpha");
      reg.validate();
      return reg;
    }

    MuOfIParameters parse_mu_of_i(ParameterHandler &prm)
    {
      MuOfIParameters p;
      {
        const Subsection mu_of_i(prm, "mu(I)");
        p.mu_s           = prm.get_double("Static friction coefficient");
        p.mu_2           = prm.get_double("Limiting friction coefficient");
        p.I_0            = prm.get_double("Reference inertial number");
        p.grain_diameter = prm.get_double("Grain diameter");
        p.grain_density  = prm.get_double("Grain density");
        p.pressure_floor = prm.get_double("Pressure floor");
      }
      p.validate();
      return p;
    }

    /// The yield-stress laws share tau_y and the regularisation (read first).
    void parse_yield_stress_law(ParameterHandler &prm, RheologyParameters &p, const char *subsection,
                                const char *consistency)
    {
      p.regularization = parse_regularization(prm);
      const Subsection sub(prm, subsection);
      p.yield_stress_law.yield_stress = prm.get_double("Yield stress");
      p.yield_stress_law.consistency  = prm.get_double(consistency);
      if (p.law_name == "herschel_bulkley")
        p.yield_stress_law.flow_index = prm.get_double("Flow index");
    }

    /// One row per law, keyword -> reader of its constants (the idiom of
    /// the DEM contact models' table): adding a law is one row here and one
    /// case in RheologyParameters::create_law().
    struct LawRow
    {
      const char *keyword;
      void (*parse)(ParameterHandler &prm, RheologyParameters &p);
    };
    const LawRow law_table[] = {
      {"newtonian",
       [](ParameterHandler &prm, RheologyParameters &p) {
         const Subsection sub(prm, "Newtonian");
         p.viscosity = prm.get_double("Viscosity");
       }},
      {"bingham",
       [](ParameterHandler &prm, RheologyParameters &p) {
         parse_yield_stress_law(prm, p, "Bingham", "Plastic viscosity");
       }},
      {"herschel_bulkley",
       [](ParameterHandler &prm, RheologyParameters &p) {
         parse_yield_stress_law(prm, p, "Herschel-Bulkley", "Consistency");
       }},
      {"mu(I)",
       [](ParameterHandler &prm, RheologyParameters &p) {
         p.mu_of_i        = parse_mu_of_i(prm);
         p.regularization = parse_regularization(prm);
       }},
    };

    /// The keywords joined by '|' (the Selection of Rheology/Law).
    std::string law_keywords()
    {
      std::string names;
      for (const LawRow &row : law_table)
        names += (names.empty() ? "" : "|") + std::string(row.keyword);
      return names;
    }
  } // namespace

  void declare_rheology_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Rheology");
    prm.declare_entry("Law", "mu(I)", Selection(law_keywords()), "[-] Constitutive law: " + law_keywords() + ".");
    prm.declare_entry("Regularization", "viscosity cap", Selection(regularization_names()),
                      "[-] How the yield-stress laws stay finite at rest (ignored by newtonian): "
                      "viscosity cap (Lagree, Staron & Popinet 2011), bercovier-engelman "
                      "(Bercovier & Engelman 1980), papanastasiou (Papanastasiou 1987), barker-gray "
                      "(partially regularised, well-posed mu(I) of Barker & Gray 2017, mu(I) only, "
                      "capped by Maximum viscosity). See docs/theory/rheology.md.");
    prm.declare_entry("Regularization shear rate", "0.001", Double(1e-14, 1e6),
                      "[1/s] epsilon of bercovier-engelman (1/|rate| -> 1/sqrt(rate^2 + eps^2)) and "
                      "papanastasiou (factor 1 - exp(-|rate|/eps)). Default: chosen, well below the "
                      "shear rates of the validation flows (1-100 1/s).");
    prm.declare_entry("Maximum viscosity", "1e5", Double(1e-12, 1e20),
                      "[Pa s] eta_max of viscosity cap and barker-gray: eta -> min(eta, eta_max). "
                      "Default: chosen; Lagree et al. (2011) pick it large compared with the flowing "
                      "viscosity (here ~1 Pa s).");
    prm.declare_entry("Barker-Gray alpha", "1.9", Double(1e-6, 1.999999),
                      "[-] alpha of mu = sqrt(alpha/ln(A/I)) below I_1^N; alpha < 2 keeps the law well "
                      "posed as I -> 0. Default: Barker & Gray (2017).");
    declare_yield_stress_laws(prm);
    declare_mu_of_i(prm);
    prm.leave_subsection();
  }

  Regularization parse_regularization_parameters(ParameterHandler &prm)
  {
    const Subsection rheology(prm, "Rheology");
    return parse_regularization(prm);
  }

  MuOfIParameters parse_mu_of_i_parameters(ParameterHandler &prm)
  {
    const Subsection rheology(prm, "Rheology");
    return parse_mu_of_i(prm);
  }

  LinearDilatancy create_dilatancy_law(ParameterHandler &prm)
  {
    const Subsection rheology(prm, "Rheology"), dilatancy(prm, "Dilatancy");
    return LinearDilatancy(prm.get_double("Maximum solid fraction"),
                           prm.get_double("Dilatancy slope"),
                           prm.get_double("Minimum solid fraction"));
  }

  std::unique_ptr<ViscosityLaw> RheologyParameters::create_law() const
  {
    if (law_name == "newtonian")
      return std::make_unique<Newtonian>(viscosity);
    if (law_name == "bingham")
      return std::make_unique<Bingham>(yield_stress_law.yield_stress, yield_stress_law.consistency, *regularization);
    if (law_name == "herschel_bulkley")
      return std::make_unique<HerschelBulkley>(yield_stress_law, *regularization);
    if (law_name == "mu(I)")
      return std::make_unique<MuOfI>(*mu_of_i, *regularization);
    throw InternalError("RheologyParameters::create_law: no law '" + law_name + "'");
  }

  RheologyParameters parse_rheology_parameters(ParameterHandler &prm)
  {
    const Subsection   rheology(prm, "Rheology");
    RheologyParameters p;
    p.law_name = prm.get("Law");
    for (const LawRow &row : law_table)
      if (p.law_name == row.keyword)
        {
          row.parse(prm, p);
          return p;
        }
    throw InputError("Rheology/Law: unknown value \"" + p.law_name + "\"; allowed: " + law_keywords());
  }

  Rheology create_rheology(ParameterHandler &prm)
  {
    Rheology r;
    r.parameters = parse_rheology_parameters(prm);
    r.law        = r.parameters.create_law();
    return r;
  }

  std::unique_ptr<ViscosityLaw> create_viscosity_law(ParameterHandler &prm)
  {
    return parse_rheology_parameters(prm).create_law();
  }
} // namespace granular::rheology
