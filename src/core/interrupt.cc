#include <granular/core/interrupt.h>

#include <atomic>
#include <csignal>
#include <string>

namespace granular
{
  namespace
  {
    std::atomic<int> received{0};
    static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

    // Async-signal-safe: an atomic store, and on the second signal the
    // default action (sigaction and raise are async-signal-safe).
    extern "C" void on_signal(int signal_number)
    {
      if (received.exchange(signal_number) != 0)
        {
          struct sigaction dfl = {};
          dfl.sa_handler       = SIG_DFL;
          sigaction(signal_number, &dfl, nullptr);
          raise(signal_number);
        }
    }

    void set_action(void (*handler)(int))
    {
      struct sigaction action = {};
      action.sa_handler       = handler;
      sigemptyset(&action.sa_mask);
      action.sa_flags = SA_RESTART; // a blocking read or write is resumed, not failed
      for (int s : {SIGINT, SIGTERM})
        sigaction(s, &action, nullptr);
    }
  } // namespace

  const char *Interrupted::signal_name() const
  {
    if (signal == SIGINT)
      return "SIGINT";
    if (signal == SIGTERM)
      return "SIGTERM";
    static thread_local std::string other;
    other = "signal " + std::to_string(signal);
    return other.c_str();
  }

  void install_interrupt_handlers()
  {
    clear_interrupt();
    set_action(on_signal);
  }

  void remove_interrupt_handlers() { set_action(SIG_DFL); }

  int interrupt_signal() { return received.load(std::memory_order_relaxed); }

  void throw_if_interrupted()
  {
    if (const int s = interrupt_signal(); s != 0)
      throw Interrupted(s);
  }

  void request_interrupt(int signal_number) { received.store(signal_number); }

  void clear_interrupt() { received.store(0); }
} // namespace granular
