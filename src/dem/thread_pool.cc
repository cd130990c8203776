#include <granular/dem/thread_pool.h>

#include <chrono>

namespace granular::dem
{
  namespace
  {
    /// How long a thread that waits for the next round (a worker) or for the
    /// last chunk of this one (the caller) polls before it sleeps on its
    /// condition variable. A DEM step is a few rounds a fraction of a
    /// millisecond apart, and waking a sleeping thread took ~30 µs per round
    /// on the 2-core VM, 10–15 % of a 2-thread step of 8000 spheres
    /// (docs/bench/liggghts.md). The poll never yields: on a machine busy
    /// with other work a yield hands the core away for a whole time slice
    /// (that made 2 threads 5–9 times slower there); a plain poll wastes at
    /// most its budget before the thread sleeps.
    constexpr std::chrono::microseconds poll_budget{100};

    template <class Ready>
    bool poll(const Ready &ready)
    {
      const auto start = std::chrono::steady_clock::now();
      for (unsigned k = 1;; ++k)
        {
          if (ready())
            return true;
          if (k % 64 == 0 && std::chrono::steady_clock::now() - start > poll_budget)
            return false;
#if defined(__x86_64__) || defined(__i386__)
          __builtin_ia32_pause();
#endif
        }
    }
  } // namespace

  ThreadPool::ThreadPool(unsigned n)
    : n_threads(n == 0 ? 1 : n)
  {
    for (unsigned i = 1; i < n_threads; ++i)
      threads.emplace_back([this, i] { worker(i); });
  }

  ThreadPool::~ThreadPool()
  {
    {
      std::lock_guard<std::mutex> lock(mutex);
      stopping.store(true, std::memory_order_release);
    }
    start_cv.notify_all();
    for (auto &t : threads)
      t.join();
  }

  void ThreadPool::run_chunk(unsigned index)
  {
    const std::size_t begin = task_size * index / n_threads;
    const std::size_t end   = task_size * (index + 1) / n_threads;
    try
      {
        if (begin < end)
          (*task)(begin, end, index);
      }
    catch (...)
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error)
          error = std::current_exception();
      }
  }

  void ThreadPool::worker(unsigned index)
  {
    unsigned long seen = 0;
    for (;;)
      {
        // The round's task and size were written before the generation
        // (release), so seeing the new generation (acquire) sees them.
        const auto started = [&] {
          return stopping.load(std::memory_order_acquire) ||
                 generation.load(std::memory_order_acquire) != seen;
        };
        if (!poll(started))
          {
            std::unique_lock<std::mutex> lock(mutex);
            start_cv.wait(lock, started);
          }
        if (stopping.load(std::memory_order_acquire))
          return;
        seen = generation.load(std::memory_order_acquire);
        run_chunk(index);
        if (pending.fetch_sub(1, std::memory_order_acq_rel) == 1)
          {
            // Under the mutex: a caller that found pending > 0 in its wait
            // predicate is then asleep and gets the notification.
            std::lock_guard<std::mutex> lock(mutex);
            done_cv.notify_one();
          }
      }
  }

  void ThreadPool::parallel_for(std::size_t n, const Body &body)
  {
    if (n_threads == 1)
      {
        if (n > 0)
          body(0, n, 0);
        return;
      }
    {
      std::lock_guard<std::mutex> lock(mutex);
      task      = &body;
      task_size = n;
      error     = nullptr;
      pending.store(n_threads - 1, std::memory_order_relaxed);
      generation.fetch_add(1, std::memory_order_release);
    }
    start_cv.notify_all();
    run_chunk(0);
    const auto done = [&] { return pending.load(std::memory_order_acquire) == 0; };
    if (!poll(done))
      {
        std::unique_lock<std::mutex> lock(mutex);
        done_cv.wait(lock, done);
      }
    std::lock_guard<std::mutex> lock(mutex); // error was written under it
    if (error)
      std::rethrow_exception(error);
  }
} // namespace granular::dem
