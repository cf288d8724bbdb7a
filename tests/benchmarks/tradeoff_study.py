"""Speed against accuracy (issues 7 and 26): formulations x l0 x dt x linear-solver tolerance on the validation
cases, one mps run per point, with OMP_NUM_THREADS=1.

Cases and their error (what is compared is that of cases/dam_break_2d/study.py and dam_break_metrics.py):
  dam_break    against the converged 2D solution (issue 26: the mean of TrixiParticles' WCSPH and EDAC at
               H/400) at the four right-wall sensors S6, S30, S60, S160 (case.json's 8.4 mm faces): the
               error is the largest |plateau relative error| over the four (plateau: mean of the 0.1-t*
               moving average over t* 3.5-5.5); each sensor's plateau error, the mean over the four of the
               RMS of the moving average against the reference's (t* 2-7) and the front's RMS relative error
               against the H/400 runs' front are recorded beside it. A run that does not complete to
               t* 7.5 has no error (its status is in the row).
  surge_front  RMS relative error of the front Z(T) against Koshizuka & Oka (1996), T in [0.5, 3.1]
  hydrostatic  |mean floor pressure over the last 0.5 s / (rho g H) - 1| (cases/hydrostatic)
l0 is given for the dam break; the surge front runs at l0 x 0.00365 / 0.012 (study.py's scaling), the
hydrostatic tank (same depth, 0.6 m) at the same l0. dt = C l0 / U, U = sqrt(2 g 0.6 m) (the dam break's
free-fall speed) in every case, so dt / l0 and the acoustic number of paper-wc do not change with the case.
The Courant numbers C are --courant-factors x that of the preset's own dt at l0 = 0.012 m (study.REVIEW_DT;
the case's dt without a preset), and 0.9 x the largest stable C of --stability-csv
(tests/benchmarks/stability_limits.py) where it lists the formulation and l0. A C above that largest stable C
is skipped as beyond the limit (listed in recommendation.md; --beyond-limit runs it anyway). A run that
stops is a row with its status and no error. Tolerances apply to the implicit formulations; an EOS one runs once.
Formulations: the four presets of study.py (paper-original, paper-divergence, paper-wc, accurate, the
default) and stability_limits.py's others: case-pnd (each case file's own solver: pnd, gradient pmin,
kernel 3, collision in the dam break and surge front) and divergence (paper-divergence with the PPE of eq. 27
in place of eq. 28).

CPU time (cpu_s, what is plotted) is the mps process's user + system time (getrusage of the child); its
summary.json wall_time_s is kept as wall_s. The runs are single-threaded, so on an idle machine the two
agree; on a loaded one wall_s also counts the time spent waiting for a core and varies run to run.
Writes into OUT: tradeoff.csv (one row per run; --append keeps earlier rows and skips runs already
there), tradeoff.png (error against CPU time, a panel per case, one marker per formulation, l0 written by
each point, the Pareto front and the targets drawn), recommendation.md (per accuracy target, the cheapest
run that meets it; the dam break's runs; the C skipped as beyond the stability limit; also printed).

usage: /usr/bin/pvpython tests/benchmarks/tradeoff_study.py [--mps build/bin/mps] [--out results/tradeoff]
       [--formulations paper-original,...] [--l0 0.04,0.024,0.012] [--cases dam_break,surge_front,hydrostatic]
       [--courant-factors 1,0.5] [--tolerances 1e-8] [--quick] [--append] [--beyond-limit]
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

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
for folder in (HERE, os.path.join(ROOT, "cases"), os.path.join(ROOT, "cases", "dam_break_2d"),
               os.path.join(ROOT, "tests", "integration")):
    sys.path.insert(0, folder)
import dam_break_metrics as metrics  # noqa: E402
import study  # noqa: E402  (cases/dam_break_2d/study.py: probe_series, surge_front, REVIEW_DT)
from run_case import probe_history, time_average  # noqa: E402
import stability_limits  # noqa: E402

# stability_limits.py's formulations and every preset of the dam-break study (accurate is not in the former).
FORMULATIONS = {**stability_limits.FORMULATIONS, **{p: (p, []) for p in study.PRESETS}}

U = math.sqrt(2.0 * study.G * study.H)
CASES = {  # name -> (case file, l0 per dam-break l0, time.end [s], error's name)
    "dam_break": (os.path.join(ROOT, "cases", "dam_break_2d", "case.json"), 1.0, 7.5 * math.sqrt(study.H / study.G),
                  "largest |plateau error| of S6-S160 vs H/400"),
    "surge_front": (os.path.join(ROOT, "cases", "surge_front_2d", "case.json"), 0.00365 / study.PAPER_L0, 0.3,
                    "front RMS relative error"),
    "hydrostatic": (os.path.join(ROOT, "cases", "hydrostatic", "case.json"), 1.0, 1.0,
                    "floor pressure relative error"),
}
# Error targets of the recommendation: from what the coarse levels reach to what they do not.
TARGETS = {"dam_break": [0.2, 0.1, 0.05], "surge_front": [0.12, 0.1, 0.09, 0.05],
           "hydrostatic": [0.05, 0.01, 0.002, 0.001]}
# The dam break's readings beside its error (blank in the other cases).
SENSOR_COLUMNS = [f"{sensor}_plateau_error" for sensor in metrics.SENSORS]
DAM_BREAK_COLUMNS = SENSOR_COLUMNS + ["rms_mean_pstar", "front_rms", "simulated_tstar"]
COLUMNS = (["formulation", "l0", "courant", "dt", "tolerance", "case", "case_l0", "error"] + DAM_BREAK_COLUMNS
           + ["cpu_s", "wall_s", "particle_steps_per_second", "particles", "steps", "solver_iterations_mean",
              "status"])


def parse_arguments():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--mps", default="build/bin/mps")
    p.add_argument("--out", default="results/tradeoff")
    p.add_argument("--formulations", default=",".join(study.PRESETS), help="names of: " + ", ".join(FORMULATIONS))
    p.add_argument("--l0", default="0.04,0.024,0.012", help="dam-break spacings [m]")
    p.add_argument("--cases", default=",".join(CASES))
    p.add_argument("--courant-factors", default="1,0.5",
                   help="multiples of the preset's Courant number (its REVIEW_DT at l0 0.012)")
    p.add_argument("--tolerances", default="1e-8", help="linear-solver tolerances (implicit formulations)")
    p.add_argument("--stability-csv", default="results/stability/stability_limits.csv",
                   help="stability_limits.py's limits; adds a run at 0.9 x the limit and skips C above it (none: off)")
    p.add_argument("--beyond-limit", action="store_true",
                   help="also run the C above the largest stable C of --stability-csv (skipped by default)")
    p.add_argument("--quick", action="store_true",
                   help="tiny grid (6 runs): two formulations, l0 0.04, one dt and tolerance")
    p.add_argument("--append", action="store_true", help="keep OUT/tradeoff.csv's rows; skip runs already in it")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="an override passed on to every run (mps run --set), e.g. the linear solver")
    a = p.parse_args()
    if a.quick:
        a.formulations, a.l0, a.courant_factors, a.tolerances = "paper-original,paper-wc", "0.04", "1", "1e-8"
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


def stable_courant(name, l0, limits):
    """The largest stable C listed for the formulation at l0 (within 10 %), or None."""
    listed = [r for r in limits if r["formulation"] == name and abs(float(r["l0"]) / l0 - 1) < 0.1
              and float(r["largest_stable_courant"]) > 0]
    return float(listed[0]["largest_stable_courant"]) if listed else None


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
    elif case == "dam_break":  # the sensors are probes; the front is read from frames at study.py's interval
        line += ["--set", f"time.output_interval={study.FRAME_INTERVAL_S}", "--set", 'output.fields=["type"]']
    else:  # probes only: one frame at the end
        line += ["--set", f"time.output_interval={end}", "--set", 'output.fields=["type"]']
    if preset:
        line += ["--preset", preset]
    line += [x for s in settings for x in ("--set", s)]
    if tolerance is not None:
        line += ["--set", f"solver.linear_solver.tolerance={tolerance}"]
    return line + [x for s in a.set for x in ("--set", s)]


_CONVERGED = {}


def converged():
    """dam_break_metrics.converged_reference(), read once."""
    if not _CONVERGED:
        _CONVERGED.update(metrics.converged_reference())
    return _CONVERGED


def dam_break_readings(out, l0):
    """The dam break against the converged reference, as study.py reads it: {sensor: sensor_metrics} and the
    front's converged_front_metrics."""
    reference = converged()
    sensors = {sensor: metrics.sensor_metrics(*study.probe_series(out, f"{sensor}_sensor"), reference[sensor])
               for sensor in metrics.SENSORS}
    return sensors, metrics.converged_front_metrics(*study.dam_break_front(out, l0), reference["front"])


