"""Reads the CSVs that bench/run_paper.sh writes and summarises each experiment
(used by bench/plot_paper.py and scripts/results_page.py, so that the plots,
the summaries and the results page come from the same numbers)."""
import csv
import glob
import math
import os
import statistics


def read_csv(path):
    """Rows of a bench CSV as dicts, and its '# ...' comment lines."""
    rows, comments = [], []
    with open(path, newline="") as f:
        lines = []
        for line in f:
            if line.startswith("#"):
                comments.append(line[1:].strip())
            else:
                lines.append(line)
    for r in csv.DictReader(lines):
        rows.append(r)
    return rows, comments


def num(x):
    try:
        v = float(x)
    except (TypeError, ValueError):
        return math.nan
    return v


def finite(values):
    return [v for v in values if isinstance(v, float) and math.isfinite(v)]


def median(values):
    v = finite(values)
    return statistics.median(v) if v else math.nan


def quantile(values, q):
    v = sorted(finite(values))
    if not v:
        return math.nan
    pos = q * (len(v) - 1)
    lo = int(math.floor(pos))
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (v[hi] - v[lo]) * (pos - lo)


def mean(values):
    v = finite(values)
    return sum(v) / len(v) if v else math.nan


def machine_of(comments):
    for c in comments:
        if "machine:" in c:
            return c.split("machine:", 1)[1].split(";")[0].strip()
    return "unknown"


def path(results, name):
    p = os.path.join(results, name)
    return p if os.path.exists(p) else None


def table1(results):
    p = path(results, "table1.csv")
    if not p:
        return None
    rows, comments = read_csv(p)
    cells = {}
    for r in rows:
        key = (r["feasibility"], r["mode"], r["d"], r["c"])
        cells.setdefault(key, []).append(r)
    out = {}
    for key, rs in cells.items():
        total = [num(r["total_s"]) for r in rs]
        cost = [num(r["cost"]) for r in rs if r["plan"] == "1"]
        out[key] = {
            "n": len(rs),
            "no_plan": sum(1 for r in rs if r["plan"] != "1"),
            "timeouts": sum(1 for r in rs if r["timeout"] == "1"),
            "time": median(total), "time_q1": quantile(total, 0.25), "time_q3": quantile(total, 0.75),
            "cost": median(cost), "cost_q1": quantile(cost, 0.25), "cost_q3": quantile(cost, 0.75),
            "nodes": median([num(r["nodes"]) for r in rs]), "edges": median([num(r["edges"]) for r in rs]),
            "search": rs[0].get("belief_search", "-"),
            # Older CSVs have no max_goal_trace: NaN.
            "max_goal_trace": max(finite([num(r.get("max_goal_trace")) for r in rs]), default=math.nan),
        }
    return {"cells": out, "machine": machine_of(comments), "rows": rows}


def validation(results):
    p = path(results, "validation.csv")
    if not p:
        return None
    rows, comments = read_csv(p)
    ok = [r for r in rows if math.isfinite(num(r["ratio"]))]
    same = sum(1 for r in ok if abs(num(r["euclid_length_m"]) - num(r["sigma_length_m"])) < 1e-6)
    return {
        "n": len(rows), "with_both": len(ok), "same_route": same,
        "ratio": median([num(r["ratio"]) for r in ok]),
        "ratio_q1": quantile([num(r["ratio"]) for r in ok], 0.25),
        "ratio_q3": quantile([num(r["ratio"]) for r in ok], 0.75),
        "ratio_max": max([num(r["ratio"]) for r in ok], default=math.nan),
        "euclid_recost": median([num(r["euclid_recost"]) for r in ok]),
        "sigma_recost": median([num(r["sigma_recost"]) for r in ok]),
        "euclid_sum_trace": median([num(r["euclid_sum_trace"]) for r in ok]),
        "sigma_sum_trace": median([num(r["sigma_sum_trace"]) for r in ok]),
        "euclid_length": median([num(r["euclid_length_m"]) for r in ok]),
        "euclid_plan_cost": median([num(r["euclid_plan_cost"]) for r in ok]),
        "machine": machine_of(comments), "rows": rows,
    }


