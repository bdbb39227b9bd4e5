#include "mptp/common/thread_pool.h"

#include <algorithm>

namespace mptp {

int ThreadPool::cores() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

ThreadPool::ThreadPool(int threads) {
  const int n = threads <= 0 ? cores() : threads;
  for (int i = 1; i < n; ++i) workers_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::run(std::size_t n, const std::function<void(std::size_t)>& task) {
  if (n == 0) return;
  if (workers_.empty() || n == 1) {
    for (std::size_t i = 0; i < n; ++i) task(i);
    return;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  task_ = &task;
  next_ = 0;
  count_ = n;
  finished_ = 0;
  ++generation_;
  wake_.notify_all();
  // The caller takes iterations too.
  while (next_ < count_) {
    const std::size_t i = next_++;
    lock.unlock();
    task(i);
    lock.lock();
    ++finished_;
  }
  done_.wait(lock, [this] { return finished_ == count_; });
  task_ = nullptr;
}

void ThreadPool::work() {
  long seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || (generation_ != seen && task_ != nullptr && next_ < count_); });
    if (stop_) return;
    seen = generation_;
    while (task_ != nullptr && next_ < count_) {
      const std::size_t i = next_++;
      const std::function<void(std::size_t)>* task = task_;
      lock.unlock();
      (*task)(i);
      lock.lock();
      if (++finished_ == count_) done_.notify_all();
    }
  }
}

}  // namespace mptp
