// The single formatter of the analysis module's InputError messages.
#include <granular/analysis/argument_check.h>
#include <granular/core/errors.h>

#include <sstream>

namespace granular::analysis
{
  void reject_argument(const char *function, const std::string &what, double value, const char *range)
  {
    std::ostringstream s;
    s.precision(17);
    s << function << ": " << what << " = " << value << " is outside the allowed range " << range;
    throw InputError(s.str());
  }

  void reject_input(const char *function, const std::string &message)
  {
    throw InputError(std::string(function) + ": " + message);
  }
} // namespace granular::analysis
