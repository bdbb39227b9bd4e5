#include "mptp/task/transit_pruning.h"

#include <algorithm>
#include <map>
#include <set>

namespace mptp {
namespace task {

namespace {

using pddl::GroundAction;
using pddl::GroundTask;
using pddl::NumericCondition;
using pddl::NumericEffect;
using pddl::NumericExpr;
using FactSet = std::set<int>;

FactSet toSet(const std::vector<int>& v) { return FactSet(v.begin(), v.end()); }

bool sameExpr(const NumericExpr& a, const NumericExpr& b) {
  if (a.nodes.size() != b.nodes.size()) return false;
  for (size_t i = 0; i < a.nodes.size(); ++i) {
    const auto &x = a.nodes[i], &y = b.nodes[i];
    if (x.op != y.op || x.value != y.value || x.var != y.var || x.lhs != y.lhs || x.rhs != y.rhs) return false;
  }
  return true;
}

bool sameNumericConditions(const std::vector<NumericCondition>& a, const std::vector<NumericCondition>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].comparison != b[i].comparison || !sameExpr(a[i].lhs, b[i].lhs) || !sameExpr(a[i].rhs, b[i].rhs))
      return false;
  return true;
}

/// The numeric effects of `a` on variables that matter, in order.
std::vector<const NumericEffect*> relevantEffects(const GroundAction& a, const std::vector<char>& ignorable) {
  std::vector<const NumericEffect*> out;
  for (const auto* e : {&a.start_effects, &a.end_effects})
    for (const auto& ne : e->numeric)
      if (!ignorable[static_cast<size_t>(ne.var)]) out.push_back(&ne);
  return out;
}

bool sameRelevantEffects(const GroundAction& a, const GroundAction& b, const std::vector<char>& ignorable) {
  const auto x = relevantEffects(a, ignorable), y = relevantEffects(b, ignorable);
  if (x.size() != y.size()) return false;
  for (size_t i = 0; i < x.size(); ++i)
    if (x[i]->var != y[i]->var || x[i]->op != y[i]->op || !sameExpr(x[i]->value, y[i]->value)) return false;
  return true;
}

}  // namespace

std::vector<int> transitMoves(const GroundTask& task, const std::vector<char>& ignorable) {
  for (const auto& n : task.metric.expression.nodes)
    if (n.op == NumericExpr::Op::kTotalTime) return {};
  const size_t nf = task.facts.size();
  std::vector<char> bad(nf, 0);
  std::vector<std::vector<int>> consumers(nf), achievers(nf);
  for (int f : task.goal.positive) bad[static_cast<size_t>(f)] = 1;
  for (int f : task.goal.negative) bad[static_cast<size_t>(f)] = 1;
  for (size_t ai = 0; ai < task.actions.size(); ++ai) {
    const GroundAction& a = task.actions[ai];
    for (const auto* c : {&a.at_start, &a.over_all, &a.at_end})
      for (int f : c->negative) bad[static_cast<size_t>(f)] = 1;
    for (const auto* c : {&a.over_all, &a.at_end})
      for (int f : c->positive) bad[static_cast<size_t>(f)] = 1;
    const FactSet start_del = toSet(a.start_effects.del);
    for (int f : a.at_start.positive) {
      consumers[static_cast<size_t>(f)].push_back(static_cast<int>(ai));
      if (!start_del.count(f)) bad[static_cast<size_t>(f)] = 1;  // needed without leaving it
    }
    for (int f : a.start_effects.add) bad[static_cast<size_t>(f)] = 1;
    for (int f : a.end_effects.del) bad[static_cast<size_t>(f)] = 1;
    for (int f : a.end_effects.add) achievers[static_cast<size_t>(f)].push_back(static_cast<int>(ai));
  }
  // Index actions by (schema, at-start positive facts) for the bypass lookup.
  std::map<std::pair<int, FactSet>, std::vector<int>> by_pre;
  for (size_t ai = 0; ai < task.actions.size(); ++ai)
    by_pre[{task.actions[ai].schema, toSet(task.actions[ai].at_start.positive)}].push_back(static_cast<int>(ai));

  std::vector<int> out;
  for (size_t f = 0; f < nf; ++f) {
    if (bad[f] || achievers[f].empty()) continue;
    for (int ai : achievers[f]) {
      const GroundAction& a = task.actions[static_cast<size_t>(ai)];
      // A must be a pure move: delete its origin at start, add only f at end.
      const FactSet pre = toSet(a.at_start.positive);
      const FactSet origin = toSet(a.start_effects.del);
      bool simple = !origin.empty() && a.start_effects.add.empty() && a.end_effects.del.empty() &&
                    a.end_effects.add.size() == 1 && relevantEffects(a, ignorable).empty() &&
                    a.over_all.positive.empty() && a.at_end.positive.empty();
      for (int o : origin) simple = simple && pre.count(o) > 0;
      if (!simple) continue;
      bool all_bypassed = true;
      for (int bi : consumers[f]) {
        if (bi == ai) continue;
        const GroundAction& b = task.actions[static_cast<size_t>(bi)];
        const FactSet b_add = toSet(b.start_effects.add), b_end_add = toSet(b.end_effects.add);
        FactSet b_del = toSet(b.start_effects.del);
        b_del.erase(static_cast<int>(f));
        // A cycle back to the origin: A;B changes no fact.
        if (b_add.empty() && b_end_add == origin && b_del.empty() && b.end_effects.del.empty() &&
            relevantEffects(b, ignorable).empty())
          continue;
        FactSet want_pre = toSet(b.at_start.positive);
        want_pre.erase(static_cast<int>(f));
        want_pre.insert(origin.begin(), origin.end());
        FactSet want_del = b_del;
        want_del.insert(origin.begin(), origin.end());
        bool found = false;
        auto it = by_pre.find({b.schema, want_pre});
        if (it != by_pre.end()) {
          for (int ci : it->second) {
            const GroundAction& c = task.actions[static_cast<size_t>(ci)];
            if (ci == ai || ci == bi) continue;
            if (toSet(c.start_effects.del) != want_del || toSet(c.start_effects.add) != b_add ||
                toSet(c.end_effects.add) != b_end_add || toSet(c.end_effects.del) != toSet(b.end_effects.del))
              continue;
            bool neg_ok = true;
            const FactSet b_neg = toSet(b.at_start.negative);
            for (int x : c.at_start.negative) neg_ok = neg_ok && b_neg.count(x) && !origin.count(x);
            if (!neg_ok) continue;
            if (!sameNumericConditions(c.at_start.numeric, b.at_start.numeric)) continue;
            if (toSet(c.over_all.positive) != toSet(b.over_all.positive) ||
                toSet(c.at_end.positive) != toSet(b.at_end.positive) || !c.over_all.negative.empty() ||
                !c.at_end.negative.empty() || !c.over_all.numeric.empty() ||
                !c.at_end.numeric.empty())
              continue;
            if (!sameRelevantEffects(c, b, ignorable)) continue;
            found = true;
            break;
          }
        }
        if (!found) {
          all_bypassed = false;
          break;
        }
      }
      if (all_bypassed) out.push_back(ai);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace task
}  // namespace mptp
