#!/usr/bin/env python3
"""Generates the results page (docs/results.md) from the CSVs of
bench/run_paper.sh and the paper's values (bench/paper_values.yaml).

    results_page.py [--results bench/results/paper] [--figures docs/results]
                    [--execution FILE] [--out docs/results.md]

Ours come from the CSVs (through bench/paper_data.py), the paper's from
bench/paper_values.yaml, the disclosed settings from config/ and launch/. The
verdict of each claim follows a fixed rule, listed on the page (RULES below).
--execution names the executed missions' CSV when the results folder has
none (default: the committed 10-seed run,
bench/results/office_execution_calibrated_10seeds.csv)."""
import argparse
import math
import os
import re
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import paper_data as pd  # noqa: E402

HOLDS, PARTLY, NOT = "holds", "partly", "does not hold"
RULES_NOTE = ("The rules were written with the first full run in view and revised after a review of it: rules 4-8 "
              "and 11 were made stricter; a 90 % growth threshold briefly used for rule 4 was withdrawn.")

# The verdict rules, one per claim, shown on the page (RULES_NOTE says how they
# came about).
RULES = {
    1: "holds if the median ratio is >= 2 (the paper: 'a factor of 3'); partly if > 1.05; else does not hold.",
    2: "per scenario: the MPTP route differs from the PETLON route, is not shorter, and ends with a smaller mean "
       "EKF trace; holds if so in both scenarios, partly in one.",
    3: "holds if the PETLON rate exceeds the MPTP rate by >= 50 points (the paper: 72); partly if by > 10; judged on "
       "the trials executed in the simulator when they exist, else on the model-based Monte Carlo.",
    4: "holds if the median time grows at every step of d and of c (both feasibility policies) and most seeds of "
       "MPTP d = 1, c = 6 have no plan; partly if one of the two.",
    5: "per (cost, c): the cost changes from d = 1 to d = 2 beyond the seeds' spread (interquartile ranges do not "
       "overlap); holds if in every cell, partly in some.",
    6: "holds if the c = 6 plan length is within 20 % of the paper's 150 m (times on another machine are reported, "
       "not judged); else does not hold.",
    7: "holds if the attachment search is >= 2x faster than the PETLON loop on the same roadmap for k = 2 (the "
       "paper: 'almost three' times against PETLON) and both reach the same cost on every seed; partly if one.",
    8: "holds if some bound gives a valid plan that is not yet optimal and the median cost never rises as the "
       "bound grows (an anytime curve); partly if only the optimum appears; else does not hold.",
    9: "holds if the mean time's log-linear growth factor per room (|R| >= 3) is > 1.3 with R^2 > 0.8 and every "
       "|R| = 9 trial has a plan within 180 s; partly if one.",
    10: "holds if both the mean and the median time rise with every added door pair; partly if one of them.",
    11: "holds if each mission's median time is within 20 % of the paper's; partly if the times grow with c; else "
        "does not hold.",
}


def f(x, spec=".2f"):
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else format(x, spec)


def rel(path, out):
    return os.path.relpath(path, os.path.dirname(os.path.abspath(out)))


def load_yaml(p):
    with open(os.path.join(ROOT, p)) as fh:
        return yaml.safe_load(fh)


def launch_default(launch, arg):
    text = open(os.path.join(ROOT, "launch", launch)).read()
    m = re.search(r'<arg name="%s" default="([^"]*)"' % re.escape(arg), text)
    return m.group(1) if m else "?"


def paper_t1(values, mode, d, c):
    cell = values["table1"][mode][d][c]
    return cell if cell else (None, None)


def uncertainty_share(values, d, ours_cells):
    """The share of MPTP cost that is not length, paper against ours, at (d, c = 2): Table 1's MPTP cost
    against its PETLON cost (the length)."""
    pm, pp = paper_t1(values, "mptp", d, 2)[1], paper_t1(values, "petlon", d, 2)[1]
    om = ours_cells.get(("prune", "mptp", d, "2"), {}).get("cost", math.nan)
    op = ours_cells.get(("prune", "petlon", d, "2"), {}).get("cost", math.nan)
    return (pm - pp) / pm if pm and pp else math.nan, (om - op) / om if om else math.nan