def case_error(case, out, l0):
    """The case's error (see the module's docstring) from what the run wrote, and the dam break's other
    readings (DAM_BREAK_COLUMNS; empty for the other cases). NaN error: a dam break short of t* 7.5."""
    if case == "dam_break":
        sensors, front = dam_break_readings(out, l0)
        extra = {f"{k}_plateau_error": f"{m['plateau_relative_error']:.5g}" for k, m in sensors.items()}
        extra["rms_mean_pstar"] = f"{np.mean([m['rms_pstar'] for m in sensors.values()]):.5g}"
        extra["front_rms"] = f"{front['front_converged_rms_relative_error']:.5g}"
        complete = all(m["complete"] for m in sensors.values())
        error = max(abs(m["plateau_relative_error"]) for m in sensors.values()) if complete else math.nan
        return error, extra
    if case == "surge_front":
        koshizuka = metrics.read_reference(metrics.KOSHIZUKA_OKA_FRONT)
        return metrics.front_metrics(*study.surge_front(out, l0), koshizuka)["front_rms_relative_error"], {}
    with open(CASES["hydrostatic"][0]) as f:
        spec = json.load(f)
    box = spec["geometry"]["fluid_boxes"][0]
    expected = spec["physics"]["density"] * abs(spec["physics"]["gravity"][1]) * (box["max"][1] - box["min"][1])
    times, bottom = probe_history(out, "bottom")
    return abs(time_average(times, bottom, CASES["hydrostatic"][2] - 0.5) / expected - 1.0), {}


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
        error, extra = math.nan, {}
        if s["status"] == "completed":
            error, extra = case_error(case, out, case_l0)
        elif case == "dam_break":  # the sensors' readings until it stopped, no error
            try:
                extra = case_error(case, out, case_l0)[1]
            except (ValueError, IndexError):  # too short a history to read
                extra = {}
        if case == "dam_break":
            extra["simulated_tstar"] = f"{s['simulated_time_s'] * math.sqrt(study.G / study.H):.3f}"
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    row.update({c: "" for c in DAM_BREAK_COLUMNS})
    row.update(extra)
    row.update({"error": f"{error:.5g}", "cpu_s": round(cpu, 3), "wall_s": round(s["wall_time_s"], 3),
                "particle_steps_per_second": f"{s['particle_steps_per_second']:.4g}",
                "particles": s["particles"]["total"], "steps": s["steps"],
                "solver_iterations_mean": (s.get("solver_iterations") or {}).get("mean", "-"),
                "status": s["status"]})
    return row


