"""SPHERIC Test 2 (the MARIN 3D dam break onto a box) against its experiment, in one command.

For each l0: case.json run to --end (default 2.0 s; dt scaled with l0, the same Courant number) into
OUT/l0_<l0>/, or an existing run folder given with --run (then nothing is run). Into OUT:
  metrics.json, metrics.md   per l0 and for the experiment: P1 onset (> 500 Pa) and first-impact peak raw
                             and after the moving average, P1 mean over 1.0-2.0 s, H2 and H4 RMS error over
                             0-2.0 s (m and share of the experiment's range), water arrival at H2 (> 1 cm);
                             the acceptance of issue 28 at the finest l0 (also printed)
  pressures.png              P1, P3, P5, P7 against the experiment, raw and smoothed (spheric_metrics.SMOOTHING_S)
  heights.png                H1-H4 against the experiment
  impact.png, frames.png     the finest run in 3D (ParaView): the box as a surface, the water as points
                             coloured by pressure, perspective; a frame strip
Rendering needs a display: `scripts/with_display.sh pvpython cases/spheric_test2/compare.py ...`.

usage: pvpython compare.py [--mps build/bin/mps] [--out results/spheric_test2] [--l0 0.04,0.02] [--end 2.0]
                           [--run L0=DIR ...] [--reuse] [--until T] [--no-render]
"""
import argparse
import json
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "dam_break_2d"))
sys.path.insert(0, os.path.dirname(HERE))
import spheric_metrics as metrics  # noqa: E402
import study  # noqa: E402  (the 2D study's run(): one mps run, reused with --reuse)
from run_folder import frames  # noqa: E402

CASE = os.path.join(HERE, "case.json")
CASE_L0, CASE_DT = 0.02, 0.0012          # case.json's: dt = 0.2 l0 / sqrt(2 g H) (README.md)
RHO_G_H = metrics.RHO * metrics.G * metrics.H
# Issue 28's acceptance at l0 0.02.
ACCEPT_RMS_SHARE, ACCEPT_ONSET_S, ACCEPT_MEAN = 0.10, 0.02, 0.15
SNAPSHOT_S = [0.3, 0.4, 0.5, 0.6, 0.8, 1.0]
IMPACT_S = 0.44
BOX = ((0.6635, 0.295, 0.0), (0.8245, 0.698, 0.161))   # case.json's solid box


def arguments():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--mps", default="build/bin/mps")
    p.add_argument("--out", default="results/spheric_test2")
    p.add_argument("--l0", default="", help="spacings [m] to run, a comma list (default 0.04,0.02 without --run)")
    p.add_argument("--end", type=float, default=2.0, help="end time [s] of the runs made here")
    p.add_argument("--run", action="append", default=[], metavar="L0=DIR", help="an existing run folder of l0")
    p.add_argument("--reuse", action="store_true", help="read a run folder this script made with the same arguments")
    p.add_argument("--until", type=float, help="read every run only to this time [s]: runs of different lengths "
                   "compared over the same windows")
    p.add_argument("--no-render", action="store_true")
    a = p.parse_args()
    try:
        a.given = {float(k): d for k, _, d in (r.partition("=") for r in a.run)}
        spacings = [float(v) for v in a.l0.split(",") if v.strip()] or ([] if a.given else [0.04, 0.02])
        a.l0 = sorted(set(spacings + list(a.given)), reverse=True)
    except ValueError:
        sys.exit(f"compare: --l0 {a.l0} / --run {a.run}: expected numbers (m) and L0=DIR")
    return a


def run_folder(a, l0):
    """The run of l0: the folder given with --run, or case.json run here (dt scaled with l0)."""
    if l0 in a.given:
        return a.given[l0]
    out = os.path.join(a.out, f"l0_{l0:g}")
    study.run(a.mps, CASE, out, "accurate", {"l0": l0, "time.dt": CASE_DT * l0 / CASE_L0, "time.end": a.end},
              [], f"spheric test 2 l0 {l0:g}", a.reuse)
    return out