def share_sentence(values, d):
    t = d.get("table1")
    if not t:
        return ""
    ps, os_ = uncertainty_share(values, "1", t["cells"])
    return (f" In Table 1 (d = 1, c = 2) the uncertainty term is {f(100 * ps, '.0f')} % of the paper's MPTP cost "
            f"(its MPTP cost against its PETLON cost) and {f(100 * os_, '.0f')} % of ours. Whether our noise or our "
            "weight makes the difference cannot be told: the paper gives neither its noise values nor its weights.")


def claim_validation(d, paper, values, prm):
    v = d["validation"]
    if not v or not v["with_both"]:
        return None
    verdict = HOLDS if v["ratio"] >= 2.0 else PARTLY if v["ratio"] > 1.05 else NOT
    ours = (f"ratio {f(v['ratio'], '.3f')} (median of {v['with_both']} seeds, IQR {f(v['ratio_q1'], '.3f')}-"
            f"{f(v['ratio_q3'], '.3f')}); {f(v['euclid_recost'])} against {f(v['sigma_recost'])}")
    theirs = f"{paper['ratio']} ({paper['euclid_recost']} against {paper['sigma_cost']})"
    sentence = (f"The Euclidean plan re-costed under sigma-Euclidean cost is {f(v['ratio'], '.3f')}x the "
                f"sigma-Euclidean plan here, against {paper['ratio']}x in the paper.")
    reason = ""
    if verdict != HOLDS:
        ms = prm["weights"]["msigma"]
        reason = (f"Both costs choose the same order of cubicles in {v['same_route']} of {v['with_both']} seeds. "
                  f"The uncertainty term of the re-costed Euclidean plan, msigma x sum tr(Sigma) = {ms} x "
                  f"{f(v['euclid_sum_trace'], '.3f')} = {f(ms * v['euclid_sum_trace'])}, is small against its "
                  f"distance term (re-costed total {f(v['euclid_recost'])}), too small to change the order: a model "
                  "value (the calibrated noise, config/calibration/simulator.yaml, with msigma)."
                  + share_sentence(values, d))
    return ours, theirs, verdict, sentence, reason, ["validation.png"]


def claim_routes(d, paper, values, prm):
    mc = d["monte_carlo"]
    if not mc:
        return None
    parts, verdicts, same = [], [], []
    for scen in ("office_c3", "corridor_r2_r3"):
        p, m = mc["cells"].get((scen, "petlon")), mc["cells"].get((scen, "mptp"))
        if not p or not m:
            continue
        differ = abs(p["length"] - m["length"]) > 1e-3
        parts.append(f"{scen}: PETLON {f(p['length'])} m, mean EKF trace at the end {f(p['final_trace'], '.3f')}; "
                     f"MPTP {f(m['length'])} m, {f(m['final_trace'], '.3f')}")
        verdicts.append(differ and m["final_trace"] < p["final_trace"] and m["length"] >= p["length"])
        if not differ:
            same.append((scen, m))
    if not verdicts:
        return None
    verdict = HOLDS if all(verdicts) else PARTLY if any(verdicts) else NOT
    sentence = f"The rule holds in {sum(verdicts)} of {len(verdicts)} scenarios."
    reason = ""
    for scen, m in same:
        reason += (f"In {scen} both costs return the same route: the MPTP-cost plan's uncertainty term is "
                   f"{f(m['plan_cost'] - m['length'])} of its cost {f(m['plan_cost'])}, and the planner found no route "
                   "whose smaller uncertainty pays for its extra length: a model value (the calibrated noise with msigma = "
                   f"{prm['weights']['msigma']}). ")
    if reason:
        reason = reason.strip() + share_sentence(values, d)
        reason += (" The end-of-run traces are the Monte Carlo EKF's (a collided run ends early), not the "
                   "planner's predictions.")
    return "; ".join(parts), "MPTP: information-rich route; PETLON: shortest", verdict, sentence, reason, \
        ["monte_carlo_office.png", "monte_carlo_corridor.png"]


