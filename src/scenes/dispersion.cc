// Scene `dispersion`: the linear-stability prediction of the granular RT
// instability (thesis ch. 6, appendix 6A) — n(k) from every model of the
// stability module, the characteristic wavelength, the viscosity (given,
// inverted from λ_c, or calibrated together with an effective gravity from
// (λ_c, n(k_c))), and the yield criterion Y. No mesh, no particles.
#include <granular/core/errors.h>
#include <granular/core/run_context.h>
#include <granular/core/scene.h>
#include <granular/io/csv.h>
#include <granular/io/plot.h>
#include <granular/stability/closed_form.h>
#include <granular/stability/floquet.h>
#include <granular/stability/inversion.h>
#include <granular/stability/layered_system.h>
#include <granular/stability/root_finding.h>
#include <granular/stability/viscosity_correlation.h>
#include <granular/stability/wavenumbers.h>
#include <granular/stability/yield_criterion.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <cmath>

namespace granular
{
  namespace
  {
    using namespace stability;
    using dealii::ParameterHandler;
    namespace Patterns = dealii::Patterns;

    class DispersionScene : public Scene
    {
    public:
      void declare_parameters(ParameterHandler &prm) const override;
      void parse_parameters(ParameterHandler &prm) override;
      void run(RunContext &ctx) override;

    private:
      enum class ViscositySource { given, from_wavelength, calibrate };
      enum class CharacteristicMode { simplified, exact };

      TwoMedia            media;
      ViscositySource     source = ViscositySource::given;
      CharacteristicMode  characteristic = CharacteristicMode::simplified;
      double              measured_wavelength = 0, measured_growth_rate = 0;
      double              k_min = 0, k_max = 0;
      unsigned int        n_points = 0;
      bool                finite_box = false;
      Layer               heavy_layer, light_layer;
      Vibration           vibration;

      bool has_drag() const
      {
        return heavy_layer.drag > 0 || light_layer.drag > 0 || heavy_layer.vertical_drag.value_or(0) > 0 ||
               light_layer.vertical_drag.value_or(0) > 0;
      }
      /// The finite box's curve: Floquet exponents when vibrated (with inertia).
      double box_rate(const LayeredProblem &box, double K) const
      {
        return vibration.amplitude > 0 && box.inertia == Inertia::included ?
                 floquet_exponent(box, K, vibration).exponent :
                 growth_rate_layered(box, K);
      }
      YieldInput          yield;
      double              interface_pressure = -1;
      std::vector<double> reference_k, reference_n, reference_error;
      std::vector<std::string> reference_labels;

      /// The boxes of the finite-box curves: with the gas (as configured),
      /// in creeping flow, and without the gas (no drag, no vibration).
      struct Boxes
      {
        LayeredProblem with_gas, creeping, bare;
        bool           gas      = false; ///< drag or vibration configured
        bool           darcy_ok = false; ///< every drag > 0: the Darcy limit exists
      };

      void   resolve_viscosity(io::Json &summary);
      double characteristic_mode(io::Json &summary) const; ///< returns K_c
      void   yield_figures(io::Json &summary, double lambda_c);
      Boxes  boxes() const;
      void   box_figures(RunContext &ctx, io::Json &summary, const Boxes &b, double K_c) const;
      io::Table dispersion_table(const Boxes &b) const;
      void   write_plot(RunContext &ctx, const io::Table &table, const Boxes &b) const;
    };

    Wall wall_from(const std::string &name) { return name == "free-slip" ? Wall::free_slip : Wall::no_slip; }

