/**
 * @file thread_pool.h
 * @brief A fixed set of worker threads that run the iterations of a loop in
 *        parallel (the planner's attachment calls of one expansion). The
 *        calling thread works too, so a pool of N threads has N - 1 workers.
 *        Results go to the caller's indexed slots, so their order never
 *        depends on the scheduling.
 */
#ifndef MPTP_COMMON_THREAD_POOL_H
#define MPTP_COMMON_THREAD_POOL_H

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace mptp {

class ThreadPool {
 public:
  /// @brief `threads` >= 1 threads in all, the caller's included (0: the
  ///        number of cores).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// @brief Calls task(i) once for every i in [0, n), on up to size() threads,
  ///        and returns when all calls have returned. task must not throw;
  ///        run() must not be called from inside a task.
  void run(std::size_t n, const std::function<void(std::size_t)>& task);
  /// @brief Threads in all, the caller's included.
  int size() const { return static_cast<int>(workers_.size()) + 1; }
  /// @brief The number of cores (std::thread::hardware_concurrency, at least 1).
  static int cores();

 private:
  void work();
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t next_ = 0, count_ = 0, finished_ = 0;
  long generation_ = 0;
  bool stop_ = false;
};

}  // namespace mptp

#endif  // MPTP_COMMON_THREAD_POOL_H
