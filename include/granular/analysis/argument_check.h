#ifndef granular_analysis_argument_check_h
#define granular_analysis_argument_check_h

/**
 * @file
 * One way for every function of the analysis module to reject an argument:
 * an InputError whose message names the function, the argument, the value
 * given and the allowed range, so that a scene can pass it on unchanged
 * (exit 2).
 */

#include <string>

namespace granular::analysis
{
  /// Throws InputError "`function`: `what` = `value` is outside the allowed range `range`".
  [[noreturn]] void reject_argument(const char *function, const std::string &what, double value,
                                    const char *range);

  /// Throws InputError "`function`: `message`" (for conditions that are not one value in a range).
  [[noreturn]] void reject_input(const char *function, const std::string &message);
} // namespace granular::analysis

#endif
