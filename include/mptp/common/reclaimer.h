/**
 * @file reclaimer.h
 * @brief Frees large data on a background thread, so that a caller who waits
 *        for a result does not also wait for the memory of the work behind it
 *        to be returned (the planner's search states: about 80 ms for 38,000
 *        states after a time-limited corridor search, which would otherwise
 *        land after the time limit).
 *
 * Garbage is destroyed in the order it was handed over, by one thread that
 * starts on first use. drain() waits until everything handed over so far is
 * gone (tests, memory measurements); the process's exit drains too.
 * Destructors that run there must not touch anything the caller may destroy
 * meanwhile: hand over only data that owns what it points to.
 */
#ifndef MPTP_COMMON_RECLAIMER_H
#define MPTP_COMMON_RECLAIMER_H

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>

namespace mptp {

class Reclaimer {
 public:
  /// @brief The process's reclaimer.
  static Reclaimer& instance();
  ~Reclaimer();
  Reclaimer(const Reclaimer&) = delete;
  Reclaimer& operator=(const Reclaimer&) = delete;

  /// @brief Takes `garbage` and destroys it on the background thread.
  template <class T>
  void later(T&& garbage) {
    auto held = std::make_shared<std::decay_t<T>>(std::forward<T>(garbage));
    push([held]() mutable { held.reset(); });
  }
  /// @brief Returns when everything handed over before the call is destroyed.
  void drain();
  /// @brief Items handed over and not yet destroyed.
  std::size_t pending() const;

 private:
  Reclaimer() = default;
  void push(std::function<void()> job);
  void work();
  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<std::function<void()>> jobs_;
  std::size_t running_ = 0;
  bool stop_ = false;
  std::thread worker_;
};

}  // namespace mptp

#endif  // MPTP_COMMON_RECLAIMER_H