def monte_carlo(results):
    files = sorted(glob.glob(os.path.join(results, "monte_carlo_seed*.csv")))
    if not files:
        return None
    agg = {}
    for f in files:
        rows, _ = read_csv(f)
        for r in rows:
            a = agg.setdefault((r["scenario"], r["mode"]), {"runs": 0, "collisions": 0, "seeds": 0, "length": [],
                                                           "final_trace": [], "plan_cost": []})
            a["runs"] += int(r["runs"])
            a["collisions"] += int(r["collisions"])
            a["seeds"] += 1
            a["length"].append(num(r["plan_length_m"]))
            a["final_trace"].append(num(r["mean_final_trace"]))
            a["plan_cost"].append(num(r["plan_cost"]))
    out = {}
    for k, a in agg.items():
        out[k] = {"runs": a["runs"], "collisions": a["collisions"], "seeds": a["seeds"],
                  "rate": a["collisions"] / a["runs"] if a["runs"] else math.nan,
                  "length": median(a["length"]), "final_trace": median(a["final_trace"]),
                  "plan_cost": median(a["plan_cost"])}
    return {"cells": out, "files": len(files)}


def plan_length(results):
    p = path(results, "plan_length.csv")
    if not p:
        return None
    rows, comments = read_csv(p)
    out = {}
    for c in sorted({r["c"] for r in rows}, key=int):
        rs = [r for r in rows if r["c"] == c]
        out[c] = {"time": median([num(r["total_s"]) for r in rs]),
                  "time_q1": quantile([num(r["total_s"]) for r in rs], 0.25),
                  "time_q3": quantile([num(r["total_s"]) for r in rs], 0.75),
                  "length": median([num(r["length_m"]) for r in rs if r["plan"] == "1"]),
                  "plans": sum(1 for r in rs if r["plan"] == "1"), "n": len(rs)}
    return {"cells": out, "machine": machine_of(comments), "rows": rows}


def _growth(sizes, times):
    """Least-squares slope of log(time) against size: the factor per added room."""
    pts = [(s, math.log(t)) for s, t in zip(sizes, times) if t > 0 and math.isfinite(t)]
    if len(pts) < 2:
        return math.nan, math.nan
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    sxy = sum((p[0] - mx) * (p[1] - my) for p in pts)
    syy = sum((p[1] - my) ** 2 for p in pts)
    slope = sxy / sxx if sxx else math.nan
    r2 = (sxy * sxy) / (sxx * syy) if sxx and syy else math.nan
    return math.exp(slope), r2


def corridor_scaling(results):
    p = path(results, "corridor_scaling.csv")
    if not p:
        return None
    rows, comments = read_csv(p)
    out, growth = {}, {}
    for mode in sorted({r["mode"] for r in rows}):
        sizes = sorted({int(r["size"]) for r in rows if r["mode"] == mode})
        means = []
        for s in sizes:
            rs = [r for r in rows if r["mode"] == mode and int(r["size"]) == s]
            t = [num(r["total_s"]) for r in rs]
            out[(mode, s)] = {"mean": mean(t), "median": median(t), "max": max(t), "n": len(rs),
                              "plans": sum(1 for r in rs if r["plan"] == "1"),
                              "optimal": sum(1 for r in rs if r["status"] == "optimal")}
            means.append(mean(t))
        # The growth over the sizes where planning dominates (|R| >= 3).
        big = [(s, m) for s, m in zip(sizes, means) if s >= 3]
        growth[mode] = _growth([b[0] for b in big], [b[1] for b in big])
    return {"cells": out, "growth": growth, "machine": machine_of(comments), "rows": rows}


def doors(results):
    p = path(results, "doors.csv")
    if not p:
        return None
    rows, comments = read_csv(p)
    out = {}
    for r in rows:
        out.setdefault((r["mode"], int(r["doors"])), []).append(r)
    cells = {}
    for k, rs in out.items():
        t = [num(r["total_s"]) for r in rs]
        cells[k] = {"mean": mean(t), "median": median(t), "max": max(t), "n": len(rs),
                    "plans": sum(1 for r in rs if r["plan"] == "1"),
                    "optimal": sum(1 for r in rs if r["status"] == "optimal"),
                    "opened": mean([num(r["doors_opened"]) for r in rs])}
    return {"cells": cells, "machine": machine_of(comments), "rows": rows}