def grid(a):
    """(formulation, case, l0, C, tolerance) of every run, coarse l0 first (an interrupted grid keeps whole
    levels), and the skipped (formulation, l0, C, largest stable C) beyond the stability limit."""
    limits = []
    if os.path.exists(a.stability_csv):
        with open(a.stability_csv) as f:
            limits = list(csv.DictReader(f))
    points, skipped = [], []
    for l0 in (float(v) for v in a.l0.split(",")):
        for name in a.formulations.split(","):
            tolerances = [float(t) for t in a.tolerances.split(",")] if implicit(a.mps, name) else [None]
            reference = reference_courant(a.mps, name)
            courants = [reference * float(c) for c in a.courant_factors.split(",") if c]
            stable = stable_courant(name, l0, limits)
            if stable is not None:
                beyond = [c for c in courants if c > stable * (1 + 1e-6)]
                skipped += [(name, l0, c, stable) for c in beyond]
                if not a.beyond_limit:
                    courants = [c for c in courants if c not in beyond]
                if all(abs(0.9 * stable / c - 1) > 0.01 for c in courants):
                    courants.append(0.9 * stable)
            courants.sort(reverse=True)  # cheapest first
            notes = f"preset C {reference:.3f}"
            if stable is not None:
                notes += f"; largest stable C {stable:.3f}, 0.9 x it {0.9 * stable:.3f}"
                notes += "".join(f"; C {c:.3f} beyond it, {'run anyway' if a.beyond_limit else 'skipped'}"
                                 for n, l, c, _ in skipped if (n, l) == (name, l0))
            print(f"[trade] {name} l0={l0}: C = {', '.join(f'{c:.3f}' for c in courants)} ({notes})", file=sys.stderr)
            points += [(name, case, l0, c, t) for c in courants for case in a.cases.split(",") for t in tolerances]
    return points, skipped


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


