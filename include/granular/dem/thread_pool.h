#ifndef granular_dem_thread_pool_h
#define granular_dem_thread_pool_h

/**
 * @file
 * A small persistent pool of std::threads for the DEM loops. parallel_for
 * splits [0, n) into one contiguous chunk per thread and waits for all.
 * Waiting threads poll for a short while (~0.1 ms) before they
 * sleep: the rounds of a DEM step follow each other closely.
 * Results never depend on the number of threads as long as each index
 * writes only its own output (the DEM loops are written that way: per-pair
 * forces first, then per-particle sums in a fixed order).
 */

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace granular::dem
{
  class ThreadPool
  {
  public:
    using Body = std::function<void(std::size_t begin, std::size_t end, unsigned thread)>;

    explicit ThreadPool(unsigned n_threads = 1);
    ~ThreadPool();
    ThreadPool(const ThreadPool &) = delete;
    ThreadPool &operator=(const ThreadPool &) = delete;

    unsigned size() const { return n_threads; }
    /// Runs body on every chunk; the calling thread takes chunk 0. Rethrows
    /// the first exception a chunk threw.
    void parallel_for(std::size_t n, const Body &body);

  private:
    void worker(unsigned index);
    void run_chunk(unsigned index);

    unsigned                 n_threads;
    std::vector<std::thread> threads;
    std::mutex               mutex;
    std::condition_variable  start_cv, done_cv;
    const Body                *task      = nullptr;
    std::size_t                task_size = 0;
    std::atomic<unsigned long> generation{0}; ///< rounds started; a worker polls it
    std::atomic<unsigned>      pending{0};    ///< workers' chunks not yet done; the caller polls it
    std::atomic<bool>          stopping{false};
    std::exception_ptr         error;
  };
} // namespace granular::dem

#endif
