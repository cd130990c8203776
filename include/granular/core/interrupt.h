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
 * second signal ends the process at once (the default action), unless the
 * process is a rank started by mpirun: there a second signal is the same
 * request arriving twice (a batch system signals the ranks and mpirun, and
 * mpirun passes it on), and mpirun ends the ranks itself when it gives up
 * waiting (Open MPI: SIGKILL odls_base_sigkill_timeout seconds after its
 * SIGTERM, README.md).
 *
 * Under MPI a signal may reach one rank, or the ranks at different steps:
 * the ranks given to install_interrupt_handlers() combine their flags at
 * every poll of Progress::update() (one MPI_Allreduce of an int), so that
 * all of them stop at the same step, and rank 0 writes the summary.
 */

#include <mpi.h>

#include <functional>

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
  /// flag, a second one terminates unless mpirun started the process) and
  /// clears the flag. `ranks`: the
  /// processes that run the scene together and must stop together
  /// (agreed_interrupt_signal); MPI_COMM_NULL for this process alone.
  void install_interrupt_handlers(MPI_Comm ranks = MPI_COMM_NULL);
  /// Restores the default actions of SIGINT and SIGTERM and forgets the ranks.
  void remove_interrupt_handlers();

  /// The signal this process received since install_interrupt_handlers(), 0 if none.
  int interrupt_signal();
  /// True once a stop was requested of this process.
  inline bool interrupt_requested() { return interrupt_signal() != 0; }
  /// Throws Interrupted if a stop was requested of this process. Call it
  /// from loops, between steps (never from inside a callback of a C
  /// library); where the ranks step together, call throw_if_any_rank_interrupted().
  void throw_if_interrupted();
  /// The signal any of the ranks received (the largest number), 0 if none:
  /// collective over the ranks given to install_interrupt_handlers(), so
  /// every rank must call it at the same point of its loop; without ranks,
  /// interrupt_signal().
  int agreed_interrupt_signal();
  /// Throws Interrupted on every rank if any rank received a signal
  /// (agreed_interrupt_signal(): collective), after calling the hook of
  /// on_agreed_interrupt() with the signal.
  void throw_if_any_rank_interrupted();
  /// What to do on every rank as soon as the ranks agree to stop, before the
  /// scene writes its last output: the driver writes summary.json there, so
  /// that a run killed while writing (mpirun's SIGKILL, README.md) still
  /// says "interrupted". Empty: nothing. Exceptions of the hook are ignored.
  void on_agreed_interrupt(std::function<void(int signal_number)> hook);

  /// Requests a stop as a signal would (tests, or a scene that wants to
  /// end a run cleanly).
  void request_interrupt(int signal_number);
  /// Clears the flag.
  void clear_interrupt();
} // namespace granular

#endif
