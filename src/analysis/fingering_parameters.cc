// The shared fingering-analysis entries (analysis/fingering_parameters.h).
#include <granular/analysis/fingering_parameters.h>
#include <granular/core/errors.h>
#include <granular/core/parameter_file.h>

#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <string>

namespace granular
{
  void declare_fingering_fit_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    prm.declare_entry("Fit start time", "0", Double(0, 1e12),
                      "[s] The growth fits ignore samples before this time (e.g. the start-up from rest of an "
                      "inertial run, before the growing eigenmode dominates).");
    prm.declare_entry("Fit amplitude limit", "0.4", Double(1e-6, 10),
                      "[-] The exponential fit of A(k, t) uses the times where A < this times lambda (thesis: 0.4).");
    prm.declare_entry("Linear regime limit", "0.15", Double(0, 10),
                      "[-] The linear regime ends at the first sample where the interface's peak-to-peak "
                      "amplitude exceeds this times the wavelength of its dominant mode; no mode is fitted beyond "
                      "it (with many modes of similar size the interface turns nonlinear long before one mode "
                      "reaches its own amplitude limit). 0: no such cut.");
    prm.declare_entry("Resolved factor", "10", Double(0, 1e12),
                      "[-] A mode's fit counts only if, at the end of its window, its amplitude is at least this "
                      "times the median amplitude over all modes (the spectrum's background: extraction noise of a "
                      "particle interface, which grows as the interface steepens). 0 keeps every fit: for a "
                      "continuum run seeded with broadband noise, where every mode carries signal.");
    prm.declare_entry("Minimum wavelength", "0", Double(0, 1e12),
                      "[m] k_c is sought among modes at least this long (shorter ones are listed but are "
                      "under-resolved); 0: the scene's resolution limit (8 finest cells, or 8 particle diameters), and no shorter "
                      "than the shortest seeded noise mode (unseeded modes grow by nonlinear coupling).");
  }

  analysis::FingeringFitParameters parse_fingering_fit_parameters(dealii::ParameterHandler &prm)
  {
    analysis::FingeringFitParameters o;
    o.fit_start_time         = prm.get_double("Fit start time");
    o.amplitude_limit_factor = prm.get_double("Fit amplitude limit");
    o.linear_regime_limit    = prm.get_double("Linear regime limit");
    o.minimum_wavelength     = prm.get_double("Minimum wavelength");
    o.resolved_factor        = prm.get_double("Resolved factor");
    return o;
  }

  void declare_yield_criterion_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Yield criterion");
    // Both > 0: Y divides by mu_s, and the report divides by Y_c.
    prm.declare_entry("Static friction", "law", dealii::Patterns::Anything(),
                      "[-] mu_s > 0 of tau_y = mu_s P in Y = phi (rho_H - rho_L) g lambda_c / tau_y: a number, or "
                      "'law' (the heavy medium's mu(I) mu_s; the thesis' 0.38 where there is no mu(I) law, as in "
                      "dem_fingering).");
    prm.declare_entry("Critical value", "15.7", dealii::Patterns::Double(1e-6, 1e12),
                      "[-] Y_c > 0 (thesis: 15.7 +- 1.98).");
    prm.leave_subsection();
  }

  YieldCriterionParameters parse_yield_criterion_parameters(dealii::ParameterHandler &prm)
  {
    YieldCriterionParameters y;
    prm.enter_subsection("Yield criterion");
    const std::string mu = prm.get("Static friction");
    y.critical_value     = prm.get_double("Critical value");
    prm.leave_subsection();
    if (mu == "law")
      return y;
    try
      {
        std::size_t used = 0;
        const double v   = std::stod(mu, &used);
        if (used != mu.size() || !(v > 0) || !std::isfinite(v))
          throw std::invalid_argument(mu);
        y.static_friction = v;
      }
    catch (const std::exception &)
      {
        throw InputError("Yield criterion/Static friction: must be 'law' or a number > 0, got '" + value_for_message(mu) + "'");
      }
    return y;
  }
} // namespace granular