    void DispersionScene::declare_parameters(ParameterHandler &prm) const
    {
      prm.enter_subsection("Media");
      prm.declare_entry("Heavy particle density", "6000", Patterns::Double(1e-6, 1e5),
                        "[kg/m^3] Particle density rho_H of the heavy (upper) medium. Thesis: 6000.");
      prm.declare_entry("Light particle density", "2500", Patterns::Double(1e-6, 1e5),
                        "[kg/m^3] Particle density rho_L of the light (lower) medium. Thesis: 2500.");
      prm.declare_entry("Solid fraction", "0.6", Patterns::Double(1e-6, 1.0),
                        "[-] Bulk solid fraction phi of both media (thesis, coarse grained: 0.6 +- 0.03).");
      prm.declare_entry("Heavy viscosity", "1.95", Patterns::Double(0, 1e12),
                        "[Pa s] Effective viscosity eta_H (used when Viscosity/Source = given; "
                        "otherwise its ratio to Light viscosity is kept). Thesis: 1.95.");
      prm.declare_entry("Light viscosity", "1.95", Patterns::Double(0, 1e12),
                        "[Pa s] Effective viscosity eta_L. Thesis: 1.95 (equal viscosities).");
      prm.declare_entry("Gravity", "9.81", Patterns::Double(0, 1e4),
                        "[m/s^2] Driving gravity g (replaced by the fitted g_eff when "
                        "Viscosity/Source = calibrate).");
      prm.leave_subsection();

      prm.enter_subsection("Viscosity");
      prm.declare_entry("Source", "given", Patterns::Selection("given|from wavelength|calibrate"),
                        "[-] given: use Media/Heavy and Light viscosity. from wavelength: invert "
                        "Eq. 6.12 for eta_H = eta_L from the measured wavelength. calibrate: fit "
                        "(eta, g_eff) so that the fastest mode of Eq. 6.8 has the measured "
                        "wavelength and growth rate (docs/theory/stability.md).");
      prm.declare_entry("Measured wavelength", "0.0667", Patterns::Double(1e-9, 1e6),
                        "[m] Characteristic wavelength lambda_c = 1/k_c (thesis: 66.7 mm, k_c = 0.015 1/mm).");
      prm.declare_entry("Measured growth rate", "1.67", Patterns::Double(1e-12, 1e6),
                        "[1/s] Growth rate n(k_c) of the characteristic mode (thesis CFD-DEM: 1.67; "
                        "experiment: 1.75).");
      prm.declare_entry("Characteristic mode", "Eq. 6.12", Patterns::Selection("Eq. 6.12|fastest of Eq. 6.8"),
                        "[-] How k_c is reported: from the simplified Eq. 6.12 (the thesis' "
                        "definition) or as the fastest-growing mode of the exact relation Eq. 6.8.");
      prm.leave_subsection();

      prm.enter_subsection("Wavenumbers");
      prm.declare_entry("Minimum k", "0.002", Patterns::Double(1e-9, 1e6),
                        "[1/mm] Smallest wavenumber k = 1/lambda of the curve (K = 2 pi k).");
      prm.declare_entry("Maximum k", "0.1", Patterns::Double(1e-9, 1e6),
                        "[1/mm] Largest wavenumber of the curve.");
      prm.declare_entry("Number of points", "200", Patterns::Integer(2, 1000000),
                        "[-] Points of the curve, log-spaced.");
      prm.leave_subsection();

      prm.enter_subsection("Finite box");
      prm.declare_entry("Enabled", "true", Patterns::Bool(),
                        "[-] Also compute the finite-layer relation (8x8 system) for the box below.");
      prm.declare_entry("Heavy layer height", "0.1", Patterns::Double(1e-9, 1e6),
                        "[m] Thickness h_H of the heavy layer (thesis simulations: 100 mm).");
      prm.declare_entry("Light layer height", "0.1", Patterns::Double(1e-9, 1e6),
                        "[m] Thickness h_L of the light layer (thesis simulations: 100 mm).");
      // The names before they agreed with dem_fingering's.
      prm.declare_alias("Heavy layer height", "Heavy layer thickness", true);
      prm.declare_alias("Light layer height", "Light layer thickness", true);
      prm.declare_entry("Top wall", "free-slip", Patterns::Selection("no-slip|free-slip"),
                        "[-] Condition at the top of the heavy layer (the bed's free surface is "
                        "closest to free-slip).");
      prm.declare_entry("Bottom wall", "no-slip", Patterns::Selection("no-slip|free-slip"),
                        "[-] Condition at the bottom of the light layer (gas distributor).");
      prm.declare_entry("Heavy drag coefficient", "0", Patterns::Double(0, 1e12),
                        "[kg/(m^3 s)] The gas' drag on the heavy medium's motion across gravity (a friction "
                        "-beta u per bulk volume; the rayleigh_taylor scene's Fluidization/Drag on grain motion "
                        "gives it, 4652 for the thesis' heavy grains at 1.13 m/s).");
      prm.declare_entry("Light drag coefficient", "0", Patterns::Double(0, 1e12),
                        "[kg/(m^3 s)] The same for the light medium (2704).");
      prm.declare_entry("Heavy vertical drag coefficient", "-1", Patterns::Double(-1, 1e12),
                        "[kg/(m^3 s)] Along gravity, if it differs (17841 for the thesis' heavy grains, gas "
                        "straight up each column); -1: the same as across.");
      prm.declare_entry("Light vertical drag coefficient", "-1", Patterns::Double(-1, 1e12),
                        "[kg/(m^3 s)] The same for the light medium (11000); -1: as across.");
      prm.declare_entry("Vibration amplitude", "0", Patterns::Double(0, 1),
                        "[m] The container's vertical vibration A sin(2 pi f t) (thesis: 1 mm); 0: none. With "
                        "it the finite-box curve is the Floquet exponent of each mode (inertia only; the "
                        "vibration averages out in creeping flow).");
      prm.declare_entry("Vibration frequency", "10", Patterns::Double(0, 1e4),
                        "[Hz] f of the vibration (thesis: 10 Hz); > 0 when the amplitude is.");
      prm.leave_subsection();

      prm.enter_subsection("Yield criterion");
      prm.declare_entry("Static friction coefficient", "0.38", Patterns::Double(1e-6, 10),
                        "[-] mu_s in tau_y = mu_s P (Eq. 6.17); thesis: 0.38 for spheres.");
      prm.declare_entry("Critical yield parameter", "15.7", Patterns::Double(1e-6, 1e6),
                        "[-] Y_c: fingering when Y > Y_c (thesis fig. 6.12: 15.7 +- 1.98).");
      prm.declare_entry("Interface pressure", "-1", Patterns::Double(-1, 1e9),
                        "[Pa] Granular (contact) pressure P at the interface; -1: not given "
                        "(only the critical pressure is reported).");
      prm.leave_subsection();

      prm.enter_subsection("Reference data");
      prm.declare_entry("Wavenumbers", "0.015, 0.015", Patterns::List(Patterns::Double(0, 1e6)),
                        "[1/mm] Wavenumbers of measured growth rates drawn on the plot.");
      prm.declare_entry("Growth rates", "1.67, 1.75", Patterns::List(Patterns::Double(0, 1e6)),
                        "[1/s] Measured growth rates (thesis: CFD-DEM 1.67 +- 0.05, experiment 1.75 +- 0.04).");
      prm.declare_entry("Errors", "0.05, 0.04", Patterns::List(Patterns::Double(0, 1e6)),
                        "[1/s] Their uncertainties (error bars).");
      prm.declare_entry("Labels", "thesis CFD-DEM n_S(k_c); thesis experiment n_E(k_c)",
                        Patterns::List(Patterns::Anything(), 0, 100, ";"),
                        "[-] Legend labels, separated by ';'.");
      prm.leave_subsection();
    }

