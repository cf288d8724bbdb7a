"""Speed against accuracy (issue 7): formulations x l0 x dt x linear-solver tolerance on the validation
cases, one mps run per point, with OMP_NUM_THREADS=1.

Cases and their error (what is compared is that of cases/dam_break_2d/study.py and dam_break_metrics.py):
  dam_break    RMS of the smoothed p* at P against Buchner (2002) P1 over t* in [2.4, 7.3] (case.json)
  surge_front  RMS relative error of the front Z(T) against Koshizuka & Oka (1996), T in [0.5, 3.1]
  hydrostatic  |mean floor pressure over the last 0.5 s / (rho g H) - 1| (cases/hydrostatic)
l0 is given for the dam break; the surge front runs at l0 x 0.00365 / 0.012 (study.py's scaling), the
hydrostatic tank (same depth, 0.6 m) at the same l0. dt = C l0 / U, U = sqrt(2 g 0.6 m) (the dam break's
free-fall speed) in every case, so dt / l0 and the acoustic number of paper-wc do not change with the case.
The Courant numbers C are --courant-factors x that of the preset's own dt at l0 = 0.012 m (the case's dt
without a preset), and 0.9 x the largest stable C of --stability-csv (tests/benchmarks/stability_limits.py)
where it lists the formulation and l0. A run that stops (past the limit) is a row with its status and no
error. Tolerances apply to the implicit formulations; an EOS one runs once.
Formulations are stability_limits.py's: the presets, case-pnd (each case file's own solver: pnd, gradient
pmin, kernel 3, collision in the dam break and surge front) and divergence (paper-divergence with the PPE
of eq. 27 in place of eq. 28).

CPU time (cpu_s, what is plotted) is the mps process's user + system time (getrusage of the child); its
summary.json wall_time_s is kept as wall_s. The runs are single-threaded, so on an idle machine the two
agree; on a loaded one wall_s also counts the time spent waiting for a core and varies run to run.
Writes into OUT: tradeoff.csv (one row per run; --append keeps earlier rows and skips runs already
there), tradeoff.png (error against CPU time, a panel per case, Pareto front drawn),
recommendation.md (per accuracy target, the cheapest run that meets it; also printed).

usage: /usr/bin/pvpython tests/benchmarks/tradeoff_study.py [--mps build/bin/mps] [--out results/tradeoff]
       [--formulations paper-original,...] [--l0 0.04,0.03,0.024] [--cases dam_break,surge_front,hydrostatic]
       [--courant-factors 1.5,1,0.5] [--tolerances 1e-8,1e-5] [--quick] [--append]
       [--set solver.linear_solver.preconditioner=two_level_aggregation ...]
"""
import argparse
import csv
import json
import math
import os
import resource
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
for folder in (HERE, os.path.join(ROOT, "cases"), os.path.join(ROOT, "cases", "dam_break_2d"),
               os.path.join(ROOT, "tests", "integration")):
    sys.path.insert(0, folder)
import dam_break_metrics as metrics  # noqa: E402
import study  # noqa: E402  (cases/dam_break_2d/study.py: probe_series, surge_front, REVIEW_DT)
from run_case import probe_history, time_average  # noqa: E402
from stability_limits import FORMULATIONS  # noqa: E402

U = math.sqrt(2.0 * study.G * study.H)
CASES = {  # name -> (case file, l0 per dam-break l0, time.end [s], error's name)
    "dam_break": (os.path.join(ROOT, "cases", "dam_break_2d", "case.json"), 1.0, 7.5 * math.sqrt(study.H / study.G),
                  "RMS smoothed p* error at P"),
    "surge_front": (os.path.join(ROOT, "cases", "surge_front_2d", "case.json"), 0.00365 / study.PAPER_L0, 0.3,
                    "front RMS relative error"),
    "hydrostatic": (os.path.join(ROOT, "cases", "hydrostatic", "case.json"), 1.0, 1.0,
                    "floor pressure relative error"),
}
# Error targets of the recommendation: from what the coarse levels reach to what they do not.
TARGETS = {"dam_break": [0.35, 0.3, 0.25, 0.2], "surge_front": [0.12, 0.1, 0.09, 0.05],
           "hydrostatic": [0.05, 0.01, 0.002, 0.001]}