def claim_corridor_mc(d, paper, values, prm):
    mc = d["monte_carlo"]
    if not mc:
        return None
    p, m = mc["cells"].get(("corridor_r2_r3", "petlon")), mc["cells"].get(("corridor_r2_r3", "mptp"))
    if not p or not m:
        return None
    pr, mr = 100 * paper["petlon_rate"], 100 * paper["mptp_rate"]
    ours = (f"PETLON {p['collisions']}/{p['runs']} ({100 * p['rate']:.0f} %), MPTP {m['collisions']}/{m['runs']} "
            f"({100 * m['rate']:.0f} %), {mc['files']} seeds")
    theirs = f"PETLON {pr:.0f} %, MPTP {mr:.0f} %"
    sim = d.get("sim_monte_carlo")
    sp = sim["cells"].get(("corridor", "petlon")) if sim else None
    sm = sim["cells"].get(("corridor", "mptp")) if sim else None
    executed = bool(sp and sm and sp["runs"] and sm["runs"])
    if executed:
        ours += (f"; executed in the simulator: PETLON {sp['collisions']}/{sp['runs']} ({100 * sp['rate']:.0f} %), "
                 f"MPTP {sm['collisions']}/{sm['runs']} ({100 * sm['rate']:.0f} %)")
    # The verdict rests on the executed trials when they exist: the simulator is not the planner's model.
    gap = (sp["rate"] - sm["rate"]) if executed else (p["rate"] - m["rate"])
    verdict = HOLDS if gap >= 0.5 else PARTLY if gap > 0.1 else NOT
    sentence = (f"In the corridor, {100 * p['rate']:.0f} % of the PETLON-cost runs and {100 * m['rate']:.0f} % of "
                f"the MPTP-cost runs hit a wall in the model-based Monte Carlo"
                + (f", {100 * sp['rate']:.0f} % and {100 * sm['rate']:.0f} % of the trials executed in the simulator"
                   if executed else "")
                + f" (paper: {pr:.0f} % and {mr:.0f} %).")
    reason = ""
    if verdict != HOLDS:
        if abs(p["length"] - m["length"]) < 1e-3:
            reason = (f"Both costs follow the same route ({f(p['length'])} m): its uncertainty term is "
                      f"{f(m['plan_cost'] - m['length'])} of the MPTP cost {f(m['plan_cost'])}, a model value "
                      "(claim 2).")
        o = mc["cells"].get(("office_c3", "petlon")), mc["cells"].get(("office_c3", "mptp"))
        if o[0] and o[1]:
            reason += (f" Where the two routes differ (office s -> c3) MPTP cost collides less in the model: PETLON "
                       f"{o[0]['collisions']}/{o[0]['runs']} against MPTP {o[1]['collisions']}/{o[1]['runs']}")
            so = (sim["cells"].get(("office", "petlon")), sim["cells"].get(("office", "mptp"))) if sim else (None, None)
            if so[0] and so[1]:
                reason += (f"; executed in the simulator: PETLON {so[0]['collisions']}/{so[0]['runs']} against MPTP "
                           f"{so[1]['collisions']}/{so[1]['runs']}")
            reason += "."
    return ours, theirs, verdict, sentence, reason.strip(), ["monte_carlo_rates.png", "monte_carlo_corridor.png",
                                                             "sim_monte_carlo_office.png",
                                                             "sim_monte_carlo_corridor.png"]


