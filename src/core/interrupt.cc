#include <granular/core/interrupt.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <string>

namespace granular
{
  namespace
  {
    std::atomic<int> received{0};
    static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");
    MPI_Comm                 ranks = MPI_COMM_NULL;
    std::function<void(int)> agreed_hook;
    /// Set before the handlers are: a rank of mpirun (Open MPI, or a PMI
    /// process manager) ignores a second signal.
    volatile std::sig_atomic_t under_mpirun = 0;

    // Async-signal-safe: an atomic exchange, and on a second signal the
    // default action (sigaction and raise). The first signal's number is kept.
    extern "C" void on_signal(int signal_number)
    {
      int none = 0;
      if (received.compare_exchange_strong(none, signal_number) || under_mpirun)
        return;
      struct sigaction dfl = {};
      dfl.sa_handler       = SIG_DFL;
      sigaction(signal_number, &dfl, nullptr);
      raise(signal_number);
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

  void install_interrupt_handlers(MPI_Comm comm)
  {
    clear_interrupt();
    ranks        = comm;
    under_mpirun = std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_RANK");
    set_action(on_signal);
  }

  void remove_interrupt_handlers()
  {
    set_action(SIG_DFL);
    ranks = MPI_COMM_NULL;
    agreed_hook = nullptr;
  }

  int interrupt_signal() { return received.load(std::memory_order_relaxed); }

  void throw_if_interrupted()
  {
    if (const int s = interrupt_signal(); s != 0)
      throw Interrupted(s);
  }

  int agreed_interrupt_signal()
  {
    int signal_number = interrupt_signal();
    int size          = 1;
    if (ranks != MPI_COMM_NULL)
      MPI_Comm_size(ranks, &size);
    if (size > 1)
      MPI_Allreduce(MPI_IN_PLACE, &signal_number, 1, MPI_INT, MPI_MAX, ranks);
    return signal_number;
  }

  void throw_if_any_rank_interrupted()
  {
    const int s = agreed_interrupt_signal();
    if (s == 0)
      return;
    if (agreed_hook)
      try
        {
          agreed_hook(s);
        }
      catch (...)
        {
          // The scene's own output and the final summary come next; a
          // failure to write this early one must not hide them.
        }
    throw Interrupted(s);
  }

  void on_agreed_interrupt(std::function<void(int)> hook) { agreed_hook = std::move(hook); }

  void request_interrupt(int signal_number) { received.store(signal_number); }

  void clear_interrupt() { received.store(0); }
} // namespace granular