def entry(folder, experiment, until=None):
    """A run's summary and metrics; a folder without summary.json (a run still going, or killed) is read as far
    as its probes.csv goes, with status saying so."""
    try:
        with open(os.path.join(folder, "summary.json")) as f:
            s = json.load(f)
    except OSError:
        s = {"status": "no summary.json (running or killed)"}
    series = metrics.read_probes(folder)
    if until is not None:
        keep = series["time"] <= until + 1e-9
        series = {k: v[keep] for k, v in series.items()}
    e = {key: s.get(key) for key in ("status", "l0", "dt", "particles", "steps", "wall_time_s",
                                      "particle_steps_per_second", "threads")}
    e.update(folder=folder, simulated_s=float(series["time"][-1]), metrics=metrics.run_metrics(series, experiment))
    return e, series


def acceptance(finest, reference):
    """Issue 28's three criteria at the finest run, each (met, value, bound)."""
    m, r = finest["metrics"], reference["P1"]
    mean_error = m["P1"]["plateau_mean_pa"] / r["plateau_mean_pa"] - 1.0
    return {"H2_rms_share": (m["H2"]["rms_share_of_range"] <= ACCEPT_RMS_SHARE, m["H2"]["rms_share_of_range"], ACCEPT_RMS_SHARE),
            "H4_rms_share": (m["H4"]["rms_share_of_range"] <= ACCEPT_RMS_SHARE, m["H4"]["rms_share_of_range"], ACCEPT_RMS_SHARE),
            "P1_onset_error_s": (abs(m["P1"]["onset_s"] - r["onset_s"]) <= ACCEPT_ONSET_S, m["P1"]["onset_s"] - r["onset_s"], ACCEPT_ONSET_S),
            "P1_mean_error": (abs(mean_error) <= ACCEPT_MEAN, mean_error, ACCEPT_MEAN)}


def fmt(v, spec):
    return "n/a" if v is None or (isinstance(v, float) and not math.isfinite(v)) else format(v, spec)


def table(results):
    """The markdown table: the experiment, then each l0; the acceptance at the finest."""
    x = results["experiment"]["P1"]
    lines = ["| run | particles (fluid) | reached s | wall s | P1 onset s | P1 peak kPa (s) | P1 peak smoothed kPa (s) "
             "| P1 mean kPa (/rho g H) | H2 arrival s | H2 RMS m (% range) | H4 RMS m (% range) |",
             "|---|---|---|---|---|---|---|---|---|---|---|",
             f"| experiment | | | | {x['onset_s']:.3f} | {x['peak_pa'] / 1e3:.2f} ({x['peak_s']:.3f}) | "
             f"{x['peak_smoothed_pa'] / 1e3:.2f} ({x['peak_smoothed_s']:.3f}) | {fmt(x['plateau_mean_pa'] / 1e3, '.3f')} "
             f"({fmt(x['plateau_mean_pa'] / RHO_G_H, '.3f')}) | {results['experiment']['H2']['arrival_s']:.3f} | | |"]
    for key, r in results["runs"].items():
        m = r["metrics"]
        p, h2, h4 = m["P1"], m["H2"], m["H4"]
        count = f"{r['particles']['total']} ({r['particles']['fluid']})" if r["particles"] else "n/a"
        lines.append(f"| l0 {key} | {count} | {r['simulated_s']:.2f} | "
                     f"{fmt(r['wall_time_s'], '.0f')} | {fmt(p['onset_s'], '.3f')} | {fmt(p['peak_pa'] / 1e3, '.2f')} "
                     f"({fmt(p['peak_s'], '.3f')}) | {fmt(p['peak_smoothed_pa'] / 1e3, '.2f')} ({fmt(p['peak_smoothed_s'], '.3f')}) | "
                     f"{fmt(p['plateau_mean_pa'] / 1e3, '.3f')} ({fmt(p['plateau_mean_pa'] / RHO_G_H, '.3f')}) "
                     f"over 1.0-{p['plateau_until_s']:.2f} | {fmt(h2['arrival_s'], '.3f')} | {fmt(h2['rms_m'], '.4f')} "
                     f"({fmt(100 * h2['rms_share_of_range'], '.1f')} %) | {fmt(h4['rms_m'], '.4f')} "
                     f"({fmt(100 * h4['rms_share_of_range'], '.1f')} %) over 0-{h4['rms_until_s']:.2f} |")
    lines += ["", f"Moving average: {1000 * metrics.SMOOTHING_S:.1f} ms, centred. Onset: first raw P1 (9 mm face) reading "
              f"> {metrics.ONSET_PA:.0f} Pa; peak: within {metrics.PEAK_WINDOW_S} s after it. The experiment's P1 mean "
              "is over the same window as the finest run's.", "",
              f"Acceptance at l0 {results['finest']} (issue 28):", ""]
    for name, (met, value, bound) in results["acceptance"].items():
        lines.append(f"- {name}: {value:+.4f} against {bound} -> {'met' if met else 'NOT met'}")
    return "\n".join(lines) + "\n"