def claim_table1(d, paper, values, prm):
    t = d["table1"]
    if not t:
        return None
    cells = t["cells"]

    def grows(feas, mode):
        ok = total = 0
        ds = sorted({k[2] for k in cells if k[0] == feas and k[1] == mode}, key=float)
        cs = sorted({k[3] for k in cells if k[0] == feas and k[1] == mode}, key=int)
        for dd in ds:
            for a, b in zip(cs, cs[1:]):
                total += 1
                ok += cells[(feas, mode, dd, b)]["time"] > cells[(feas, mode, dd, a)]["time"]
        for c in cs:
            for a, b in zip(ds, ds[1:]):
                total += 1
                ok += cells[(feas, mode, b, c)]["time"] > cells[(feas, mode, a, c)]["time"]
        return ok, total

    counts = {(fe, mo): grows(fe, mo) for fe in ("prune", "check_final") for mo in ("mptp", "petlon")
              if any(k[0] == fe and k[1] == mo for k in cells)}
    growth = all(ok == tot for ok, tot in counts.values())
    key = ("prune", "mptp", "1", "6")
    cell = cells.get(key)
    infeasible = bool(cell and cell["no_plan"] * 2 > cell["n"])
    ours = "time grows in " + ", ".join(f"{ok}/{tot} ({mo}, {fe})" for (fe, mo), (ok, tot) in counts.items()) + \
        " steps of d or c; MPTP d = 1, c = 6: " + (f"{cell['no_plan']}/{cell['n']} seeds without a plan"
                                                    if cell else "not run")
    theirs = "time grows with d and c; MPTP d = 1, c = 6: no plan"
    verdict = HOLDS if growth and infeasible else PARTLY if growth or infeasible else NOT
    a, b = cells.get(("prune", "mptp", "1", "4")), cells.get(("prune", "mptp", "2", "4"))
    pa, pb = paper_t1(values, "mptp", "1", 4)[0], paper_t1(values, "mptp", "2", 4)[0]
    sentence = ("The median time grows at every step" if growth else "The median time does not grow at every step") + \
        (f" (MPTP cost, c = 4, d = 1 -> 2: x{f(b['time'] / a['time'])} here, x{f(pb / pa)} in the paper)"
         if a and b else "") + \
        (f", and MPTP cost at d = 1, c = 6 finds a plan under eta on {cell['n'] - cell['no_plan']} of {cell['n']} "
         "seeds." if cell else ".")
    reason = ""
    if not infeasible and cell:
        eta = load_yaml("config/worlds/office.yaml")["parameters"]["eta"]
        reason = (f"eta does not bind: the largest planned goal trace over the seeds of that cell is "
                  f"{f(cell['max_goal_trace'], '.3f')} m^2 (tr Sigma at an action's goal), against the office's "
                  f"eta = {eta} m^2 (the paper's section on the cost: 3 m^2; its Table 1 caption says the condition "
                  "eta < 1 is violated). It would stay below 1 as well: a model value, the calibrated noise.")
    c6 = cells.get(("prune", "mptp", "1.5", "6"))
    if c6:
        pt = paper_t1(values, "mptp", "1.5", 6)[0]
        reason += (f" Times are {f(pt / c6['time'], '.0f')}x below the paper's (MPTP d = 1.5, c = 6: "
                   f"{f(c6['time'], '.3f')} s against {pt} s) on another machine and implementation.")
    return ours, theirs, verdict, sentence, reason.strip(), ["table1.png"]


def claim_quality(d, paper, values, prm):
    t = d["table1"]
    if not t:
        return None
    cells = t["cells"]
    rows, beyond, falls, total = [], 0, 0, 0
    for mode in ("mptp", "petlon"):
        for c in sorted({k[3] for k in cells if k[1] == mode}, key=int):
            lo, hi = cells.get(("prune", mode, "1", c)), cells.get(("prune", mode, "2", c))
            if not lo or not hi or not math.isfinite(lo["cost"]) or not math.isfinite(hi["cost"]):
                continue
            total += 1
            separate = lo["cost_q3"] < hi["cost_q1"] or hi["cost_q3"] < lo["cost_q1"]
            beyond += separate
            falls += hi["cost"] < lo["cost"]
            rows.append(f"{mode} c = {c}: {f(lo['cost'])} (IQR {f(lo['cost_q1'])}-{f(lo['cost_q3'])}) at d = 1, "
                        f"{f(hi['cost'])} ({f(hi['cost_q1'])}-{f(hi['cost_q3'])}) at d = 2")
    if not total:
        return None
    verdict = HOLDS if beyond == total else PARTLY if beyond else NOT
    sentence = (f"From d = 1 to d = 2 the median cost falls in {falls} of {total} (cost, c) cells, beyond the seeds' "
                f"spread in {beyond}. The paper's text says quality increases with d, while its Table 1 costs rise "
                "with d.")
    reason = "" if verdict == HOLDS else ("Where the change stays within the spread, the cost is nearly the path "
                                          "length (claims 1 and 2), which a denser roadmap shortens only a little.")
    return "; ".join(rows), "costs change with d (Table 1)", verdict, sentence, reason, ["table1.png"]


