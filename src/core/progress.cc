#include <granular/core/interrupt.h>
#include <granular/core/progress.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace granular
{
  std::string format_duration(double s)
  {
    char buf[32];
    if (!(s >= 0) || !std::isfinite(s))
      return "?";
    if (s >= 1e6 * 3600) // a step count that absurd would overflow the integers below
      return ">999999h";
    const long long whole = static_cast<long long>(s);
    if (s < 60)
      std::snprintf(buf, sizeof buf, "%.1fs", s);
    else if (s < 3600)
      std::snprintf(buf, sizeof buf, "%lldm%02llds", whole / 60, whole % 60);
    else
      std::snprintf(buf, sizeof buf, "%lldh%02lldm", whole / 3600, (whole % 3600) / 60);
    return buf;
  }

  RecentRate::RecentRate(double span_seconds, double fraction_)
    : span(span_seconds), fraction(fraction_)
  {}

  void RecentRate::add(double wall, double done)
  {
    if (samples.empty())
      first_wall = wall;
    const double window = std::max(span, fraction * (wall - first_wall));
    // At most ~100 samples per window: a loop that reports every step of a
    // long run would otherwise keep millions. A sample closer than that to
    // the one before the newest replaces the newest.
    if (samples.size() >= 2 && wall - samples[samples.size() - 2].first < 0.01 * window)
      samples.back() = {wall, done};
    else
      samples.emplace_back(wall, done);
    // Keep the samples of the window, and always two to measure a rate.
    while (samples.size() > 2 && wall - samples[1].first >= window)
      samples.pop_front();
  }

  double RecentRate::eta_seconds(double total) const
  {
    if (samples.size() < 2)
      return -1;
    const auto  &[w0, d0] = samples.front();
    const auto  &[w1, d1] = samples.back();
    if (!(d1 > d0) || !(w1 > w0))
      return -1;
    return std::max(0.0, total - d1) * (w1 - w0) / (d1 - d0);
  }

  Progress::Progress(std::string label_, double total_work, bool enabled_, double interval_)
    : label(std::move(label_)), total(total_work), enabled(enabled_), interval(interval_),
      terminal(::isatty(STDERR_FILENO)), start(std::chrono::steady_clock::now()), last_print(start)
  {}

  Progress::~Progress()
  {
    if (enabled && terminal && !finished)
      std::cerr << '\n';
  }

  double Progress::eta_seconds(double done) const
  {
    if (done <= 0 || total <= 0)
      return -1;
    return rate.eta_seconds(total);
  }

  void Progress::update(double done, const std::string &detail)
  {
    // Every rank polls, printing or not, and the ranks agree: a stop
    // request to any of them ends the loop here on all of them.
    throw_if_any_rank_interrupted();
    if (!enabled)
      return;
    const auto now = std::chrono::steady_clock::now();
    rate.add(std::chrono::duration<double>(now - start).count(), done);
    if (std::chrono::duration<double>(now - last_print).count() < interval)
      return;
    last_print = now;
    char pct[16];
    std::snprintf(pct, sizeof pct, "%5.1f%%", total > 0 ? 100.0 * done / total : 0.0);
    const std::string line = label + " " + pct + (detail.empty() ? "" : ", " + detail) +
                             ", ETA " + format_duration(eta_seconds(done));
    if (terminal)
      std::cerr << '\r' << line << "\033[K" << std::flush;
    else
      std::cerr << line << '\n';
  }

  void Progress::finish(const std::string &detail)
  {
    if (!enabled || finished)
      return;
    finished = true;
    const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string line =
      label + " done in " + format_duration(elapsed) + (detail.empty() ? "" : ", " + detail);
    if (terminal)
      std::cerr << '\r' << line << "\033[K\n";
    else
      std::cerr << line << '\n';
  }
} // namespace granular
