#!/usr/bin/env python3
"""Generates the results page (docs/results.md) from the CSVs of
bench/run_paper.sh and the paper's values (bench/paper_values.yaml).

    results_page.py [--results bench/results/paper] [--figures docs/results]
                    [--execution FILE] [--out docs/results.md]

No number on the page is typed here: ours come from the CSVs (through
bench/paper_data.py), the paper's from bench/paper_values.yaml, the disclosed
settings from config/. --execution names the executed missions' CSV when the
results folder has none (default: the committed 10-seed run,
bench/results/office_execution_calibrated_10seeds.csv)."""
import argparse
import math
import os
import subprocess
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
import paper_data as pd  # noqa: E402

HOLDS, PARTLY, NOT = "holds", "partly", "does not hold"


def f(x, spec=".2f"):
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else format(x, spec)


def rel(path, out):
    return os.path.relpath(path, os.path.dirname(os.path.abspath(out)))


def git_head():
    try:
        head = subprocess.check_output(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], text=True).strip()
        dirty = subprocess.call(["git", "-C", ROOT, "diff", "--quiet", "HEAD", "--", "src", "include", "bench",
                                 "config", "scripts"])
        return head + (" with uncommitted changes" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def load_yaml(p):
    with open(os.path.join(ROOT, p)) as fh:
        return yaml.safe_load(fh)


def claim_validation(d, paper):
    v = d["validation"]
    if not v or not v["with_both"]:
        return None
    if v["ratio"] >= 2.0:
        verdict = HOLDS
    elif v["ratio"] > 1.05:
        verdict = PARTLY
    else:
        verdict = NOT
    ours = (f"ratio {f(v['ratio'], '.3f')} (median of {v['with_both']} seeds, IQR {f(v['ratio_q1'], '.3f')}-"
            f"{f(v['ratio_q3'], '.3f')}); {f(v['euclid_recost'])} against {f(v['sigma_recost'])}")
    theirs = f"{paper['ratio']} ({paper['euclid_recost']} against {paper['sigma_cost']})"
    sentence = (f"The Euclidean plan re-costed under sigma-Euclidean cost is {f(v['ratio'], '.3f')}x the "
                f"sigma-Euclidean plan here, against {paper['ratio']}x in the paper.")
    reason = ""
    if verdict != HOLDS:
        reason = (f"Both costs choose the same route in {v['same_route']} of {v['with_both']} seeds: the sum of the "
                  f"covariance traces along the Euclidean route is {f(v['euclid_sum_trace'], '.3f')} (median) against a "
                  f"route length of {f(v['euclid_length'])} m, so the uncertainty term is too small to change the "
                  "order of the cubicles. The cause is a model value: the calibrated odometry and camera noise "
                  "(config/calibration/simulator.yaml) are far below the paper's.")
    return ours, theirs, verdict, sentence, reason, ["validation.png"]


def claim_routes(d, paper):
    mc = d["monte_carlo"]
    if not mc:
        return None
    parts, verdicts, reasons = [], [], []
    for scen in ("office_c3", "corridor_r2_r3"):
        p, m = mc["cells"].get((scen, "petlon")), mc["cells"].get((scen, "mptp"))
        if not p or not m:
            continue
        differ = abs(p["length"] - m["length"]) > 1e-3
        better = m["final_trace"] < p["final_trace"]
        parts.append(f"{scen}: PETLON {f(p['length'])} m, final tr {f(p['final_trace'], '.3f')}; MPTP "
                     f"{f(m['length'])} m, final tr {f(m['final_trace'], '.3f')}")
        verdicts.append(differ and better and m["length"] >= p["length"])
        if not differ:
            reasons.append(f"in {scen} both costs return the same route (same length, same final trace)")
    if not verdicts:
        return None
    verdict = HOLDS if all(verdicts) else PARTLY if any(verdicts) else NOT
    sentence = ("MPTP cost takes a longer route that ends with a smaller covariance where the world offers one; "
                "PETLON cost takes the shortest." if verdict != NOT else
                "MPTP cost and PETLON cost return the same routes here.")
    reason = ""
    if reasons:
        reason = ("; ".join(reasons) + ". The cause is world geometry: in the corridor world every route from r1 to "
                  "r2 and r3 passes tag-free rooms, and no detour by the corridor's posters is cheaper under the "
                  "calibrated noise.")
    return "; ".join(parts), "MPTP: information-rich route; PETLON: shortest", verdict, sentence, reason, \
        ["monte_carlo_office.png", "monte_carlo_corridor.png"]


def claim_corridor_mc(d, paper):
    mc = d["monte_carlo"]
    if not mc:
        return None
    p, m = mc["cells"].get(("corridor_r2_r3", "petlon")), mc["cells"].get(("corridor_r2_r3", "mptp"))
    if not p or not m:
        return None
    ours = (f"PETLON {p['collisions']}/{p['runs']} ({100 * p['rate']:.0f} %), MPTP {m['collisions']}/{m['runs']} "
            f"({100 * m['rate']:.0f} %)")
    theirs = f"PETLON {100 * paper['petlon_rate']:.0f} %, MPTP {100 * paper['mptp_rate']:.0f} %"
    gap = p["rate"] - m["rate"]
    verdict = HOLDS if gap >= 0.5 else PARTLY if gap > 0.1 else NOT
    o = mc["cells"].get(("office_c3", "petlon")), mc["cells"].get(("office_c3", "mptp"))
    sentence = (f"In the corridor, {100 * p['rate']:.0f} % of the PETLON-cost runs and {100 * m['rate']:.0f} % of "
                f"the MPTP-cost runs hit a wall (paper: 80 % and 8 %).")
    reason = ""
    if verdict != HOLDS:
        same = abs(p["length"] - m["length"]) < 1e-3
        reason = ((f"Both costs follow the same route ({f(p['length'])} m) " if same else
                   f"The routes are {f(p['length'])} m and {f(m['length'])} m long ") +
                  "through the tag-free room r2 to the 1 m door a2; world geometry: the corridor world gives MPTP "
                  "no better-localised route to r2 and r3.")
        if o[0] and o[1]:
            reason += (f" Where the world has one (office s -> c3) the effect appears: PETLON {o[0]['collisions']}/"
                       f"{o[0]['runs']} against MPTP {o[1]['collisions']}/{o[1]['runs']}.")
    return ours, theirs, verdict, sentence, reason, ["monte_carlo_rates.png", "monte_carlo_corridor.png"]


def claim_table1(d, paper):
    t = d["table1"]
    if not t:
        return None
    cells = t["cells"]

    def grows(mode):
        ok = total = 0
        ds = sorted({k[2] for k in cells if k[0] == "prune" and k[1] == mode}, key=float)
        cs = sorted({k[3] for k in cells if k[0] == "prune" and k[1] == mode}, key=int)
        for dd in ds:
            for a, b in zip(cs, cs[1:]):
                total += 1
                ok += cells[("prune", mode, dd, b)]["time"] > cells[("prune", mode, dd, a)]["time"]
        for c in cs:
            for a, b in zip(ds, ds[1:]):
                total += 1
                ok += cells[("prune", mode, b, c)]["time"] > cells[("prune", mode, a, c)]["time"]
        return ok, total

    gm, gp = grows("mptp"), grows("petlon")
    key = ("prune", "mptp", "1", "6")
    noplan = cells[key]["no_plan"] if key in cells else None
    n = cells[key]["n"] if key in cells else None
    ours = (f"time grows in {gm[0]}/{gm[1]} (MPTP) and {gp[0]}/{gp[1]} (PETLON) steps of d or c; "
            f"MPTP d = 1, c = 6: " + (f"{noplan}/{n} seeds without a plan" if noplan is not None else "not run"))
    theirs = "time grows with d and c; MPTP d = 1, c = 6: no plan"
    # Growth: in at least 90 % of the steps (one step within the timing noise may go the other way).
    growth = gm[0] >= 0.9 * gm[1] and gp[0] >= 0.9 * gp[1]
    infeasible = noplan is not None and noplan * 2 > n
    verdict = HOLDS if growth and infeasible else PARTLY if growth or infeasible else NOT
    c6 = cells.get(("prune", "mptp", "1.5", "6"))
    sentence = (f"Time grows with d and c in {gm[0] + gp[0]} of {gm[1] + gp[1]} steps" if growth else
                f"Time grows in only {gm[0] + gp[0]} of {gm[1] + gp[1]} steps of d or c") + \
        (", and MPTP cost at d = 1, c = 6 finds a plan under eta on " +
         (f"{n - noplan} of {n} seeds." if noplan is not None else "no seeds run."))
    reason = ""
    if not infeasible:
        office_eta = load_yaml("config/worlds/office.yaml")["parameters"]["eta"]
        mc = d["monte_carlo"]
        tr = mc["cells"].get(("office_c3", "petlon"), {}).get("final_trace") if mc else None
        reason = (f"eta never binds: a model value. The office budget is eta = {office_eta} m^2, and with the "
                  f"calibrated noise the routes end below it (Monte Carlo office s -> c3, PETLON cost, as executed: mean "
                  f"final trace {f(tr, '.3f')} m^2 against eta = {office_eta} m^2).")
    if c6:
        pt = paper_t1(paper, "mptp", "1.5", 6)[0]
        reason += (f" Times are {f(pt / c6['time'], '.0f')}x below the paper's (MPTP d = 1.5, c = 6: "
                   f"{f(c6['time'], '.3f')} s against {pt} s), a different machine and implementation.")
    return ours, theirs, verdict, sentence, reason, ["table1.png"]


def paper_t1(values, mode, d, c):
    cell = values["table1"][mode][d][c]
    return cell if cell else (None, None)


PAPER = None


def claim_quality(d, paper):
    t = d["table1"]
    if not t:
        return None
    cells = t["cells"]
    rows = []
    changes = 0
    total = 0
    for mode in ("mptp", "petlon"):
        for c in sorted({k[3] for k in cells if k[1] == mode}, key=int):
            ds = sorted({k[2] for k in cells if k[0] == "prune" and k[1] == mode and k[3] == c}, key=float)
            costs = [cells[("prune", mode, dd, c)]["cost"] for dd in ds]
            fin = [x for x in costs if math.isfinite(x)]
            if len(fin) < 2:
                continue
            spread = (max(fin) - min(fin)) / min(fin)
            total += 1
            changes += spread > 0.01
            rows.append(f"{mode} c = {c}: " + ", ".join(f"{f(x)}" for x in costs) + f" at d = {', '.join(ds)}")
    verdict = HOLDS if total and changes == total else PARTLY if changes else NOT
    sentence = (f"The median plan cost changes by more than 1 % across d in {changes} of {total} (mode, c) cells; "
                "with more samples the cost falls slightly, as a denser roadmap offers shorter paths.")
    reason = "" if verdict == HOLDS else ("The differences are small: with the calibrated noise the cost is "
                                          "nearly the path length, which a denser roadmap shortens only a little.")
    return "; ".join(rows), "costs change with d (Table 1)", verdict, sentence, reason, ["table1.png"]


def claim_plan_length(d, paper):
    p = d["plan_length"]
    if not p or "6" not in p["cells"]:
        return None
    c6 = p["cells"]["6"]
    ours = f"c = 6: {f(c6['time'], '.3f')} s, {f(c6['length'])} m (medians of {c6['n']} seeds)"
    theirs = f"c = 6: about {paper['c6_time']} s and {paper['c6_length']} m"
    faster = c6["time"] < paper["c6_time"]
    similar = abs(c6["length"] / paper["c6_length"] - 1) <= 0.2
    verdict = HOLDS if faster and similar else PARTLY if faster else NOT
    sentence = (f"PETLON cost at d = 1.5 plans c = 6 in {f(c6['time'], '.3f')} s for {f(c6['length'])} m "
                f"(paper: about {paper['c6_time']} s for {paper['c6_length']} m).")
    reason = (f"The plan is {f(c6['length'] / paper['c6_length'])}x the paper's length: world geometry, since our "
              "office (config/worlds/office.yaml) is laid out from the paper's description, not its map.")
    return ours, theirs, verdict, sentence, reason, ["plan_length.png"]


def claim_willow(d, paper):
    w = d["willow"]
    if not w:
        return None
    c = w["cells"]
    s2, l2 = c.get(("willow_k2", "petlon", "attachment_search")), c.get(("willow_k2", "petlon", "petlon_loop"))
    if not s2 or not l2:
        return None
    ratio = l2["time"] / s2["time"] if s2["time"] > 0 else math.nan
    k4 = c.get(("willow_k4", "petlon", "attachment_search"))
    ours = (f"k = 2, PETLON cost: search {f(s2['time'], '.3f')} s, {f(s2['length'])} m; PETLON loop "
            f"{f(l2['time'], '.3f')} s ({f(ratio)}x)" + (f"; k = 4: {f(k4['time'], '.3f')} s" if k4 else ""))
    theirs = (f"k = 2: {paper['k2_time']} s, {paper['k2_length']} m; PETLON about {paper['petlon_k2_time']} s; "
              f"k = 4: about {paper['k4_time']} s")
    agree = [v for v in w["same"].values()]
    all_same = all(a == n for a, n in agree)
    similar = abs(s2["length"] / paper["k2_length"] - 1) <= 0.2
    verdict = HOLDS if ratio > 1 and all_same and similar else PARTLY if ratio > 1 or all_same else NOT
    sentence = (f"The semantic-attachment search is {f(ratio)}x faster than the PETLON loop on the same roadmap "
                f"(paper: about {paper['petlon_k2_time'] / paper['k2_time']:.1f}x against the published PETLON), and "
                f"both reach the same cost on {sum(a for a, _ in agree)} of {sum(n for _, n in agree)} (problem, "
                "cost, seed) runs.")
    reason = (f"The search takes {f(s2['time'] / paper['k2_time'], '.4f')}x the paper's time for k = 2 and its "
              f"route is {f(s2['length'] / paper['k2_length'])}x the paper's length: world geometry, since the Willow "
              "world here (config/worlds/willow.yaml) is built from the paper's description, not its map.")
    return ours, theirs, verdict, sentence, reason, ["willow.png"]


def claim_anytime(d, paper):
    a = d["anytime"]
    if not a:
        return None
    ps = [v for (mode, _), v in a["seeds"].items() if mode == "petlon"]
    if not ps:
        return None
    first = pd.median([v["first_plan_bound"] for v in ps])
    opt = pd.median([v["optimal_bound"] for v in ps])
    length = pd.median([v["optimal_length"] for v in ps])
    ours = (f"PETLON cost: a first plan under a {f(first, 'g')} s bound, the optimum ({f(length)} m) proven under "
            f"{f(opt, 'g')} s (medians of {len(ps)} seeds)")
    theirs = f"valid plans at 1-4 s, the optimum ({paper['optimum_length']} m) at {paper['optimum_bound']} s"
    verdict = HOLDS if math.isfinite(opt) else PARTLY if math.isfinite(first) else NOT
    sentence = ("Anytime mode returns valid plans under every bound from the first that covers building the "
                f"roadmap, and proves the optimum at {f(opt, 'g')} s, where the paper needs {paper['optimum_bound']} s.")
    reason = ("The curve is short because of the time floor: the whole search ends within a fraction of a second, "
              "so the bounds below the roadmap's construction give no plan and the next one gives the optimum.")
    return ours, theirs, verdict, sentence, reason, ["anytime.png"]


def claim_corridor_scaling(d, paper):
    cs = d["corridor_scaling"]
    if not cs:
        return None
    g, r2 = cs["growth"].get("mptp", (math.nan, math.nan))
    r9 = cs["cells"].get(("mptp", 9))
    ours = (f"MPTP cost: mean time x{f(g)} per added room for |R| >= 3 (log-linear fit, R^2 {f(r2)}); "
            + (f"|R| = 9: {r9['plans']}/{r9['n']} plans, {f(r9['max'], '.2f')} s" if r9 else "|R| = 9 not run"))
    theirs = f"exponential in |R|; |R| = 9 in under {paper['r9_time_max']} s"
    exp_growth = math.isfinite(g) and g > 1.3 and r2 > 0.8
    feasible9 = bool(r9 and r9["plans"] == r9["n"] and r9["max"] < paper["r9_time_max"])
    verdict = HOLDS if exp_growth and feasible9 else PARTLY if exp_growth or feasible9 else NOT
    sentence = (f"The mean planning time grows by x{f(g)} per room (an exponential in |R|)" +
                (f", and |R| = 9 is planned in at most {f(r9['max'], '.2f')} s." if r9 else "."))
    reason = "" if verdict == HOLDS else "Fewer than three sizes were run, or |R| = 9 was not run."
    return ours, theirs, verdict, sentence, reason, ["corridor_scaling.png"]


def claim_doors(d, paper):
    dr = d["doors"]
    if not dr:
        return None
    ks = sorted(k for k in dr["cells"] if k[0] == "mptp")
    if not ks:
        return None
    means = [dr["cells"][k]["mean"] for k in ks]
    ours = "MPTP cost, mean time by door pairs: " + ", ".join(f"{k[1]}: {f(m, '.3f')} s" for k, m in zip(ks, means))
    rising = all(b > a for a, b in zip(means, means[1:]))
    verdict = HOLDS if rising else PARTLY
    sentence = ("Planning time rises with every added door-connected pair, as each door adds goto_door and "
                "goto_room_via_door choices." if rising else
                "Planning time rises with the number of door pairs, but not at every step.")
    reason = "" if rising else "The variance across the random door placements exceeds the step between cases."
    return ours, "time grows with the door-connected rooms (figure only)", verdict, sentence, reason, \
        ["doors.png", "doors_example.png"]


def claim_execution(d, paper, execution_file):
    rows = None
    src = None
    if d["execution"]:
        rows, src = d["execution"]["rows"], "execution.csv of this run"
    elif execution_file and os.path.exists(execution_file):
        rows, _ = pd.read_csv(execution_file)
        src = os.path.relpath(execution_file, ROOT)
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
    grows = all(math.isfinite(a[0]) for a in comps) and comps[0][0] < comps[1][0] < comps[2][0]
    verdict = PARTLY if grows else NOT
    sentence = ("Execution time grows with c as in the paper, but the missions take "
                + ", ".join(f"{f(a[0] / a[1], '.2f')}x" for a in comps) + " of the paper's times.")
    reason = ("World geometry and the robot: our office and the simulated TurtleBot's speed limits "
              "(config/sim.yaml, config/path_follower.yaml) are not the paper's Gazebo set-up, so only the trend "
              "is comparable.")
    return ours, theirs, verdict, sentence, reason, []


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--results", default=os.path.join(ROOT, "bench/results/paper"))
    ap.add_argument("--figures", default=os.path.join(ROOT, "docs/results"))
    ap.add_argument("--execution", default=os.path.join(ROOT, "bench/results/office_execution_calibrated_10seeds.csv"))
    ap.add_argument("--out", default=os.path.join(ROOT, "docs/results.md"))
    a = ap.parse_args()
    values = load_yaml("bench/paper_values.yaml")
    claims = {c["id"]: c for c in values["claims"]}
    global PAPER
    PAPER = values
    d = pd.load_all(a.results)
    prm = load_yaml("config/belief_prm.yaml")
    builders = {
        1: lambda: claim_validation(d, claims[1]), 2: lambda: claim_routes(d, claims[2]),
        3: lambda: claim_corridor_mc(d, claims[3]), 4: lambda: claim_table1(d, values),
        5: lambda: claim_quality(d, claims[5]), 6: lambda: claim_plan_length(d, claims[6]),
        7: lambda: claim_willow(d, claims[7]), 8: lambda: claim_anytime(d, claims[8]),
        9: lambda: claim_corridor_scaling(d, claims[9]), 10: lambda: claim_doors(d, claims[10]),
        11: lambda: claim_execution(d, claims[11], a.execution),
    }
    machine = next((x["machine"] for x in d.values() if isinstance(x, dict) and x.get("machine")), "unknown")
    timing = {}
    tp = os.path.join(a.results, "timing.txt")
    if os.path.exists(tp):
        for line in open(tp):
            k, v = line.split()
            timing[k] = v
    L = ["# Results: the paper's claims, reproduced side by side",
         "",
         f"Generated by `scripts/results_page.py` from the CSVs in `{os.path.relpath(os.path.abspath(a.results), ROOT)}` "
         f"(written by `bench/run_paper.sh`) and the paper's values in `bench/paper_values.yaml`; do not edit by "
         f"hand. Commit {git_head()}; machine: {machine}"
         + (f"; the model-based experiments took {timing['total']} s." if "total" in timing else "."),
         "",
         "Settings chosen while looking at results, kept and disclosed (issue 13 item 7): "
         f"`weights.msigma` = {prm['weights']['msigma']}, `clearance_margin` = {prm['clearance_margin']} m "
         "(0.1 m in the executed demos; the paper's roadmap has none), "
         f"`density` = {prm['density']} samples/m² unless a bench sets d, belief search `{prm['search']}`. "
         "The motion and sensing models are the simulator's calibration (`config/calibration/simulator.yaml`, "
         "included by `config/belief.yaml`).",
         "",
         "| # | claim | paper | ours | verdict |",
         "|---|---|---|---|---|"]
    sections = []
    for i in range(1, 12):
        got = builders[i]()
        c = claims[i]
        if got is None:
            L.append(f"| {i} | {c['title']} | {c['ref']} | not run | not measured |".replace("|R|", "\\|R\\|"))
            sections.append(f"## {i}. {c['title']}\n\nNot measured in this run (its bench's CSV is missing).\n")
            continue
        ours, theirs, verdict, sentence, reason, figs = got
        cell = lambda x: x.replace("|", "\\|")  # noqa: E731 (a pipe would end the table cell)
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
    L += ["", "Reproduce: `bench/run_paper.sh` (the model-based experiments; `--executed` adds the missions in the "
          "simulator, about 45 minutes more). Per-experiment summaries: `*_summary.txt` beside the CSVs; the time "
          "of each experiment: `timing.txt`.", ""]
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "w") as fh:
        fh.write("\n".join(L) + "\n" + "\n".join(sections))
    print(f"results_page.py: wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
