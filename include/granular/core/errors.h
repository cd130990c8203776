#ifndef granular_core_errors_h
#define granular_core_errors_h

/**
 * @file
 * The ways a run can end badly, each with its exit code (the exit-code
 * paragraph of README.md): bad input (2, nothing written), numerical
 * failure (3, diagnostics printed, last good output kept), a bug of the
 * program itself (InternalError, 1), anything else (1). A run stopped by a
 * signal ends with 128 + its number (interrupt.h). Code anywhere in the
 * library throws these; only the driver (src/app) turns them into exit
 * codes.
 */

#include <stdexcept>
#include <string>

namespace granular
{
  /// Exit codes of the `granular` executable.
  enum ExitCode : int
  {
    exit_success           = 0,
    exit_other_error       = 1,
    exit_bad_input         = 2,
    exit_numerical_failure = 3,
    /// Stopped by a signal (interrupt.h): this plus the signal number,
    /// 130 for SIGINT, 143 for SIGTERM (the shell's convention).
    exit_interrupted_base = 128
  };

  /**
   * The user gave input we cannot accept: unknown scene or entry, value out
   * of range, missing file, unwritable output directory, inconsistent
   * parameters. The message names the file/entry and the allowed values.
   */
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /**
   * The program misused itself: a caller broke a precondition of a
   * function (a step before a start, a profile of one point). A bug in
   * granular, never the user's input; the driver says so and exits 1.
   */
  class InternalError : public std::logic_error
  {
  public:
    using std::logic_error::logic_error;
  };

  /**
   * A computation failed: no convergence, NaN, time-step collapse, a DEM
   * overlap explosion. The message carries the diagnostics (iteration counts,
   * residuals, offending particles...). Output written so far stays valid.
   */
  class NumericalFailure : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };
} // namespace granular

#endif
