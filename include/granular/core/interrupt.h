#ifndef granular_core_interrupt_h
#define granular_core_interrupt_h

/**
 * @file
 * Stopping a run cleanly on SIGINT (Ctrl-C) or SIGTERM (kill, a batch
 * system's time limit). The executable installs the handlers before a
 * scene runs; the first signal only sets a flag, which long-running loops
 * poll: Progress::update() does, so every scene's time loop stops at its
 * next progress update. throw_if_interrupted() then throws Interrupted, the
 * driver catches it, writes summary.json with "status": "interrupted" and
 * exits with 128 + the signal number (130 for SIGINT, 143 for SIGTERM). A
 * second signal ends the process at once (the default action).
 *
 * Under MPI every rank polls its own flag; mpirun forwards the signal to
 * every rank.
 */

namespace granular
{
  /**
   * Thrown where a loop finds that a stop was requested. Deliberately not a
   * std::exception: code that recovers from solver errors with
   * `catch (const std::exception &)` must not swallow a stop request.
   */
  class Interrupted
  {
  public:
    explicit Interrupted(int signal_number) : signal(signal_number) {}
    /// The signal that asked for the stop (SIGINT, SIGTERM).
    int signal_number() const { return signal; }
    /// "SIGINT", "SIGTERM" or "signal N".
    const char *signal_name() const;

  private:
    int signal;
  };

  /// Installs the SIGINT and SIGTERM handlers (the first signal sets the
  /// flag, the second one terminates) and clears the flag.
  void install_interrupt_handlers();
  /// Restores the default actions of SIGINT and SIGTERM.
  void remove_interrupt_handlers();

  /// The signal received since install_interrupt_handlers(), 0 if none.
  int interrupt_signal();
  /// True once a stop was requested.
  inline bool interrupt_requested() { return interrupt_signal() != 0; }
  /// Throws Interrupted if a stop was requested. Call it from loops, between
  /// steps (never from inside a callback of a C library).
  void throw_if_interrupted();

  /// Requests a stop as a signal would (tests, or a scene that wants to
  /// end a run cleanly).
  void request_interrupt(int signal_number);
  /// Clears the flag.
  void clear_interrupt();
} // namespace granular

#endif