MARKERS = "osD^vP*Xh<>"


def plot(rows, cases, path):
    """Error against CPU time, a panel per case: a marker (and colour) per formulation, l0 written by each
    point, filled at the preset's C, open at other C; the Pareto front; the targets as horizontal lines."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure, axes = plt.subplots(1, len(cases), figsize=(6.5 * len(cases), 5.8), squeeze=False)
    names = list(dict.fromkeys(r["formulation"] for r in rows))
    for ax, case in zip(axes[0], cases):
        mine = [r for r in rows if r["case"] == case and math.isfinite(float(r["error"]))]
        for k, name in enumerate(names):
            ours = [r for r in mine if r["formulation"] == name]
            preset_c = [r for r in ours if abs(float(r["courant"]) / preset_courant(r) - 1) < 0.01]
            other_c = [r for r in ours if r not in preset_c]
            for group, face in ((preset_c, f"C{k}"), (other_c, "none")):
                ax.plot([float(r["cpu_s"]) for r in group], [float(r["error"]) for r in group], ls="",
                        marker=MARKERS[k % len(MARKERS)], color=f"C{k}", mfc=face, ms=7)
            for r in ours:
                ax.annotate(f"{float(r['l0']):g}", (float(r["cpu_s"]), float(r["error"])), fontsize=6.5,
                            xytext=(4, 3), textcoords="offset points", color=f"C{k}")
        front = pareto(mine)
        ax.step([float(r["cpu_s"]) for r in front], [float(r["error"]) for r in front], "k--", where="post", lw=1)
        for target in TARGETS[case]:
            ax.axhline(target, color="gray", lw=0.8, ls=":")
            ax.annotate(f"target {target:g}", (0.005, target), xycoords=("axes fraction", "data"), fontsize=7,
                        color="gray", va="bottom")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("CPU time of the run [s] (1 thread, user + system)")
        ax.set_ylabel(CASES[case][3])
        ax.set_title(case + (" (converged reference: TrixiParticles H/400)" if case == "dam_break" else ""))
        ax.grid(alpha=0.3, which="both")
    keys = [plt.Line2D([], [], ls="", marker=MARKERS[k % len(MARKERS)], color=f"C{k}", label=name)
            for k, name in enumerate(names)]
    keys += [plt.Line2D([], [], ls="", marker="o", color="gray", label="preset's C (numbers: l0 [m])"),
             plt.Line2D([], [], ls="", marker="o", color="gray", mfc="none",
                        label="other C (0.5 x, 0.9 x stability limit)"),
             plt.Line2D([], [], ls="--", color="k", label="Pareto front"),
             plt.Line2D([], [], ls=":", color="gray", label="targets")]
    figure.legend(handles=keys, loc="lower center", ncol=4, fontsize=8)
    figure.tight_layout(rect=(0, 0.13, 1, 1))
    figure.savefig(path, dpi=100)
    plt.close(figure)


def preset_courant(row):
    """The Courant number of the row's formulation at its preset's dt (reference_courant without mps)."""
    preset = FORMULATIONS[row["formulation"]][0]
    return study.REVIEW_DT[preset] * U / study.PAPER_L0 if preset in study.REVIEW_DT else math.nan


def percent(value):
    try:
        v = float(value)
    except ValueError:
        return ""
    return f"{100 * v:+.1f} %" if math.isfinite(v) else ""


def dam_break_cells(r):
    """Each sensor's plateau error, the mean RMS and the front RMS of a dam-break row."""
    cells = [percent(r[c]) for c in SENSOR_COLUMNS]
    rms = r["rms_mean_pstar"]
    cells.append(f"{float(rms):.3f}" if rms not in ("", "nan") else "")
    cells.append(percent(r["front_rms"]).lstrip("+"))
    return cells