    void DispersionScene::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Media");
      media.rho_H = prm.get_double("Heavy particle density");
      media.rho_L = prm.get_double("Light particle density");
      media.phi   = prm.get_double("Solid fraction");
      media.eta_H = prm.get_double("Heavy viscosity");
      media.eta_L = prm.get_double("Light viscosity");
      media.g     = prm.get_double("Gravity");
      prm.leave_subsection();

      prm.enter_subsection("Viscosity");
      const std::string s = prm.get("Source");
      source = s == "given" ? ViscositySource::given :
               s == "from wavelength" ? ViscositySource::from_wavelength : ViscositySource::calibrate;
      measured_wavelength  = prm.get_double("Measured wavelength");
      measured_growth_rate = prm.get_double("Measured growth rate");
      characteristic = prm.get("Characteristic mode") == "Eq. 6.12" ? CharacteristicMode::simplified
                                                                     : CharacteristicMode::exact;
      prm.leave_subsection();

      prm.enter_subsection("Wavenumbers");
      k_min    = prm.get_double("Minimum k");
      k_max    = prm.get_double("Maximum k");
      n_points = prm.get_integer("Number of points");
      prm.leave_subsection();
      if (!(k_max > k_min))
        throw InputError("Wavenumbers/Maximum k (" + std::to_string(k_max) +
                         ") must exceed Wavenumbers/Minimum k (" + std::to_string(k_min) + ")");