def claim_plan_length(d, paper, values, prm):
    p = d["plan_length"]
    if not p or "6" not in p["cells"]:
        return None
    c6 = p["cells"]["6"]
    ours = f"c = 6: {f(c6['time'], '.3f')} s, {f(c6['length'])} m (medians of {c6['n']} seeds)"
    theirs = f"c = 6: about {paper['c6_time']} s and {paper['c6_length']} m"
    ratio = c6["length"] / paper["c6_length"]
    verdict = HOLDS if abs(ratio - 1) <= 0.2 else NOT
    sentence = (f"PETLON cost at d = 1.5 plans c = 6 in {f(c6['time'], '.3f')} s for {f(c6['length'])} m "
                f"(paper: about {paper['c6_time']} s for {paper['c6_length']} m).")
    reason = "" if verdict == HOLDS else (
        f"The plan is {f(ratio)}x the paper's length: world geometry, since our office "
        "(config/worlds/office.yaml) is laid out from the paper's description, not its map.")
    return ours, theirs, verdict, sentence, reason, ["plan_length.png"]


def claim_willow(d, paper, values, prm):
    w = d["willow"]
    if not w:
        return None
    c = w["cells"]
    s2, l2 = c.get(("willow_k2", "petlon", "attachment_search")), c.get(("willow_k2", "petlon", "petlon_loop"))
    if not s2 or not l2:
        return None
    ratio = l2["time"] / s2["time"] if s2["time"] > 0 else math.nan
    rm = s2.get("roadmap_s", math.nan)
    e2e = (l2["time"] + rm) / (s2["time"] + rm) if math.isfinite(rm) else math.nan
    k4 = c.get(("willow_k4", "petlon", "attachment_search"))
    agree = list(w["same"].values())
    all_same = all(a == n for a, n in agree)
    ours = (f"k = 2, PETLON cost: search {f(s2['time'], '.3f')} s, {f(s2['length'])} m; PETLON loop "
            f"{f(l2['time'], '.3f')} s ({f(ratio)}x; {f(e2e)}x with the roadmap's {f(rm, '.3f')} s)"
            + (f"; k = 4: {f(k4['time'], '.3f')} s (x{f(k4['time'] / s2['time'])} from k = 2)" if k4 else ""))
    theirs = (f"k = 2: {paper['k2_time']} s, {paper['k2_length']} m; PETLON about {paper['petlon_k2_time']} s "
              f"('almost three' times slower); k = 4: about {paper['k4_time']} s "
              f"(x{f(paper['k4_time'] / paper['k2_time'])} from k = 2)")
    verdict = HOLDS if ratio >= 2 and all_same else PARTLY if ratio >= 2 or all_same else NOT
    sentence = (f"On the same roadmap the PETLON loop takes {f(ratio)}x the attachment search's planning time "
                f"({f(e2e)}x counting the roadmap both need), and both reach the same cost on "
                f"{sum(a for a, _ in agree)} of {sum(n for _, n in agree)} (problem, cost, seed) runs.")
    reason = ("The loop needs few rounds here (the summary's 'rounds'), because the straight-line costs it starts "
              "from are close to the roadmap's, so it re-plans little. "
              f"Our search takes {f(s2['time'] / paper['k2_time'], '.4f')}x the paper's time for k = 2, and its route "
              f"is {f(s2['length'] / paper['k2_length'])}x the paper's length: world geometry, since the Willow world "
              "here (config/worlds/willow.yaml) is built from the paper's description, not its map.")
    return ours, theirs, verdict, sentence, reason, ["willow.png"]