def recommendation(rows, cases, skipped=(), beyond_limit=False):
    """Markdown: per case and target, the cheapest run meeting it; the dam break's runs; the skipped C."""
    lines = []
    for case in cases:
        ran = [r for r in rows if r["case"] == case]
        mine = [r for r in ran if math.isfinite(float(r["error"]))]
        dam = case == "dam_break"
        extra_head = " S6 | S30 | S60 | S160 | mean RMS p* | front RMS |" if dam else ""
        extra_rule = "---|---|---|---|---|---|" if dam else ""
        if mine:
            best = min(mine, key=lambda r: float(r["error"]))
            lines += [f"**{case}** ({CASES[case][3]}; best reached {float(best['error']):.3g} by {label(best)}, "
                      f"{float(best['cpu_s']):.1f} CPU s)", "",
                      f"| target | cheapest run meeting it | error | CPU s |{extra_head}",
                      f"|---|---|---|---|{extra_rule}"]
            for target in TARGETS[case]:
                meeting = [r for r in mine if float(r["error"]) <= target]
                if meeting:
                    r = min(meeting, key=lambda r: float(r["cpu_s"]))
                    cells = dam_break_cells(r) if dam else []
                    lines.append(f"| {target:g} | {label(r)} | {float(r['error']):.3g} | {float(r['cpu_s']):.1f} |"
                                 + "".join(f" {c} |" for c in cells))
                else:
                    lines.append(f"| {target:g} | none of these runs | | |" + (" |" * 6 if dam else ""))
            lines.append("")
        if dam and ran:
            lines += ["Every dam-break run (plateau errors against the H/400 reference; error: the largest of the "
                      "four; mean RMS of the 0.1-t* moving average over t* 2-7; front RMS relative error against "
                      "the H/400 runs' front; no error: short of t* 7.5):", "",
                      "| formulation | l0 | C | dt [s] | error | S6 | S30 | S60 | S160 | mean RMS p* | front RMS "
                      "| CPU s | wall s | status |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
            for r in sorted(ran, key=lambda r: (r["formulation"], -float(r["l0"]), -float(r["courant"]))):
                error = float(r["error"])
                status = r["status"] if r["status"] == "completed" else (
                    f"{r['status'].split(':')[0]} at t* {float(r['simulated_tstar']):.2f}")
                lines.append(f"| {r['formulation']} | {float(r['l0']):g} | {float(r['courant']):.3f} | {r['dt']} | "
                             f"{f'{error:.3f}' if math.isfinite(error) else '-'} | "
                             + " | ".join(dam_break_cells(r))
                             + f" | {float(r['cpu_s']):.1f} | {float(r['wall_s']):.1f} | {status} |")
            lines.append("")
    if skipped:
        lines += [("Run although beyond the stability limit (--beyond-limit)" if beyond_limit else
                   "Skipped as beyond the stability limit") + " (C above the largest stable C of the stability CSV, "
                  "at 0.9 x which a run was added):", ""]
        lines += [f"- {name}, l0 {l0:g}: C {c:.3f} (largest stable {stable:.3f})" for name, l0, c, stable in skipped]
        lines.append("")
    return "\n".join(lines)


def main():
    a = parse_arguments()
    os.makedirs(a.out, exist_ok=True)
    path = os.path.join(a.out, "tradeoff.csv")
    rows = []
    if a.append and os.path.exists(path):
        with open(path) as f:
            rows = [{c: r.get(c, "") for c in COLUMNS} for r in csv.DictReader(f)]
    done = {key(r) for r in rows}
    points, skipped = grid(a)
    todo = [p for p in points if key({"formulation": p[0], "case": p[1], "l0": p[2], "courant": round(p[3], 4),
                                      "tolerance": tolerance_text(p[4])}) not in done]
    started, cpu = time.time(), 0.0
    for k, (name, case, l0, courant, tolerance) in enumerate(todo, 1):
        row = measure(a, name, case, l0, courant, tolerance)
        rows.append(row)
        cpu += float(row["cpu_s"])
        with open(path, "w", newline="") as f:  # rewritten after every run: an interrupted study keeps its rows
            writer = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
            writer.writeheader()
            writer.writerows(rows)
        print(f"[{time.time() - started:6.0f} s] {k}/{len(todo)} {case}: {label(row)}: {row['status']}, "
              f"error {row['error']}, {row['cpu_s']} s", file=sys.stderr, flush=True)
    print(f"[trade] {len(todo)} runs in {time.time() - started:.0f} s wall, {cpu:.0f} CPU s (the mps runs)",
          file=sys.stderr)
    cases = [c for c in CASES if any(r["case"] == c for r in rows)]
    plot(rows, cases, os.path.join(a.out, "tradeoff.png"))
    text = recommendation(rows, cases, skipped, a.beyond_limit)
    with open(os.path.join(a.out, "recommendation.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
