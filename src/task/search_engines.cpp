// The search engines (planner_internal.h): A* and anytime weighted A*, greedy
// best-first search with helpful actions, and the time and memory limits.
#include "planner_internal.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <fstream>
#include <memory>
#include <queue>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace mptp {
namespace task {

namespace planner_internal {

double residentMemoryMb() {
  std::ifstream in("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  if (!(in >> pages_total >> pages_resident)) return 0.0;
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

}  // namespace planner_internal

bool TemporalPlanner::Impl::limitsReached() {
  if (transport_failed_) return true;
  if (opt_.time_limit > 0 && elapsed() >= opt_.time_limit) {
    out_of_time_ = true;
    return true;
  }
  if (opt_.memory_limit_mb > 0) {
    const double mb = residentMemoryMb();
    stats_.peak_memory_mb = std::max(stats_.peak_memory_mb, mb);
    if (mb >= opt_.memory_limit_mb) {
      out_of_memory_ = true;
      return true;
    }
  }
  return false;
}

// A* (weight 1) or weighted A*, with duplicate detection and reopening. In
// anytime mode it goes on after a goal, pruning by the incumbent's cost with
// the admissible heuristic, until the open list is empty.
const Node* TemporalPlanner::Impl::astar(std::deque<std::unique_ptr<Node>>& store, std::unique_ptr<Node> init,
                                         double weight, double bound, bool anytime, PlanResult* best) {
  struct Entry {
    double f, h;
    long id;
    Node* node;
  };
  auto cmp = [](const Entry& a, const Entry& b) {
    if (a.f != b.f) return a.f > b.f;
    if (a.h != b.h) return a.h > b.h;
    return a.id > b.id;  // FIFO among ties: deterministic
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(cmp)> open(cmp);
  // Per state key: the admitted nodes that no other admitted node supersedes
  // (same key, no larger g, no tighter temporal signature).
  std::unordered_map<std::string, std::vector<Node*>> admitted;
  DominanceTable dom;
  long next_id = 0;
  init->h = admissibleH(*init);
  if (!std::isfinite(init->h)) return nullptr;
  (void)dominated(*init, dom);
  init->id = next_id++;
  store.push_back(std::move(init));
  admitted[stateKey(*store.back(), true)].push_back(store.back().get());
  open.push({store.back()->g + weight * store.back()->h, store.back()->h, store.back()->id, store.back().get()});
  const Node* goal = nullptr;
  double incumbent = bound;
  std::vector<std::unique_ptr<Node>> succ;
  std::vector<Node*> ahead;
  std::vector<Entry> held;
  long since_check = 0;
  auto enqueue = [&](std::unique_ptr<Node> c) {
    c->id = next_id++;
    store.push_back(std::move(c));
    Node* cn = store.back().get();
    open.push({cn->g + weight * cn->h, cn->h, cn->id, cn});
  };
  // A fully evaluated successor: duplicate and dominance checks, heuristic,
  // bound pruning, then the open list.
  auto admit = [&](std::unique_ptr<Node> c) {
    c->signature = temporalSignature(*c);
    const std::string key = stateKey(*c, true);
    std::vector<Node*>& same = admitted[key];
    for (const Node* o : same)
      if (o->g <= c->g + 1e-12 && o->signature.noTighterThan(c->signature)) {
        ++stats_.duplicates;
        return;
      }
    if (dominated(*c, dom)) {
      ++stats_.dominated;
      return;
    }
    c->h = admissibleH(*c);
    if (!std::isfinite(c->h) || c->g + c->h >= incumbent - 1e-9) return;
    // The new node supersedes those it is at least as good as.
    for (auto it = same.begin(); it != same.end();) {
      if (c->g <= (*it)->g + 1e-12 && c->signature.noTighterThan((*it)->signature)) {
        (*it)->superseded = true;
        it = same.erase(it);
      } else {
        ++it;
      }
    }
    enqueue(std::move(c));
    same.push_back(store.back().get());
  };
  while (!open.empty()) {
    if (transport_failed_ || out_of_time_) return goal;
    if (++since_check >= 64) {
      since_check = 0;
      if (limitsReached()) return goal;
    }
    const Entry e = open.top();
    open.pop();
    Node* n = e.node;
    if (n->deferred) {
      // Evaluate the attachment now, and queue the real successor.
      if (n->g + n->h >= incumbent - 1e-9) continue;
      // With parallel calls, the next deferred entries of the open list are
      // evaluated in the same batch (popped and pushed back: the order is a
      // strict total order, so the search goes on exactly as before). Motion
      // queries vary in cost by two orders of magnitude, so a batch holds
      // several per thread for the pool to balance (kBatchPerThread); nearly
      // all are popped later (the statistics count those made ahead).
      ahead.clear();
      if (parallel_calls_ > 1 && n->deferred->answer == nullptr) {
        constexpr int kBatchPerThread = 8, kLookPerThread = 64;
        const size_t batch = static_cast<size_t>(kBatchPerThread * parallel_calls_);
        const size_t look = static_cast<size_t>(kLookPerThread * parallel_calls_);
        held.clear();
        while (!open.empty() && held.size() < look && ahead.size() + 1 < batch) {
          held.push_back(open.top());
          open.pop();
          Node* m = held.back().node;
          if (m->deferred != nullptr && m->deferred->answer == nullptr && m->g + m->h < incumbent - 1e-9)
            ahead.push_back(m);
        }
        for (const Entry& x : held) open.push(x);
      }
      if (std::unique_ptr<Node> c = evaluateDeferred(*n, ahead)) admit(std::move(c));
      continue;
    }
    if (n->superseded) continue;                                     // stale
    if (n->g + n->h >= incumbent - 1e-9) continue;                   // cannot improve
    if (isGoal(*n)) {
      goal = n;
      incumbent = n->g;
      if (stats_.first_plan_seconds < 0) stats_.first_plan_seconds = elapsed();
      if (best != nullptr) {
        *best = makePlan(*n, PlanStatus::kBestFound);
        best->improvements.push_back({elapsed(), best->cost});
        if (opt_.on_plan) {
          PlanResult copy = *best;
          report(&copy);
          opt_.on_plan(copy);
        }
      }
      if (!anytime && weight <= 1.0) return goal;
      continue;
    }
    ++stats_.expanded;
    successors(*n, &succ, opt_.defer_attachment_calls);
    for (auto& c : succ) {
      if (c->deferred) {
        // Queued on its lower bound; evaluated (and admitted) when popped.
        if (c->g + c->h >= incumbent - 1e-9) continue;
        enqueue(std::move(c));
        continue;
      }
      admit(std::move(c));
    }
  }
  return goal;
}

// Greedy best-first search on h^FF with helpful actions (dual queue), for the
// anytime mode's fast first plan.
const Node* TemporalPlanner::Impl::gbfs(std::deque<std::unique_ptr<Node>>& store, std::unique_ptr<Node> init) {
  struct Entry {
    double h;
    long id;
    Node* node;
  };
  auto cmp = [](const Entry& a, const Entry& b) { return a.h != b.h ? a.h > b.h : a.id > b.id; };
  std::priority_queue<Entry, std::vector<Entry>, decltype(cmp)> open(cmp), preferred(cmp);
  std::unordered_set<std::string> seen;
  long next_id = 0;
  std::vector<int> helpful, helpful_running;
  init->h = ffH(*init, &helpful, &helpful_running);
  if (!std::isfinite(init->h)) return nullptr;
  seen.insert(stateKey(*init, true));
  init->id = next_id++;
  store.push_back(std::move(init));
  open.push({store.back()->h, store.back()->id, store.back().get()});
  std::vector<std::unique_ptr<Node>> succ;
  long since_check = 0;
  int turn = 0;
  double best_h = store.back()->h;
  long since_progress = 0;
  while (!open.empty() || !preferred.empty()) {
    if (opt_.greedy_stall_expansions > 0 && since_progress >= opt_.greedy_stall_expansions) {
      stats_.greedy_stalled_after = stats_.expanded;
      return nullptr;
    }
    if (transport_failed_ || out_of_time_) return nullptr;
    if (++since_check >= 64) {
      since_check = 0;
      if (limitsReached()) return nullptr;
    }
    auto& q = (!preferred.empty() && (turn++ % 3 != 2 || open.empty())) ? preferred : open;
    const Entry e = q.top();
    q.pop();
    Node* n = e.node;
    if (isGoal(*n)) {
      if (stats_.first_plan_seconds < 0) stats_.first_plan_seconds = elapsed();
      return n;
    }
    ++stats_.expanded;
    if (n->h < best_h - 1e-9) {
      best_h = n->h;
      since_progress = 0;
    } else {
      ++since_progress;
    }
    helpful.clear();
    helpful_running.clear();
    (void)ffH(*n, &helpful, &helpful_running);
    std::set<int> help_actions(helpful.begin(), helpful.end());
    std::set<int> help_ends;
    for (int k : helpful_running) help_ends.insert(n->running[static_cast<size_t>(k)].action);
    successors(*n, &succ);
    for (auto& c : succ) {
      std::string key = stateKey(*c, true);
      temporalSignature(*c).appendTo(&key);
      if (!seen.insert(std::move(key)).second) {
        ++stats_.duplicates;
        continue;
      }
      c->h = ffH(*c, nullptr, nullptr);
      if (!std::isfinite(c->h)) continue;
      const int act = c->last->action;
      const bool is_helpful = c->last->kind == SnapKind::kEnd ? help_ends.count(act) > 0 : help_actions.count(act) > 0;
      c->id = next_id++;
      store.push_back(std::move(c));
      Node* cn = store.back().get();
      (is_helpful ? preferred : open).push({cn->h, cn->id, cn});
      if (is_helpful) open.push({cn->h, cn->id, cn});
    }
  }
  return nullptr;
}

}  // namespace task
}  // namespace mptp
