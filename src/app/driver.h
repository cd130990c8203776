#ifndef granular_app_driver_h
#define granular_app_driver_h

/**
 * @file
 * The `granular` command line (see `granular --help`). main() only sets up
 * MPI and calls run_granular(); everything else — option parsing, scene
 * lookup, parameter parsing, output directory checks, summary.json, exit
 * codes — lives here so it is the same for every scene.
 */

namespace granular
{
  /// Runs the command line; returns the process exit code (ExitCode).
  /// MPI must be initialised.
  int run_granular(int argc, char **argv);
} // namespace granular

#endif