def claim_anytime(d, paper, values, prm):
    a = d["anytime"]
    if not a:
        return None
    ps = [v for (mode, _), v in a["seeds"].items() if mode == "petlon"]
    if not ps:
        return None
    first = pd.median([v["first_plan_bound"] for v in ps])
    opt = pd.median([v["optimal_bound"] for v in ps])
    length = pd.median([v["optimal_length"] for v in ps])
    ks = sorted(k for k in a["cells"] if k[0] == "petlon")
    sub = sum(a["cells"][k]["suboptimal"] for k in ks)
    costs = [a["cells"][k]["cost"] for k in ks if math.isfinite(a["cells"][k]["cost"])]
    monotone = all(y <= x + 1e-9 for x, y in zip(costs, costs[1:]))
    bounds = ", ".join(f"{k[1]:g}" for k in ks)
    ours = (f"PETLON cost, bounds {bounds} s: a first plan under {f(first, 'g')} s, the optimum ({f(length)} m) "
            f"proven under {f(opt, 'g')} s (medians of {len(ps)} seeds); {sub} runs ended with a valid plan not yet "
            "optimal")
    theirs = f"valid plans at 1-4 s, improving; the optimum ({paper['optimum_length']} m) at {paper['optimum_bound']} s"
    verdict = HOLDS if sub > 0 and monotone else PARTLY if math.isfinite(opt) else NOT
    sentence = (f"Under the bounds run, {sub} runs returned a valid plan that was not yet optimal, and the optimum "
                f"is proven under a {f(opt, 'g')} s bound, where the paper needs {paper['optimum_bound']} s.")
    reason = "" if verdict == HOLDS else (
        "The time floor: building the roadmap takes most of the first bounds, and the search that follows proves "
        "the optimum within the next, so there is no room for a curve of improving plans at this speed.")
    return ours, theirs, verdict, sentence, reason, ["anytime.png"]


def claim_corridor_scaling(d, paper, values, prm):
    cs = d["corridor_scaling"]
    if not cs:
        return None
    g, r2 = cs["growth"].get("mptp", (math.nan, math.nan))
    r9 = cs["cells"].get(("mptp", 9))
    n_opt = sum(v["optimal"] for v in cs["cells"].values())
    n_all = sum(v["n"] for v in cs["cells"].values())
    ours = (f"MPTP cost: mean time x{f(g)} per added room for |R| >= 3 (log-linear fit, R^2 {f(r2)}); "
            + (f"|R| = 9 (the one set, {r9['n']} trial): {r9['plans']}/{r9['n']} plans, {f(r9['max'], '.2f')} s"
               if r9 else "|R| = 9 not run"))
    theirs = f"exponential in |R|; |R| = 9 in under {paper['r9_time_max']} s"
    exp_growth = math.isfinite(g) and g > 1.3 and r2 > 0.8
    feasible9 = bool(r9 and r9["plans"] == r9["n"] and r9["max"] < paper["r9_time_max"])
    verdict = HOLDS if exp_growth and feasible9 else PARTLY if exp_growth or feasible9 else NOT
    sentence = (f"The mean planning time grows by x{f(g)} per room" +
                (f", and |R| = 9 is planned in {f(r9['max'], '.2f')} s." if r9 else ".") +
                f" {n_opt} of {n_all} runs are proven optimal; the others are 'best found': optimal among plans in "
                "which no action overlaps itself (the planner's status says why).")
    reason = ""
    if not exp_growth:
        reason = f"The growth factor is {f(g)} with R^2 {f(r2)}."
    if not feasible9:
        reason += " |R| = 9 was not run or had no plan within 180 s."
    return ours, theirs, verdict, sentence, reason.strip(), ["corridor_scaling.png"]


