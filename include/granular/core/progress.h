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
#include <deque>
#include <string>
#include <utility>

namespace granular
{
  /**
   * The rate of a run over its recent past: (wall time, work done) samples
   * of the last `span` seconds (at least `fraction` of the time since the
   * first sample). The run's average would mislead twice: a resumed run
   * starts with work already done, and a CFL-bound run (an overturning
   * interface, a chute speeding up) slows down as it goes, so the early
   * steps say little about the late ones.
   */
  class RecentRate
  {
  public:
    explicit RecentRate(double span_seconds = 30.0, double fraction = 0.25);
    void add(double wall_seconds, double done);
    std::size_t size() const { return samples.size(); } ///< samples kept
    /// Seconds to reach `total` at the window's rate; negative if unknown
    /// (fewer than two samples, or no progress over the window).
    double eta_seconds(double total) const;

  private:
    double                                  span, fraction;
    double                                  first_wall = 0;
    std::deque<std::pair<double, double>>   samples; ///< (wall, done), oldest first
  };

  class Progress
  {
  public:
    /// `total_work` in the same unit as later update() calls (steps, simulated seconds...).
    Progress(std::string label, double total_work, bool enabled = true, double interval = 2.0);
    ~Progress();

    /// Report that `done` of `total_work` is finished; `detail` is appended
    /// (e.g. "t = 0.12 s, dt = 1e-4 s"). Throws Interrupted (interrupt.h) if
    /// SIGINT or SIGTERM arrived at any rank, on every rank, enabled or not:
    /// the time loops of all scenes call this, so all of them stop cleanly,
    /// at the same step. Collective (throw_if_any_rank_interrupted): every
    /// rank calls it at the same points of its loop.
    void update(double done, const std::string &detail = "");
    /// Final line with the total wall time.
    void finish(const std::string &detail = "");

    /// Estimated seconds left at the recent rate (RecentRate; negative if unknown).
    double eta_seconds(double done) const;

  private:
    std::string                           label;
    double                                total;
    bool                                  enabled;
    double                                interval;
    bool                                  terminal;
    bool                                  finished = false;
    std::chrono::steady_clock::time_point start, last_print;
    RecentRate                            rate;
  };

  /// "1h02m", "3m05s", "12.3s"; "?" if negative or not finite,
  /// ">999999h" beyond a million hours.
  std::string format_duration(double seconds);
} // namespace granular

#endif
