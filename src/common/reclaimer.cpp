#include "mptp/common/reclaimer.h"

namespace mptp {

Reclaimer& Reclaimer::instance() {
  static Reclaimer r;
  return r;
}

Reclaimer::~Reclaimer() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
  // Anything left (the thread never started, or stopped early) goes here.
  while (!jobs_.empty()) {
    jobs_.front() = nullptr;
    jobs_.pop_front();
  }
}

void Reclaimer::push(std::function<void()> job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    jobs_.push_back(std::move(job));
    if (!worker_.joinable()) worker_ = std::thread([this]() { work(); });
  }
  wake_.notify_one();
}

void Reclaimer::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this]() { return stop_ || !jobs_.empty(); });
    if (jobs_.empty()) return;  // stop_ and nothing left
    std::function<void()> job = std::move(jobs_.front());
    jobs_.pop_front();
    ++running_;
    lock.unlock();
    job();
    job = nullptr;  // the garbage's last owner: destroyed here, outside the lock
    lock.lock();
    --running_;
    if (jobs_.empty() && running_ == 0) idle_.notify_all();
  }
}

void Reclaimer::drain() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this]() { return jobs_.empty() && running_ == 0; });
}

std::size_t Reclaimer::pending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return jobs_.size() + running_;
}

}  // namespace mptp