def claim_doors(d, paper, values, prm):
    dr = d["doors"]
    if not dr:
        return None
    ks = sorted(k for k in dr["cells"] if k[0] == "mptp")
    if not ks:
        return None
    means = [dr["cells"][k]["mean"] for k in ks]
    meds = [dr["cells"][k]["median"] for k in ks]
    ours = "MPTP cost, by door pairs: " + ", ".join(
        f"{k[1]}: mean {f(m, '.3f')} s, median {f(md, '.3f')} s" for k, m, md in zip(ks, means, meds))
    rm = all(b > a for a, b in zip(means, means[1:]))
    rd = all(b > a for a, b in zip(meds, meds[1:]))
    verdict = HOLDS if rm and rd else PARTLY if rm or rd else NOT
    sentence = (f"The mean time rises at {sum(b > a for a, b in zip(means, means[1:]))} and the median at "
                f"{sum(b > a for a, b in zip(meds, meds[1:]))} of the {len(ks) - 1} steps. The paper's text states no "
                "direction; its figure's axis counts door-connected rooms, ours door pairs (k pairs join up to 2k "
                "rooms).")
    reason = "" if verdict == HOLDS else "The spread across random door placements exceeds a step."
    return ours, "time against the door-connected rooms (figure only)", verdict, sentence, reason, \
        ["doors.png", "doors_example.png"]


