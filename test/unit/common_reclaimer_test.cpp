// Reclaimer: garbage handed over is destroyed on another thread, in order,
// and drain() waits for it.
#include "mptp/common/reclaimer.h"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace {

/// Records the thread and order of its destruction.
struct Tracer {
  static std::mutex mutex;
  static std::vector<int> order;
  static std::thread::id last_thread;
  int id;
  explicit Tracer(int i) : id(i) {}
  Tracer(Tracer&& o) noexcept : id(o.id) { o.id = -1; }
  ~Tracer() {
    if (id < 0) return;  // moved from
    std::lock_guard<std::mutex> lock(mutex);
    order.push_back(id);
    last_thread = std::this_thread::get_id();
  }
};
std::mutex Tracer::mutex;
std::vector<int> Tracer::order;
std::thread::id Tracer::last_thread;

TEST(Reclaimer, DestroysWhatItIsGivenOnAnotherThreadInOrder) {
  Tracer::order.clear();
  for (int i = 0; i < 50; ++i) {
    std::vector<Tracer> garbage;
    garbage.emplace_back(i);
    mptp::Reclaimer::instance().later(std::move(garbage));
  }
  mptp::Reclaimer::instance().drain();
  EXPECT_EQ(mptp::Reclaimer::instance().pending(), 0u);
  std::lock_guard<std::mutex> lock(Tracer::mutex);
  ASSERT_EQ(Tracer::order.size(), 50u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(Tracer::order[static_cast<size_t>(i)], i);
  EXPECT_NE(Tracer::last_thread, std::this_thread::get_id());
}

TEST(Reclaimer, TakesMoveOnlyContainersAndFreesThem) {
  auto alive = std::make_shared<int>(7);
  std::weak_ptr<int> watch = alive;
  std::vector<std::unique_ptr<std::shared_ptr<int>>> garbage;
  garbage.push_back(std::make_unique<std::shared_ptr<int>>(std::move(alive)));
  mptp::Reclaimer::instance().later(std::move(garbage));
  mptp::Reclaimer::instance().drain();
  EXPECT_TRUE(watch.expired());
}

}  // namespace