      prm.enter_subsection("Finite box");
      finite_box              = prm.get_bool("Enabled");
      heavy_layer.thickness   = prm.get_double("Heavy layer height");
      light_layer.thickness   = prm.get_double("Light layer height");
      heavy_layer.wall        = wall_from(prm.get("Top wall"));
      light_layer.wall        = wall_from(prm.get("Bottom wall"));
      heavy_layer.drag        = prm.get_double("Heavy drag coefficient");
      light_layer.drag        = prm.get_double("Light drag coefficient");
      for (auto [layer, entry] : {std::pair{&heavy_layer, "Heavy vertical drag coefficient"},
                                  std::pair{&light_layer, "Light vertical drag coefficient"}})
        if (const double beta_z = prm.get_double(entry); beta_z >= 0)
          layer->vertical_drag = beta_z;
      vibration.amplitude     = prm.get_double("Vibration amplitude");
      vibration.frequency     = prm.get_double("Vibration frequency");
      prm.leave_subsection();
      if (vibration.amplitude > 0 && !(vibration.frequency > 0))
        throw InputError("Finite box/Vibration frequency: must be > 0 Hz when Vibration amplitude > 0, got " +
                         std::to_string(vibration.frequency));
      if (!finite_box && (has_drag() || vibration.amplitude > 0))
        throw InputError("Finite box: drag and vibration are properties of the finite box: set Enabled = true");

      prm.enter_subsection("Yield criterion");
      yield.mu_s         = prm.get_double("Static friction coefficient");
      yield.Y_c          = prm.get_double("Critical yield parameter");
      interface_pressure = prm.get_double("Interface pressure");
      prm.leave_subsection();

      prm.enter_subsection("Reference data");
      auto doubles = [&](const char *entry) {
        return dealii::Utilities::string_to_double(dealii::Utilities::split_string_list(prm.get(entry)));
      };
      reference_k      = doubles("Wavenumbers");
      reference_n      = doubles("Growth rates");
      reference_error  = doubles("Errors");
      reference_labels = dealii::Utilities::split_string_list(prm.get("Labels"), ';');
      prm.leave_subsection();
      if (reference_k.size() != reference_n.size() || reference_labels.size() != reference_k.size() ||
          (!reference_error.empty() && reference_error.size() != reference_k.size()))
        throw InputError("Reference data: Wavenumbers, Growth rates, Errors and Labels must have "
                         "the same number of items");

      media.validate("Media");
      if (!(media.rho_H > media.rho_L))
        throw InputError("Media: Heavy particle density must exceed Light particle density "
                         "(otherwise the stratification is stable and there is nothing to grow)");
      if (source == ViscositySource::given && media.eta_H + media.eta_L == 0)
        throw InputError("Media: Heavy and Light viscosity are both 0 (inviscid): no "
                         "characteristic wavelength exists; give a viscosity or another Source");
    }

