#ifndef granular_segregation_checks_h
#define granular_segregation_checks_h

// The argument checks the segregation models share. They name the range and
// unit in the analysis module's one message format (reject_argument), so a
// scene can pass the InputError on unchanged (exit 2).

#include <granular/analysis/argument_check.h>

#include <cmath>
#include <string>

namespace granular::segregation::detail
{
  /// "range unit", or just "range" for a dimensionless quantity.
  inline std::string with_unit(const char *range, const char *unit)
  {
    return *unit ? std::string(range) + " " + unit : std::string(range);
  }

  /// Rejects anything but a finite value > 0.
  inline void require_positive(const char *function, const char *what, double value,
                               const char *unit)
  {
    if (!(value > 0.0) || !std::isfinite(value))
      analysis::reject_argument(function, what, value, with_unit("(0, inf)", unit).c_str());
  }

  /// Rejects anything but a finite value ≥ 0.
  inline void require_non_negative(const char *function, const char *what, double value,
                                   const char *unit)
  {
    if (!(value >= 0.0) || !std::isfinite(value))
      analysis::reject_argument(function, what, value, with_unit("[0, inf)", unit).c_str());
  }

  /// Rejects NaN and ±inf.
  inline void require_finite(const char *function, const char *what, double value,
                             const char *unit)
  {
    if (!std::isfinite(value))
      analysis::reject_argument(function, what, value, with_unit("(-inf, inf)", unit).c_str());
  }

  /// Rejects anything outside (0, 1] (solid fractions).
  inline void require_fraction(const char *function, const char *what, double value)
  {
    if (!(value > 0.0 && value <= 1.0))
      analysis::reject_argument(function, what, value, "(0, 1]");
  }
} // namespace granular::segregation::detail

#endif