def plot_series(runs, experiment, names, path, ylabel, scale, smooth):
    figure, axes = plt.subplots(len(names), 1, figsize=(11, 2.6 * len(names)), sharex=True)
    te = experiment["time"]
    for ax, name in zip(axes, names):
        ax.plot(te, experiment[name] / scale, color="0.6", lw=0.5, label="experiment (raw)")
        if smooth:
            ax.plot(te, metrics.moving_average(te, experiment[name], metrics.SMOOTHING_S) / scale, "k-", lw=1.5,
                    label="experiment (smoothed)")
        for key, series in runs.items():
            t, v = series["time"], series[name]
            line, = ax.plot(t, v / scale, lw=0.5, alpha=0.6, label=f"l0 {key} (raw)")
            if smooth:
                ax.plot(t, metrics.moving_average(t, v, metrics.SMOOTHING_S) / scale, lw=1.5, color=line.get_color(),
                        label=f"l0 {key} (smoothed)")
        ax.set_ylabel(f"{name} {ylabel}")
        ax.grid(alpha=0.3)
        ax.set_xlim(0, 2.0)
    axes[0].legend(fontsize=7, ncol=3, loc="upper right")
    axes[-1].set_xlabel("t [s]")
    window = f"; smoothed: {1000 * metrics.SMOOTHING_S:.1f} ms centred moving average" if smooth else ""
    figure.suptitle(f"SPHERIC Test 2 against the MARIN experiment (Kleefsman et al. 2005){window}", fontsize=10)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def main():
    a = arguments()
    os.makedirs(a.out, exist_ok=True)
    experiment = metrics.read_experiment()
    runs, series = {}, {}
    for l0 in a.l0:
        key = f"{l0:g}"
        runs[key], series[key] = entry(run_folder(a, l0), experiment, a.until)
    finest = f"{a.l0[-1]:g}"
    results = {"experiment": metrics.experiment_metrics(experiment, runs[finest]["simulated_s"]), "runs": runs,
               "finest": finest}
    results["acceptance"] = acceptance(runs[finest], results["experiment"])
    with open(os.path.join(a.out, "metrics.json"), "w") as f:
        json.dump(results, f, indent=2)
    text = table(results)
    with open(os.path.join(a.out, "metrics.md"), "w") as f:
        f.write(text)
    print(text)
    plot_series(series, experiment, ["P1", "P3", "P5", "P7"], os.path.join(a.out, "pressures.png"),
                "p / (rho g H)", RHO_G_H, True)
    plot_series(series, experiment, ["H1", "H2", "H3", "H4"], os.path.join(a.out, "heights.png"), "[m]", 1.0, False)
    if not a.no_render:
        import spheric_render
        spheric_render.impact(runs[finest]["folder"], IMPACT_S, BOX, os.path.join(a.out, "impact.png"))
        spheric_render.strip(runs[finest]["folder"], SNAPSHOT_S, BOX, os.path.join(a.out, "frames.png"))


if __name__ == "__main__":
    main()