    void DispersionScene::resolve_viscosity(io::Json &summary)
    {
      if (source == ViscositySource::from_wavelength)
        {
          media.eta_H = media.eta_L = viscosity_from_wavelength(media, measured_wavelength);
          summary["viscosity_source"] = "Eq. 6.12 inverted from the measured wavelength";
        }
      else if (source == ViscositySource::calibrate)
        {
          Calibration cal = calibrate_viscosity_and_gravity(media, measured_wavelength, measured_growth_rate);
          const double ratio = media.eta_H > 0 ? media.eta_L / media.eta_H : 1.0;
          summary["viscosity_source"] = "fitted with g_eff to (lambda_c, n(k_c)) by Eq. 6.8";
          if (has_drag() || vibration.amplitude > 0)
            {
              // The same fit for the box with its drag and vibration (the
              // drag-free Eq. 6.8 fit is the start, and is reported beside).
              summary["eta_drag_free_Pa_s"]   = cal.eta;
              summary["g_eff_drag_free_m_per_s2"] = cal.g_eff;
              const LayeredProblem box{media, heavy_layer, light_layer, Inertia::included};
              const BoxCalibration c = calibrate_box(box, measured_wavelength, measured_growth_rate, vibration, cal);
              cal.eta = c.eta, cal.g_eff = c.g_eff;
              summary["viscosity_source"] = std::string("fitted with g_eff to (lambda_c, n(k_c)) of the finite box") +
                                            (has_drag() ? " with drag" : "") +
                                            (vibration.amplitude > 0 ? " and vibration (Floquet)" : "");
              summary["calibration_iterations"] = int(c.iterations);
            }
          media.eta_H = cal.eta;
          media.eta_L = cal.eta * ratio;
          summary["g_hydrostatic_m_per_s2"] = 9.81;
          summary["weight_fraction_driving"] = cal.g_eff / 9.81;
          media.g = cal.g_eff;
        }
      else
        summary["viscosity_source"] = "given";
    }

    void DispersionScene::run(RunContext &ctx)
    {
      io::Json &summary = ctx.summary();
      resolve_viscosity(summary);
      const double K_c      = characteristic_mode(summary);
      const double lambda_c = wavelength(K_c);
      yield_figures(summary, lambda_c);
      const Boxes b = boxes();
      box_figures(ctx, summary, b, K_c);
      const io::Table table = dispersion_table(b);
      if (!ctx.is_root())
        return;
      table.write_csv(ctx.path("dispersion.csv"));
      write_plot(ctx, table, b);
      ctx.log() << "  k_c = " << 1e-3 / lambda_c << " 1/mm (lambda_c = " << lambda_c * 1e3
                << " mm), n(k_c) = " << growth_rate_closed_form(media, K_c) << " 1/s, eta = " << media.eta_H
                << " Pa s, g = " << media.g << " m/s^2\n"
                << "  plot: " << ctx.path("dispersion.png").string() << "\n";
    }

    /// The closed-form figures of the semi-infinite layers at the
    /// characteristic mode (Eq. 6.12's or the exact fastest of Eq. 6.8).
    double DispersionScene::characteristic_mode(io::Json &summary) const
    {
      const FastestMode exact_fastest = fastest_mode_closed_form(media);
      const double      K_c = characteristic == CharacteristicMode::simplified
                                ? characteristic_wavenumber_simplified(media)
                                : exact_fastest.K;
      const double n_c = growth_rate_closed_form(media, K_c);
      const double lambda_c = wavelength(K_c);

      summary["k_c_per_mm"]  = 1e-3 / lambda_c; // the thesis k = 1/lambda
      summary["lambda_c_mm"] = lambda_c * 1e3;
      summary["n_c_per_s"]   = n_c;
      summary["eta_Pa_s"]    = media.eta_H;
      summary["eta_L_Pa_s"]  = media.eta_L;
      summary["g_eff_m_per_s2"] = media.g;
      summary["characteristic_mode"] =
        characteristic == CharacteristicMode::simplified ? "Eq. 6.12" : "fastest of Eq. 6.8";
      summary["n_simplified_at_k_c_per_s"] = growth_rate_simplified(media, K_c);
      summary["exact_fastest_k_per_mm"]    = 1e-3 / wavelength(exact_fastest.K);
      summary["exact_fastest_n_per_s"]     = exact_fastest.n;
      summary["colafigli_eta_at_n_c_Pa_s"] = ColafigliCorrelation{}.viscosity(n_c, media.phi);
      return K_c;
    }