def willow(results):
    p = path(results, "willow.csv")
    if not p:
        return None
    rows, comments = read_csv(p)
    cells = {}
    for r in rows:
        cells.setdefault((r["problem"], r["mode"], r["strategy"]), []).append(r)
    out = {}
    for k, rs in cells.items():
        out[k] = {"time": median([num(r["seconds"]) for r in rs]),
                  "cost": median([num(r["cost"]) for r in rs if r["plan"] == "1"]),
                  "length": median([num(r["length_m"]) for r in rs if r["plan"] == "1"]),
                  "rounds": median([num(r["loop_iterations"]) for r in rs]),
                  "queries": median([num(r["motion_queries"]) for r in rs]),
                  "roadmap_s": median([num(r.get("roadmap_s")) for r in rs]),
                  "plans": sum(1 for r in rs if r["plan"] == "1"), "n": len(rs)}
    same = {}
    for (prob, mode, strat), rs in cells.items():
        if strat != "attachment_search":
            continue
        loop = {r["seed"]: r for r in cells.get((prob, mode, "petlon_loop"), [])}
        both = [(r, loop[r["seed"]]) for r in rs if r["seed"] in loop and r["plan"] == "1" and loop[r["seed"]]["plan"] == "1"]
        agree = sum(1 for a, b in both if abs(num(a["cost"]) - num(b["cost"])) <= 1e-6 * max(1.0, num(a["cost"])))
        same[(prob, mode)] = (agree, len(both))
    return {"cells": out, "same": same, "machine": machine_of(comments), "rows": rows}


def anytime(results):
    p = path(results, "anytime_bounds.csv")
    if not p:
        return None
    rows, comments = read_csv(p)
    cells = {}
    for r in rows:
        cells.setdefault((r["mode"], num(r["bound_s"])), []).append(r)
    out = {}
    for k, rs in cells.items():
        out[k] = {"cost": median([num(r["cost"]) for r in rs if r["plan"] == "1"]),
                  "length": median([num(r["length_m"]) for r in rs if r["plan"] == "1"]),
                  "plans": sum(1 for r in rs if r["plan"] == "1"),
                  "optimal": sum(1 for r in rs if r["optimal"] == "1"), "n": len(rs),
                  "suboptimal": sum(1 for r in rs if r["plan"] == "1" and r["optimal"] != "1")}
    seeds = {}
    for r in rows:
        s = seeds.setdefault((r["mode"], r["seed"]), {"first_plan_bound": math.nan, "optimal_bound": math.nan,
                                                      "optimal_length": math.nan})
        b = num(r["bound_s"])
        if r["plan"] == "1" and not (s["first_plan_bound"] <= b):
            s["first_plan_bound"] = b
        if r["optimal"] == "1" and not (s["optimal_bound"] <= b):
            s["optimal_bound"] = b
            s["optimal_length"] = num(r["length_m"])
    return {"cells": out, "seeds": seeds, "machine": machine_of(comments), "rows": rows}


def sim_monte_carlo(results):
    """The executed Monte Carlo (bench/sim_monte_carlo.sh) under RESULTS/sim_mc/."""
    p = path(results, "sim_mc/sim_monte_carlo.csv")
    if not p:
        return None
    rows, comments = read_csv(p)
    cells = {}
    for r in rows:
        cells.setdefault((r["scenario"], r["mode"]), []).append(r)
    out = {}
    for k, rs in cells.items():
        ran = [r for r in rs if r["status"] not in ("", "none")]
        out[k] = {"runs": len(ran), "collisions": sum(1 for r in ran if r["collided"] == "1"),
                  "completed": sum(1 for r in ran if r["completed"] == "1"),
                  "no_result": len(rs) - len(ran),
                  "kinds": sorted({r["contact_kind"] for r in ran if r["collided"] == "1"}),
                  "final_error": median([num(r["final_error_m"]) for r in ran])}
        out[k]["rate"] = out[k]["collisions"] / out[k]["runs"] if out[k]["runs"] else math.nan
    return {"cells": out, "machine": machine_of(comments), "comment": comments[0] if comments else "", "rows": rows}


def execution(results):
    p = path(results, "execution.csv")
    if not p:
        return None
    rows, comments = read_csv(p)
    return {"rows": rows, "machine": machine_of(comments)}


def load_all(results):
    return {
        "table1": table1(results), "validation": validation(results), "monte_carlo": monte_carlo(results),
        "plan_length": plan_length(results), "corridor_scaling": corridor_scaling(results), "doors": doors(results),
        "willow": willow(results), "anytime": anytime(results), "execution": execution(results),
        "sim_monte_carlo": sim_monte_carlo(results),
    }