COLUMNS = ["formulation", "l0", "courant", "dt", "tolerance", "case", "case_l0", "error", "cpu_s", "wall_s",
           "particle_steps_per_second", "particles", "steps", "solver_iterations_mean", "status"]


def parse_arguments():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--mps", default="build/bin/mps")
    p.add_argument("--out", default="results/tradeoff")
    p.add_argument("--formulations", default="paper-original,paper-divergence,paper-wc,case-pnd,divergence",
                   help="names of: " + ", ".join(FORMULATIONS))
    p.add_argument("--l0", default="0.04,0.03,0.024", help="dam-break spacings [m]")
    p.add_argument("--cases", default=",".join(CASES))
    p.add_argument("--courant-factors", default="1.5,1,0.5", help="multiples of the reference Courant number")
    p.add_argument("--tolerances", default="1e-8,1e-5", help="linear-solver tolerances (implicit formulations)")
    p.add_argument("--stability-csv", default="results/stability/stability_limits.csv",
                   help="stability_limits.py's limits; adds a run at 0.9 x the limit (none: off)")
    p.add_argument("--quick", action="store_true",
                   help="tiny grid (6 runs): two formulations, l0 0.04, one dt and tolerance")
    p.add_argument("--append", action="store_true", help="keep OUT/tradeoff.csv's rows; skip runs already in it")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="an override passed on to every run (mps run --set), e.g. the linear solver")
    a = p.parse_args()
    if a.quick:
        a.formulations, a.l0, a.courant_factors, a.tolerances = "paper-original,paper-wc", "0.04", "1", "1e-5"
        a.stability_csv = "none"
    for name in a.formulations.split(","):
        if name not in FORMULATIONS:
            sys.exit(f"--formulations: {name!r} is not one of {', '.join(FORMULATIONS)}")
    for name in a.cases.split(","):
        if name not in CASES:
            sys.exit(f"--cases: {name!r} is not one of {', '.join(CASES)}")
    return a


def reference_courant(mps, name):
    """The Courant number of the review's dt of the preset at l0 = 0.012 m (of the case's dt without a preset)."""
    preset = FORMULATIONS[name][0]
    if preset:
        return study.REVIEW_DT[preset] * U / study.PAPER_L0
    with open(CASES["dam_break"][0]) as f:
        spec = json.load(f)
    return spec["time"]["dt"] * U / spec["l0"]


def limit_courant(name, l0, limits):
    """0.9 x the largest stable C listed for the formulation at l0 (within 10 %), or None."""
    listed = [r for r in limits if r["formulation"] == name and abs(float(r["l0"]) / l0 - 1) < 0.1
              and float(r["largest_stable_courant"]) > 0]
    return 0.9 * float(listed[0]["largest_stable_courant"]) if listed else None


def implicit(mps, name):
    """False for an EOS formulation (no linear solve, so the tolerance does not matter)."""
    preset, settings = FORMULATIONS[name]
    pressures = [s.split("=", 1)[1] for s in settings if s.startswith("solver.pressure=")]
    if pressures:
        return pressures[-1] != "eos"
    if preset:
        listing = json.loads(subprocess.run([mps, "list", "--json"], check=True, capture_output=True,
                                            text=True).stdout)
        return listing["preset"][preset]["patch"]["solver"].get("pressure") != "eos"
    return True


def mps_command(a, name, case, l0, dt, tolerance):
    preset, settings = FORMULATIONS[name]
    path, _, end, _ = CASES[case]
    line = [a.mps, "run", path, "--quiet", "--set", f"l0={l0}", "--set", f"time.dt={dt}", "--set", f"time.end={end}"]
    if case == "surge_front":  # its frames give the front; only the particle type is read
        line += ["--set", 'output.fields=["type"]']
    else:  # probes only: one frame at the end
        line += ["--set", f"time.output_interval={end}", "--set", 'output.fields=["type"]']
    if preset:
        line += ["--preset", preset]
    line += [x for s in settings for x in ("--set", s)]
    if tolerance is not None:
        line += ["--set", f"solver.linear_solver.tolerance={tolerance}"]
    return line + [x for s in a.set for x in ("--set", s)]


