#!/usr/bin/env python3
"""Plots and summaries of the paper's experiments (bench/run_paper.sh).

    plot_paper.py RESULTS_DIR FIGURES_DIR

Reads the CSVs in RESULTS_DIR (bench/paper_data.py), writes one PNG per
experiment to FIGURES_DIR and one summary per experiment to
RESULTS_DIR/<experiment>_summary.txt. Experiments whose CSV is missing are
skipped with a note."""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paper_data as pd  # noqa: E402

COLORS = {"mptp": "tab:blue", "petlon": "tab:orange"}
LABELS = {"mptp": "MPTP cost", "petlon": "PETLON cost"}


def fmt(x, spec=".3f"):
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else format(x, spec)


def save(fig, figures, name):
    out = os.path.join(figures, name)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def write(results, name, lines):
    with open(os.path.join(results, name + "_summary.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")


def plot_table1(d, results, figures):
    cells = d["cells"]
    feas = sorted({k[0] for k in cells})
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for mode in ("mptp", "petlon"):
        for dens, ls in (("1", ":"), ("1.5", "--"), ("2", "-")):
            ks = sorted([k for k in cells if k[0] == "prune" and k[1] == mode and k[2] == dens], key=lambda k: int(k[3]))
            if not ks:
                continue
            cs = [int(k[3]) for k in ks]
            axes[0].plot(cs, [cells[k]["time"] for k in ks], ls, marker="o", color=COLORS[mode],
                         label=f"{LABELS[mode]}, d = {dens}")
            axes[1].plot(cs, [cells[k]["cost"] for k in ks], ls, marker="o", color=COLORS[mode],
                         label=f"{LABELS[mode]}, d = {dens}")
    axes[0].set(xlabel="cubicles c", ylabel="time [s], roadmap included (median)", title="Table 1: time")
    axes[1].set(xlabel="cubicles c", ylabel="plan cost (median)", title="Table 1: cost")
    axes[0].legend(fontsize=7)
    save(fig, figures, "table1.png")
    lines = [f"Table 1 (machine: {d['machine']}); medians with IQR, time includes building the roadmap",
             f"{'feasibility':11} {'mode':6} {'d':4} {'c':2} | {'time':>8} {'IQR':>15} | {'cost':>8} {'IQR':>15} | "
             f"{'no plan':>7} {'nodes':>6} {'edges':>6} search"]
    for k in sorted(cells, key=lambda k: (k[0], k[1], float(k[2]), int(k[3]))):
        c = cells[k]
        lines.append(f"{k[0]:11} {k[1]:6} {k[2]:4} {k[3]:2} | {fmt(c['time']):>8} "
                     f"{fmt(c['time_q1']) + '-' + fmt(c['time_q3']):>15} | {fmt(c['cost'], '.2f'):>8} "
                     f"{fmt(c['cost_q1'], '.2f') + '-' + fmt(c['cost_q3'], '.2f'):>15} | "
                     f"{str(c['no_plan']) + '/' + str(c['n']):>7} {c['nodes']:6.0f} {c['edges']:6.0f} {c['search']}")
    write(results, "table1", lines)


def plot_validation(d, results, figures):
    rows = [r for r in d["rows"] if math.isfinite(pd.num(r["ratio"]))]
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.hist([pd.num(r["ratio"]) for r in rows], bins=20, color="tab:gray")
    ax.axvline(3.29, color="tab:red", ls="--", label="paper: 298.84 / 90.89")
    ax.set(xlabel="Euclidean plan re-costed / sigma-Euclidean plan", ylabel="seeds",
           title="Validation, office c3 c4 c6 c9")
    ax.legend(fontsize=8)
    save(fig, figures, "validation.png")
    write(results, "validation", [
        f"Validation (machine: {d['machine']}): {d['with_both']} of {d['n']} seeds with both plans",
        f"median ratio {fmt(d['ratio'], '.3f')} (IQR {fmt(d['ratio_q1'], '.3f')}-{fmt(d['ratio_q3'], '.3f')}, "
        f"max {fmt(d['ratio_max'], '.3f')}); Euclidean plan re-costed {fmt(d['euclid_recost'], '.2f')}, "
        f"sigma-Euclidean plan {fmt(d['sigma_recost'], '.2f')}; same route in {d['same_route']} seeds",
        f"median sum of traces along the route: Euclidean {fmt(d['euclid_sum_trace'], '.3f')}, "
        f"sigma-Euclidean {fmt(d['sigma_sum_trace'], '.3f')}; Euclidean route length {fmt(d['euclid_length'], '.2f')} m"])


def plot_monte_carlo(d, results, figures):
    cells = d["cells"]
    scen = sorted({k[0] for k in cells})
    fig, ax = plt.subplots(figsize=(6, 4))
    w = 0.35
    for i, mode in enumerate(("petlon", "mptp")):
        xs = [j + (i - 0.5) * w for j in range(len(scen))]
        ax.bar(xs, [100 * cells.get((s, mode), {}).get("rate", math.nan) for s in scen], w, color=COLORS[mode],
               label=LABELS[mode])
    ax.set_xticks(range(len(scen)), scen)
    ax.set(ylabel="runs that hit a wall [%]", title="Model-based Monte Carlo")
    ax.legend()
    save(fig, figures, "monte_carlo_rates.png")
    lines = [f"Monte Carlo over {d['files']} seed file(s)",
             f"{'scenario':16} {'mode':6} | {'collisions':>10} {'rate':>6} | {'length':>7} {'final tr':>8}"]
    for k in sorted(cells):
        c = cells[k]
        lines.append(f"{k[0]:16} {k[1]:6} | {str(c['collisions']) + '/' + str(c['runs']):>10} "
                     f"{100 * c['rate']:5.0f}% | {fmt(c['length'], '.2f'):>7} {fmt(c['final_trace'], '.3f'):>8}")
    write(results, "monte_carlo", lines)


def plot_plan_length(d, results, figures):
    fig, ax = plt.subplots(figsize=(5, 4))
    rows = [r for r in d["rows"] if r["plan"] == "1"]
    for c in sorted({r["c"] for r in rows}, key=int):
        rs = [r for r in rows if r["c"] == c]
        ax.scatter([pd.num(r["total_s"]) for r in rs], [pd.num(r["length_m"]) for r in rs], s=12, label=f"c = {c}")
    ax.scatter([7.10], [150], marker="x", color="k", label="paper, c = 6")
    ax.set(xlabel="planning time [s], roadmap included", ylabel="plan length [m]",
           title="Plan length against time, PETLON cost, d = 1.5")
    ax.set_xscale("log")
    ax.legend(fontsize=8)
    save(fig, figures, "plan_length.png")
    lines = [f"Plan length against planning time (machine: {d['machine']})",
             f"{'c':2} | {'time':>8} {'IQR':>15} | {'length':>7} | plans"]
    for c, v in d["cells"].items():
        lines.append(f"{c:2} | {fmt(v['time']):>8} {fmt(v['time_q1']) + '-' + fmt(v['time_q3']):>15} | "
                     f"{fmt(v['length'], '.2f'):>7} | {v['plans']}/{v['n']}")
    write(results, "plan_length", lines)


def mean_by_mode(cells):
    """A figure with the mean time per x of cells keyed (mode, x), one line per cost mode."""
    fig, ax = plt.subplots(figsize=(5, 4))
    for mode in ("mptp", "petlon"):
        ks = sorted([k for k in cells if k[0] == mode], key=lambda k: k[1])
        if ks:
            ax.plot([k[1] for k in ks], [cells[k]["mean"] for k in ks], marker="o", color=COLORS[mode],
                    label=LABELS[mode] + " (mean)")
    return fig, ax


def plot_corridor(d, results, figures):
    fig, ax = mean_by_mode(d["cells"])
    ax.set_yscale("log")
    ax.set(xlabel="rooms to visit |R|", ylabel="time [s], roadmap included", title="Corridor scaling")
    ax.legend()
    save(fig, figures, "corridor_scaling.png")
    lines = [f"Corridor scaling (machine: {d['machine']})",
             f"{'|R|':3} {'mode':6} | {'mean':>8} {'median':>8} {'max':>8} | plans"]
    for k in sorted(d["cells"], key=lambda k: (k[0], k[1])):
        v = d["cells"][k]
        lines.append(f"{k[1]:3} {k[0]:6} | {fmt(v['mean']):>8} {fmt(v['median']):>8} {fmt(v['max']):>8} | "
                     f"{v['plans']}/{v['n']}")
    for mode, (g, r2) in d["growth"].items():
        lines.append(f"{mode}: mean time x{fmt(g, '.2f')} per added room for |R| >= 3 (log-linear fit, R^2 {fmt(r2, '.2f')})")
    write(results, "corridor_scaling", lines)


def plot_doors(d, results, figures):
    fig, ax = mean_by_mode(d["cells"])
    ax.set(xlabel="door-connected room pairs", ylabel="time [s], roadmap included", title="Doors: 7 rooms")
    ax.legend()
    save(fig, figures, "doors.png")
    lines = [f"Doors (machine: {d['machine']})",
             f"{'doors':5} {'mode':6} | {'mean':>8} {'median':>8} {'max':>8} | plans | doors opened (mean)"]
    for k in sorted(d["cells"], key=lambda k: (k[0], k[1])):
        v = d["cells"][k]
        lines.append(f"{k[1]:5} {k[0]:6} | {fmt(v['mean']):>8} {fmt(v['median']):>8} {fmt(v['max']):>8} | "
                     f"{v['plans']}/{v['n']} | {fmt(v['opened'], '.2f')}")
    write(results, "doors", lines)


def plot_willow(d, results, figures):
    cells = d["cells"]
    probs = sorted({k[0] for k in cells})
    fig, ax = plt.subplots(figsize=(5, 4))
    for mode in ("petlon", "mptp"):
        for strat, ls in (("attachment_search", "-"), ("petlon_loop", "--")):
            ys = [cells.get((p, mode, strat), {}).get("time", math.nan) for p in probs]
            ax.plot([int(p.split("_k")[1]) for p in probs], ys, ls, marker="o", color=COLORS[mode],
                    label=f"{LABELS[mode]}, {strat.replace('_', ' ')}")
    ax.set_yscale("log")
    ax.set(xlabel="objects to collect k", ylabel="planning time [s] (median)", title="Willow")
    ax.legend(fontsize=7)
    save(fig, figures, "willow.png")
    lines = [f"Willow (machine: {d['machine']}); planning time, the roadmap built before the clock starts",
             f"{'problem':10} {'mode':6} {'strategy':17} | {'time':>8} {'cost':>8} {'length':>7} {'rounds':>6} | plans"]
    for k in sorted(cells):
        v = cells[k]
        lines.append(f"{k[0]:10} {k[1]:6} {k[2]:17} | {fmt(v['time']):>8} {fmt(v['cost'], '.2f'):>8} "
                     f"{fmt(v['length'], '.2f'):>7} {fmt(v['rounds'], '.0f'):>6} | {v['plans']}/{v['n']}")
    for k, (a, n) in sorted(d["same"].items()):
        lines.append(f"{k[0]} {k[1]}: the loop and the search agree on the cost in {a} of {n} seeds")
    write(results, "willow", lines)


def plot_anytime(d, results, figures):
    fig, ax = plt.subplots(figsize=(5, 4))
    for mode in ("petlon", "mptp"):
        ks = sorted([k for k in d["cells"] if k[0] == mode], key=lambda k: k[1])
        if ks:
            ax.plot([k[1] for k in ks], [d["cells"][k]["length"] for k in ks], marker="o", color=COLORS[mode],
                    label=LABELS[mode])
    ax.axhline(78.63, color="k", ls=":", label="paper's optimum (78.63 m at 4 s)")
    ax.set_xscale("log")
    ax.set(xlabel="time bound [s], roadmap included", ylabel="plan length [m] (median)",
           title="Anytime, Willow k = 3")
    ax.legend(fontsize=8)
    save(fig, figures, "anytime.png")
    lines = [f"Anytime (machine: {d['machine']})",
             f"{'mode':6} {'bound':>6} | {'cost':>8} {'length':>7} | plans optimal"]
    for k in sorted(d["cells"]):
        v = d["cells"][k]
        lines.append(f"{k[0]:6} {k[1]:6.2f} | {fmt(v['cost'], '.2f'):>8} {fmt(v['length'], '.2f'):>7} | "
                     f"{v['plans']}/{v['n']} {v['optimal']}/{v['n']}")
    write(results, "anytime", lines)


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 3
    results, figures = sys.argv[1], sys.argv[2]
    os.makedirs(figures, exist_ok=True)
    data = pd.load_all(results)
    plots = {"table1": plot_table1, "validation": plot_validation, "monte_carlo": plot_monte_carlo,
             "plan_length": plot_plan_length, "corridor_scaling": plot_corridor, "doors": plot_doors,
             "willow": plot_willow, "anytime": plot_anytime}
    for name, fn in plots.items():
        if data[name] is None:
            print(f"plot_paper.py: no data for {name} in {results}; skipped")
            continue
        fn(data[name], results, figures)
        print(f"plot_paper.py: {name}: {os.path.join(results, name + '_summary.txt')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
