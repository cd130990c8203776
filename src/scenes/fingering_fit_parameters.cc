#include "fingering_fit_parameters.h"

#include <deal.II/base/parameter_handler.h>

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

  analysis::FingeringOptions parse_fingering_fit_parameters(dealii::ParameterHandler &prm)
  {
    analysis::FingeringOptions o;
    o.fit_start_time         = prm.get_double("Fit start time");
    o.amplitude_limit_factor = prm.get_double("Fit amplitude limit");
    o.linear_regime_limit    = prm.get_double("Linear regime limit");
    o.minimum_wavelength     = prm.get_double("Minimum wavelength");
    o.resolved_factor        = prm.get_double("Resolved factor");
    return o;
  }
} // namespace granular
