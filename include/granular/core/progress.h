#ifndef granular_core_progress_h
#define granular_core_progress_h

/**
 * @file
 * Progress lines for long runs on stderr: step, simulated time, time step,
 * percentage and ETA. Throttled (at most one line per `interval` seconds),
 * rewritten in place on a terminal, plain lines otherwise (logs, CI).
 * Prints only where constructed with `enabled` true (rank 0).
 */

#include <chrono>
#include <string>

namespace granular
{
  class Progress
  {
  public:
    /// `total_work` in the same unit as later update() calls (steps, simulated seconds...).
    Progress(std::string label, double total_work, bool enabled = true, double interval = 2.0);
    ~Progress();

    /// Report that `done` of `total_work` is finished; `detail` is appended
    /// (e.g. "t = 0.12 s, dt = 1e-4 s"). Throws Interrupted (interrupt.h) if
    /// SIGINT or SIGTERM arrived, on every rank, enabled or not: the time
    /// loops of all scenes call this, so all of them stop cleanly.
    void update(double done, const std::string &detail = "");
    /// Final line with the total wall time.
    void finish(const std::string &detail = "");

    /// Estimated seconds left from the average rate so far (negative if unknown).
    double eta_seconds(double done) const;

  private:
    std::string                           label;
    double                                total;
    bool                                  enabled;
    double                                interval;
    bool                                  terminal;
    bool                                  finished = false;
    std::chrono::steady_clock::time_point start, last_print;
  };

  /// "1h02m", "3m05s", "12.3s"; "?" if negative or not finite,
  /// ">999999h" beyond a million hours.
  std::string format_duration(double seconds);
} // namespace granular

#endif