    /// The critical interface pressure at the characteristic wavelength,
    /// and Y with the prediction when the interface pressure is given.
    void DispersionScene::yield_figures(io::Json &summary, const double lambda_c)
    {
      yield.rho_H = media.rho_H;
      yield.rho_L = media.rho_L;
      yield.phi = media.phi;
      yield.g = media.g;
      yield.lambda_c = lambda_c;
      summary["critical_interface_pressure_Pa"] = critical_pressure(yield);
      if (interface_pressure >= 0)
        {
          summary["yield_parameter_Y"]   = yield_parameter(yield, interface_pressure);
          summary["fingering_predicted"] = fingering_predicted(yield, interface_pressure);
        }
    }

    DispersionScene::Boxes DispersionScene::boxes() const
    {
      Boxes b;
      b.with_gas          = LayeredProblem{media, heavy_layer, light_layer, Inertia::included};
      b.creeping          = b.with_gas;
      b.creeping.inertia  = Inertia::creeping_flow;
      b.bare              = b.with_gas;
      b.bare.heavy.drag = b.bare.light.drag = 0;
      b.bare.heavy.vertical_drag = b.bare.light.vertical_drag = std::nullopt;
      b.gas      = has_drag() || vibration.amplitude > 0;
      b.darcy_ok = heavy_layer.drag > 0 && light_layer.drag > 0 && heavy_layer.vertical_drag.value_or(1) > 0 &&
                   light_layer.vertical_drag.value_or(1) > 0;
      return b;
    }

    /// The finite box's rate at K_c and, with the gas' drag and the
    /// vibration, its own fastest mode (the closed-form figures know neither).
    void DispersionScene::box_figures(RunContext &ctx, io::Json &summary, const Boxes &b, const double K_c) const
    {
      if (finite_box)
        summary["n_finite_box_at_k_c_per_s"] = box_rate(b.with_gas, K_c);
      if (!b.gas)
        return;
      const MaximumResult fastest = maximise_log([&](double K) { return box_rate(b.with_gas, K); },
                                                 2 * M_PI * k_min * 1e3, 2 * M_PI * k_max * 1e3, 1e-8);
      summary["box_k_c_per_mm"]      = 1e-3 / wavelength(fastest.argmax);
      summary["box_lambda_c_mm"]     = wavelength(fastest.argmax) * 1e3;
      summary["box_n_c_per_s"]       = fastest.value;
      summary["box_vibrated"]        = vibration.amplitude > 0;
      summary["drag_heavy_per_m3_s"] = heavy_layer.drag;
      summary["drag_light_per_m3_s"] = light_layer.drag;
      ctx.log() << "  finite box with the gas: lambda_c = " << wavelength(fastest.argmax) * 1e3
                << " mm, n(k_c) = " << fastest.value << " 1/s\n";
    }