def case_error(case, out, l0):
    """The case's error (see the module's docstring) from what the run wrote."""
    if case == "dam_break":
        tstar, pstar = study.probe_series(out, "P")
        buchner = metrics.read_reference(metrics.BUCHNER_P1)
        return metrics.pressure_metrics(tstar, pstar, buchner)["rms_error_smoothed_pstar"]
    if case == "surge_front":
        koshizuka = metrics.read_reference(metrics.KOSHIZUKA_OKA_FRONT)
        return metrics.front_metrics(*study.surge_front(out, l0), koshizuka)["front_rms_relative_error"]
    with open(CASES["hydrostatic"][0]) as f:
        spec = json.load(f)
    box = spec["geometry"]["fluid_boxes"][0]
    expected = spec["physics"]["density"] * abs(spec["physics"]["gravity"][1]) * (box["max"][1] - box["min"][1])
    times, bottom = probe_history(out, "bottom")
    return abs(time_average(times, bottom, CASES["hydrostatic"][2] - 0.5) / expected - 1.0)


def measure(a, name, case, l0, courant, tolerance):
    """One run: a CSV row."""
    case_l0 = l0 * CASES[case][1]
    dt = courant * case_l0 / U
    row = {"formulation": name, "l0": l0, "courant": round(courant, 4), "dt": f"{dt:.6g}",
           "tolerance": tolerance_text(tolerance), "case": case, "case_l0": f"{case_l0:.5g}"}
    with tempfile.TemporaryDirectory() as out:
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        done = subprocess.run(mps_command(a, name, case, case_l0, dt, tolerance) + ["--out", out],
                              capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        if done.returncode == 2:
            sys.exit(f"{name} {case}: mps refused the case: {done.stderr.strip()}")
        if not os.path.exists(os.path.join(out, "summary.json")):
            sys.exit(f"{name} {case}: mps exited {done.returncode} without a summary: {done.stderr.strip()[-300:]}")
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
        error = case_error(case, out, case_l0) if s["status"] == "completed" else math.nan
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    row.update({"error": f"{error:.5g}", "cpu_s": round(cpu, 3), "wall_s": round(s["wall_time_s"], 3),
                "particle_steps_per_second": f"{s['particle_steps_per_second']:.4g}",
                "particles": s["particles"]["total"], "steps": s["steps"],
                "solver_iterations_mean": (s.get("solver_iterations") or {}).get("mean", "-"),
                "status": s["status"]})
    return row


def grid(a):
    """(formulation, case, l0, C, tolerance) of every run, cheapest first within a formulation."""
    limits = []
    if os.path.exists(a.stability_csv):
        with open(a.stability_csv) as f:
            limits = list(csv.DictReader(f))
    points = []
    for name in a.formulations.split(","):
        tolerances = [float(t) for t in a.tolerances.split(",")] if implicit(a.mps, name) else [None]
        reference = reference_courant(a.mps, name)
        for l0 in (float(v) for v in a.l0.split(",")):
            courants = [reference * float(c) for c in a.courant_factors.split(",") if c]
            limit = limit_courant(name, l0, limits)
            if limit is not None and all(abs(limit / c - 1) > 0.01 for c in courants):
                courants.append(limit)
            print(f"[trade] {name} l0={l0}: C = {', '.join(f'{c:.3f}' for c in courants)} (preset C {reference:.3f}"
                  f"{'' if limit is None else f', 0.9 x stability limit {limit:.3f}'})", file=sys.stderr)
            points += [(name, case, l0, c, t) for c in courants for case in a.cases.split(",") for t in tolerances]
    return points


def tolerance_text(tolerance):
    return "-" if tolerance is None else f"{tolerance:g}"


def key(row):
    return (row["formulation"], float(row["l0"]), float(row["courant"]), str(row["tolerance"]), row["case"])


def pareto(rows):
    """Rows no other row beats in both CPU time and error, by CPU time."""
    front, best = [], math.inf
    for r in sorted(rows, key=lambda r: (float(r["cpu_s"]), float(r["error"]))):
        if float(r["error"]) < best:
            front.append(r)
            best = float(r["error"])
    return front


def label(r):
    tolerance = "" if r["tolerance"] == "-" else f", tol {float(r['tolerance']):g}"
    return f"{r['formulation']}, l0 {float(r['l0']):g}, C {float(r['courant']):.2f}{tolerance}"


def plot(rows, cases, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure, axes = plt.subplots(1, len(cases), figsize=(5.5 * len(cases), 5.4), squeeze=False)
    names = list(dict.fromkeys(r["formulation"] for r in rows))
    markers = {0.04: "o", 0.03: "s", 0.024: "^"}
    for ax, case in zip(axes[0], cases):
        mine = [r for r in rows if r["case"] == case and math.isfinite(float(r["error"]))]
        for k, name in enumerate(names):
            for r in (r for r in mine if r["formulation"] == name):
                ax.plot(float(r["cpu_s"]), float(r["error"]), markers.get(float(r["l0"]), "D"), color=f"C{k}",
                        mfc="none" if r["tolerance"] not in ("-", "1e-08") else None)
        front = pareto(mine)
        ax.step([float(r["cpu_s"]) for r in front], [float(r["error"]) for r in front], "k--", where="post", lw=1)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("CPU time of the run [s] (1 thread, user + system)")
        ax.set_ylabel(CASES[case][3])
        ax.set_title(case)
        ax.grid(alpha=0.3, which="both")
    keys = [plt.Line2D([], [], ls="", marker="o", color=f"C{k}", label=name) for k, name in enumerate(names)]
    keys += [plt.Line2D([], [], ls="", marker=m, color="gray", label=f"dam-break l0 {l0}") for l0, m in markers.items()]
    keys += [plt.Line2D([], [], ls="", marker="o", color="gray", mfc="none",
                        label="tolerance 1e-5 (filled: 1e-8, EOS)"),
             plt.Line2D([], [], ls="--", color="k", label="Pareto front")]
    figure.legend(handles=keys, loc="lower center", ncol=5, fontsize=8)
    figure.tight_layout(rect=(0, 0.12, 1, 1))
    figure.savefig(path, dpi=100)
    plt.close(figure)


def recommendation(rows, cases):
    """Markdown: per case and target, the cheapest run meeting it."""
    lines = []
    for case in cases:
        mine = [r for r in rows if r["case"] == case and math.isfinite(float(r["error"]))]
        if not mine:
            continue
        best = min(mine, key=lambda r: float(r["error"]))
        lines += [f"**{case}** ({CASES[case][3]}; best reached {float(best['error']):.3g} by {label(best)}, "
                  f"{float(best['cpu_s']):.1f} CPU s)", "", "| target | cheapest run meeting it | error | CPU s |",
                  "|---|---|---|---|"]
        for target in TARGETS[case]:
            meeting = [r for r in mine if float(r["error"]) <= target]
            if meeting:
                r = min(meeting, key=lambda r: float(r["cpu_s"]))
                lines.append(f"| {target:g} | {label(r)} | {float(r['error']):.3g} | {float(r['cpu_s']):.1f} |")
            else:
                lines.append(f"| {target:g} | none of these runs | | |")
        lines.append("")
    return "\n".join(lines)


def main():
    a = parse_arguments()
    os.makedirs(a.out, exist_ok=True)
    path = os.path.join(a.out, "tradeoff.csv")
    rows = []
    if a.append and os.path.exists(path):
        with open(path) as f:
            rows = list(csv.DictReader(f))
    done = {key(r) for r in rows}
    todo = [p for p in grid(a) if key({"formulation": p[0], "case": p[1], "l0": p[2], "courant": round(p[3], 4),
                                       "tolerance": tolerance_text(p[4])}) not in done]
    started = time.time()
    for k, (name, case, l0, courant, tolerance) in enumerate(todo, 1):
        row = measure(a, name, case, l0, courant, tolerance)
        rows.append(row)
        with open(path, "w", newline="") as f:  # rewritten after every run: an interrupted study keeps its rows
            writer = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
            writer.writeheader()
            writer.writerows(rows)
        print(f"[{time.time() - started:6.0f} s] {k}/{len(todo)} {case}: {label(row)}: {row['status']}, "
              f"error {row['error']}, {row['cpu_s']} s", file=sys.stderr, flush=True)
    cases = [c for c in CASES if any(r["case"] == c for r in rows)]
    plot(rows, cases, os.path.join(a.out, "tradeoff.png"))
    text = recommendation(rows, cases)
    with open(os.path.join(a.out, "recommendation.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
