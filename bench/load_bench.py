#!/usr/bin/env python3
"""Load on one plan service (issue 16 item 5): 1,000 requests in a row to
/task_planner/plan. 900 are good: they cycle over 9 goal sets. 100 are
malformed: 10 of each of 10 classes of bad input. Every 10th request is a
bad one.

- A good answer is correct when its status is 0 and its plan is the plan of
  the first answer for the same goal set: the same actions, arguments, start
  times and total cost.
- A bad answer is correct when it has its class's status and message.

The script prints the task planner's resident memory after request 100 and
after request 1000, from /proc/<pid>/status (VmRSS), and the counts. It exits
1 if any answer was wrong or the RSS grew by more than 20 MB.

Run by bench/load_bench.sh, which starts the graph.
"""
import math
import sys
import time

import rospy
from mptp.srv import PlanTask, PlanTaskRequest

GOAL_SETS = [["c1"], ["c2"], ["c3"], ["c4"], ["c6"], ["c9"], ["c2", "c3"], ["c4", "c6"], ["c3", "c9"]]


def belief(x, y, var, qw=1.0):
    r = PlanTaskRequest()
    r.goal_regions = ["c2"]
    r.use_start_belief = True
    r.start_belief.pose.position.x = x
    r.start_belief.pose.position.y = y
    r.start_belief.pose.orientation.w = qw
    cov = [0.0] * 36
    cov[0] = cov[7] = var
    cov[35] = 0.005
    r.start_belief.covariance = cov
    return r


def bad_classes():
    out = []
    r = belief(2.0, 12.5, 0.02)
    cov = list(r.start_belief.covariance)
    cov[0] = float("nan")
    r.start_belief.covariance = cov
    out.append(("covariance non-finite", r, 3, "non-finite"))
    out.append(("covariance not PSD", belief(2.0, 12.5, -0.02), 3, "not positive semi-definite"))
    out.append(("quaternion zero", belief(2.0, 12.5, 0.02, 0.0), 3, "is not a rotation"))
    out.append(("belief off the map", belief(80.0, 12.5, 0.02), 3, "lies outside the map"))
    out.append(("belief in an obstacle", belief(18.0, 12.5, 1e-6), 3, "no free pose lies within 3 sigma"))
    r = PlanTaskRequest(goal_regions=["c2"], cost_mode="fastest")
    out.append(("unknown cost mode", r, 3, "'fastest'"))
    r = PlanTaskRequest(goal_regions=["c2"], roadmap_edits=["blocked:1,2"])
    out.append(("malformed edit", r, 3, "roadmap_edits"))
    r = PlanTaskRequest(goal_regions=["c2"], roadmap_edits=["blocked:500,2,0.3"])
    out.append(("absurd edit", r, 3, "does not fit world"))
    out.append(("empty goal", PlanTaskRequest(), 3, "no problem"))
    r = PlanTaskRequest(problem_text="(define (problem o) (:domain corridor) (:objects r - robot) (:init) (:goal (and)))")
    out.append(("domain/problem mismatch", r, 3, "expected domain 'office'"))
    return out


def rss_mb(pid):
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


def signature(res):
    return ([(s.action, tuple(s.arguments), round(s.start, 6)) for s in res.plan.steps], res.plan.total_cost)


def main():
    pid = int(sys.argv[1])
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
    motion_pid = int(sys.argv[3]) if len(sys.argv) > 3 else 0
    rospy.init_node("load_bench", anonymous=True)
    rospy.wait_for_service("/task_planner/plan", timeout=120)
    plan = rospy.ServiceProxy("/task_planner/plan", PlanTask, persistent=True)
    bad = bad_classes()
    first = {}
    wrong = []
    good = bad_count = 0
    rss = {}
    t0 = time.time()
    for i in range(n):
        if i % 10 == 9:
            what, req, status, says = bad[(i // 10) % len(bad)]
            res = plan(req)
            bad_count += 1
            if res.status != status or says not in res.message or res.plan.steps:
                wrong.append("request %d (%s): status %d: %s" % (i + 1, what, res.status, res.message))
        else:
            goals = GOAL_SETS[good % len(GOAL_SETS)]
            res = plan(PlanTaskRequest(goal_regions=goals))
            good += 1
            key = tuple(goals)
            if res.status != 0 or not res.plan.steps:
                wrong.append("request %d (%s): status %d: %s" % (i + 1, key, res.status, res.message))
            elif key not in first:
                first[key] = signature(res)
            elif signature(res) != first[key]:
                wrong.append("request %d (%s): another plan than the first answer" % (i + 1, key))
        if i + 1 in (100, n):
            rss[i + 1] = rss_mb(pid)
            if motion_pid:
                rss["motion", i + 1] = rss_mb(motion_pid)
    dt = time.time() - t0
    print("load_bench: %d requests (%d good over %d goal sets, %d malformed over %d classes) in %.1f s"
          % (n, good, len(GOAL_SETS), bad_count, len(bad), dt))
    print("load_bench: task_planner RSS %.1f MB after 100 requests, %.1f MB after %d (growth %.1f MB, bound 20 MB)"
          % (rss[100], rss[n], n, rss[n] - rss[100]))
    if motion_pid:
        print("load_bench: belief_prm RSS %.1f MB after 100 requests, %.1f MB after %d (growth %.1f MB; its memo "
              "caches are bounded, not asserted here)"
              % (rss["motion", 100], rss["motion", n], n, rss["motion", n] - rss["motion", 100]))
    print("load_bench: %d wrong answers" % len(wrong))
    for w in wrong[:20]:
        print("  " + w)
    ok = not wrong and rss[n] - rss[100] <= 20.0
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