    /// n(k) of every model on the log-spaced wavenumbers.
    io::Table DispersionScene::dispersion_table(const Boxes &b) const
    {
      // n(k) of every model. Columns: the thesis' k = 1/lambda in 1/mm, then K.
      std::vector<std::string> columns = {"k_per_mm", "K_per_m", "n_eq6_8_per_s",
                                          "n_interface_system_per_s", "n_eq6_10_per_s",
                                          "n_inviscid_per_s", "n_creeping_per_s"};
      if (finite_box)
        {
          columns.push_back("n_finite_box_per_s");
          columns.push_back("n_finite_box_creeping_per_s");
        }
      if (b.gas)
        columns.push_back("n_finite_box_without_gas_per_s"); // no drag, no vibration
      if (b.darcy_ok)
        columns.push_back("n_darcy_per_s");
      io::Table table(columns);
      const bool creeping_ok = media.eta_H > 0 && media.eta_L > 0;
      for (unsigned int i = 0; i < n_points; ++i)
        {
          const double k = k_min * std::pow(k_max / k_min, double(i) / (n_points - 1));
          const double K = 2 * M_PI * k * 1e3; // k = 1/lambda
          std::vector<double> row = {k, K, growth_rate_closed_form(media, K),
                                     growth_rate_interface_system(media, K),
                                     growth_rate_simplified(media, K), growth_rate_inviscid(media, K),
                                     growth_rate_creeping(media, K)};
          if (finite_box)
            {
              row.push_back(box_rate(b.with_gas, K));
              row.push_back(creeping_ok || has_drag() ? growth_rate_layered(b.creeping, K) : NAN);
            }
          if (b.gas)
            row.push_back(growth_rate_layered(b.bare, K));
          if (b.darcy_ok)
            row.push_back(growth_rate_darcy(b.with_gas, K));
          table.add_row(row);
        }
      return table;
    }

    void DispersionScene::write_plot(RunContext &ctx, const io::Table &table, const Boxes &b) const
    {
      const bool with_gas = b.gas, darcy_ok = b.darcy_ok;
      io::Plot plot("Granular RT dispersion relation (eta = " + std::to_string(media.eta_H).substr(0, 5) +
                      " Pa s, g = " + std::to_string(media.g).substr(0, 5) + " m/s^2)",
                    "k = 1/lambda [1/mm]", "growth rate n [1/s]");
      const auto k = table.column("k_per_mm");
      plot.add({"Eq. 6.8 (exact, semi-infinite)", k, table.column("n_eq6_8_per_s"), "-"})
        .add({"Eq. 6.10 (simplified)", k, table.column("n_eq6_10_per_s"), "--"})
        .add({"inviscid sqrt(A g K)", k, table.column("n_inviscid_per_s"), ":"})
        .add({"creeping flow", k, table.column("n_creeping_per_s"), "-."});
      if (finite_box)
        plot.add({with_gas ? std::string("finite box with gas drag") +
                               (vibration.amplitude > 0 ? " and vibration (Floquet)" : "") :
                             std::string("finite box (8x8, walls)"),
                  k, table.column("n_finite_box_per_s"), "-"});
      if (with_gas)
        plot.add({"finite box without the gas", k, table.column("n_finite_box_without_gas_per_s"), "--"});
      if (darcy_ok)
        plot.add({"Darcy limit (drag only, no viscosity)", k, table.column("n_darcy_per_s"), ":"});
      for (std::size_t i = 0; i < reference_k.size(); ++i)
        plot.add({reference_labels[i], {reference_k[i]}, {reference_n[i]}, i ? "s" : "o",
                  reference_error.empty() ? std::vector<double>{} : std::vector<double>{reference_error[i]}});
      double n_top = 0;
      for (double n : table.column(with_gas ? "n_finite_box_per_s" : "n_eq6_8_per_s"))
        n_top = std::max(n_top, n);
      for (double n : reference_n)
        n_top = std::max(n_top, n);
      plot.log_x().y_range(0, 1.3 * n_top);
      plot.write_png(ctx.path("dispersion.png"));

    }
  } // namespace

  std::unique_ptr<Scene> make_dispersion_scene() { return std::make_unique<DispersionScene>(); }
} // namespace granular