def claim_execution(d, paper, values, prm, execution_file):
    rows, src, prov = None, None, ""
    if d["execution"]:
        rows, src = d["execution"]["rows"], "execution.csv of this run"
    elif execution_file and os.path.exists(execution_file):
        rows, comments = pd.read_csv(execution_file)
        src = os.path.relpath(execution_file, ROOT)
        prov = comments[0] if comments else ""
    if not rows:
        return None
    out, comps = [], []
    for c in ("c2", "c4", "c6"):
        rs = [r for r in rows if r["mission"] == c and r["status"] == "0"]  # StatusCode kOk
        allr = [r for r in rows if r["mission"] == c]
        t = pd.median([pd.num(r["time_s"]) for r in rs])
        out.append(f"{c}: {f(t, '.0f')} s ({len(rs)}/{len(allr)} completed)")
        comps.append((t, paper[c]))
    ours = "; ".join(out) + f" (medians; {src})"
    theirs = f"c2 {paper['c2']} s, c4 {paper['c4']} s, c6 {paper['c6']} s"
    ok = all(math.isfinite(x[0]) for x in comps)
    grows = ok and comps[0][0] < comps[1][0] < comps[2][0]
    close = ok and all(abs(x[0] / x[1] - 1) <= 0.2 for x in comps)
    verdict = HOLDS if close else PARTLY if grows else NOT
    sentence = (f"From c = 2 to c = 6 the execution time grows x{f(comps[2][0] / comps[0][0])} here and "
                f"x{f(comps[2][1] / comps[0][1])} in the paper; the missions take "
                + ", ".join(f"{f(x[0] / x[1])}x" for x in comps) + " of the paper's times.")
    reason = ("" if verdict == HOLDS else
              "A hypothesis, not measured: our office and the simulated TurtleBot's limits (config/sim.yaml, "
              "config/path_follower.yaml) are not the paper's Gazebo set-up.") + \
        (f" The run's provenance: {prov}" if prov else "")
    return ours, theirs, verdict, sentence, reason.strip(), []


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--results", default=os.path.join(ROOT, "bench/results/paper"))
    ap.add_argument("--figures", default=os.path.join(ROOT, "docs/results"))
    ap.add_argument("--execution", default=os.path.join(ROOT, "bench/results/office_execution_calibrated_10seeds.csv"))
    ap.add_argument("--out", default=os.path.join(ROOT, "docs/results.md"))
    a = ap.parse_args()
    values = load_yaml("bench/paper_values.yaml")
    claims = {c["id"]: c for c in values["claims"]}
    d = pd.load_all(a.results)
    prm = load_yaml("config/belief_prm.yaml")
    builders = {
        1: claim_validation, 2: claim_routes, 3: claim_corridor_mc, 4: claim_table1, 5: claim_quality,
        6: claim_plan_length, 7: claim_willow, 8: claim_anytime, 9: claim_corridor_scaling, 10: claim_doors,
    }
    machine = next((x["machine"] for x in d.values() if isinstance(x, dict) and x.get("machine")), "unknown")
    timing, commit = {}, "unknown"
    tp = os.path.join(a.results, "timing.txt")
    if os.path.exists(tp):
        for line in open(tp):
            k, v = line.split()
            timing[k] = v
    cp = os.path.join(a.results, "commit.txt")
    if os.path.exists(cp):
        commit = " ".join(open(cp).read().split())
    L = ["# Results: the paper's claims, reproduced side by side",
         "",
         f"Generated by `scripts/results_page.py` from the CSVs in `{os.path.relpath(os.path.abspath(a.results), ROOT)}` "
         f"(written by `bench/run_paper.sh` at commit {commit}, on {machine}"
         + (f", in {timing['total']} s" if "total" in timing else "")
         + ") and the paper's values in `bench/paper_values.yaml`; do not edit by hand.",
         "",
         "Settings chosen while looking at results, kept and disclosed (issue 13 item 7): "
         f"`weights.msigma` = {prm['weights']['msigma']}, `clearance_margin` = {prm['clearance_margin']} m "
         f"({launch_default('corridor_demo.launch', 'clearance_margin')} m in the executed demos; the paper's "
         f"roadmap has none), `density` = {prm['density']} samples/m² unless a bench sets d, belief search "
         f"`{prm['search']}`. The motion and sensing models are the simulator's calibration "
         "(`config/calibration/simulator.yaml`, included by `config/belief.yaml`). Each verdict follows the rule "
         "listed at the end of the page.",
         "",
         "| # | claim | paper | ours | verdict |",
         "|---|---|---|---|---|"]
    sections = []
    cell = lambda x: x.replace("|", "\\|")  # noqa: E731 (a pipe would end the table cell)
    for i in range(1, 12):
        c = claims[i]
        got = builders[i](d, c, values, prm) if i != 11 else claim_execution(d, c, values, prm, a.execution)
        if got is None:
            L.append(f"| {i} | {cell(c['title'])} | {cell(c['ref'])} | not run | not measured |")
            sections.append(f"## {i}. {c['title']}\n\nNot measured in this run (its bench's CSV is missing).\n")
            continue
        ours, theirs, verdict, sentence, reason, figs = got
        L.append(f"| {i} | {cell(c['title'])} | {cell(theirs)} | {cell(ours)} | **{verdict}** |")
        s = [f"## {i}. {c['title']}", "", f"Paper ({c['ref']}): {theirs}.", "", f"Ours: {ours}.", "",
             f"**{verdict.capitalize()}.** {sentence}"]
        if reason:
            s += ["", f"Why: {reason}"]
        for fig in figs:
            fp = os.path.join(a.figures, fig)
            if os.path.exists(fp):
                s += ["", f"![{fig}]({rel(fp, a.out)})"]
        sections.append("\n".join(s) + "\n")
    L += ["", "Reproduce: `bench/run_paper.sh` (the model-based experiments; `--executed` adds the simulator: the "
          "missions and the executed Monte Carlo, about 80 minutes more). Per-experiment summaries: `*_summary.txt` "
          "beside the CSVs; the time of each experiment: `timing.txt`.", ""]
    rules = ["## Verdict rules", "", RULES_NOTE, ""] + [f"{i}. {RULES[i]}" for i in range(1, 12)] + [""]
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "w") as fh:
        fh.write("\n".join(L) + "\n" + "\n".join(sections) + "\n" + "\n".join(rules))
    print(f"results_page.py: wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
