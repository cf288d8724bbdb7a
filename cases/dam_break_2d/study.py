"""The review's dam-break study in one command (issue 4).

For each preset: the MARIN dam break (case.json) to t* = 7.5 and the Koshizuka & Oka
surge front (../surge_front_2d/case.json), then into OUT:
  impact_pressure.png        p* at P (0.16 m) against Buchner (2002) P1, raw and smoothed
  pressure_field_<preset>.png particles coloured by p/Pmax at several times (ParaView)
  surge_front.png            Z against T against Koshizuka & Oka (1996) and Martin & Moyce (1952)
  validation.json            the metrics of every preset (dam_break_metrics.py)
Runs go to OUT/runs/. Rendering needs a display: run it as `scripts/with_display.sh pvpython study.py`.

usage: pvpython study.py --mps build/bin/mps --out results/dam_break_2d [--l0 0.012] [--presets a,b]
                         [--dt-factor F] [--set KEY=VALUE ...]
--dt-factor multiplies each preset's dt (REVIEW_DT scaled with l0) in both runs (a time-step study at the same l0).
--set (repeatable) goes to every `mps run` after the study's own settings (l0, dt, end, output
interval), so a variant row is one command; validation.json records the settings under "set".
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.dirname(HERE))
import dam_break_metrics as metrics  # noqa: E402
from run_folder import frames, read_frame  # noqa: E402

PRESETS = ["paper-original", "paper-divergence", "paper-wc"]
H, G, RHO = metrics.H, metrics.G, metrics.RHO
L_SURGE = 0.146                        # Koshizuka & Oka's column width
PAPER_L0 = 0.012                       # the spacing of the review's dt
# The review's time step of each simulation at PAPER_L0 (section 2): a preset leaves dt to the case,
# so the study sets it, scaled with l0 (the same Courant number at every l0).
REVIEW_DT = {"paper-original": 0.0014, "paper-divergence": 0.0014, "paper-wc": 0.0004}
SNAPSHOT_TSTAR = [0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5]


def arguments():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--mps", default="build/bin/mps")
    p.add_argument("--out", default="results/dam_break_2d")
    p.add_argument("--l0", type=float, default=PAPER_L0, help="dam-break spacing [m]")
    p.add_argument("--presets", default=",".join(PRESETS))
    p.add_argument("--tstar-end", type=float, default=7.5)
    p.add_argument("--no-render", action="store_true", help="skip the ParaView pictures")
    p.add_argument("--dt-factor", type=float, default=1.0, help="times each preset's (review's, l0-scaled) dt, both runs")
    p.add_argument("--set", dest="settings", action="append", default=[], metavar="KEY=VALUE",
                   help="a case setting for every run (mps run --set), after the study's own; repeatable")
    a = p.parse_args()
    for setting in a.settings:
        key, equals, _ = setting.partition("=")
        if not key or not equals:
            print(f"study: --set {setting}: expected KEY=VALUE (a dotted case key, as mps run --set)", file=sys.stderr)
            sys.exit(2)
    return a


def run(mps, case, out, preset, overrides, settings, label):
    """One mps run; returns its summary. `settings` (KEY=VALUE) come after the study's overrides, so they win."""
    command = [mps, "run", case, "--out", out, "--preset", preset]  # its progress line shows
    for setting in [f"{key}={value}" for key, value in overrides.items()] + settings:
        command += ["--set", setting]
    print(f"[study] {label}: {' '.join(command)}", flush=True)
    start = time.time()
    done = subprocess.run(command)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    print(f"[study] {label}: {summary['status']} in {time.time() - start:.0f} s", flush=True)
    if done.returncode == 2:
        sys.exit(f"study: {label}: the case was refused")
    return summary


def probe_series(out, column):
    data = np.genfromtxt(os.path.join(out, "probes.csv"), delimiter=",", names=True)
    return data["time"] * math.sqrt(G / H), data[column] / (RHO * G * H)


def surge_front(out, l0):
    T, Z = [], []
    for t, path in frames(out):
        points, arrays = read_frame(path)
        x = metrics.front_position(points[:, 0], points[:, 1], arrays["type"] == 0, l0)
        T.append(t * math.sqrt(2 * G / L_SURGE))
        Z.append(x / L_SURGE)
    return np.array(T), np.array(Z)


def render_pressure_field(out, preset, picture):
    """Particles coloured by p/Pmax of each snapshot (the review's Figures 2-4), tiled."""
    from paraview import simple
    snapshots = []
    available = frames(out)
    for tstar in SNAPSHOT_TSTAR:
        t, path = min(available, key=lambda f: abs(f[0] * math.sqrt(G / H) - tstar))
        points, arrays = read_frame(path)
        fluid = arrays["type"] == 0
        pmax = max(float(arrays["pressure"][fluid].max()), 1e-9)
        reader = simple.XMLPolyDataReader(FileName=[path])
        solid = simple.Threshold(Input=reader, Scalars=["POINTS", "type"], LowerThreshold=0, UpperThreshold=1)
        scaled = simple.Calculator(Input=solid, ResultArrayName="p_over_pmax", Function=f"pressure/{pmax}")
        view = simple.CreateRenderView(ViewSize=[1400, 520], OrientationAxesVisibility=0, Background=[1, 1, 1])
        view.UseColorPaletteForBackground = 0
        shown = simple.Show(scaled, view, Representation="Points", PointSize=3)
        simple.ColorBy(shown, ("POINTS", "p_over_pmax"))
        lut = simple.GetColorTransferFunction("p_over_pmax")
        lut.ApplyPreset("Jet", True)
        lut.RescaleTransferFunction(0.0, 1.0)
        view.CameraPosition = [1.61, 0.5, 6.0]
        view.CameraFocalPoint = [1.61, 0.5, 0.0]
        view.CameraViewUp = [0, 1, 0]
        view.CameraParallelProjection = 1
        view.CameraParallelScale = 0.62
        png = os.path.join(out, f"snapshot_{tstar:.1f}.png")
        simple.SaveScreenshot(png, view, ImageResolution=[1400, 520])
        snapshots.append((t * math.sqrt(G / H), pmax, png))
        simple.Delete(view)
    figure, axes = plt.subplots(len(snapshots) // 2, 2, figsize=(14, 2.6 * len(snapshots) // 2))
    for ax, (tstar, pmax, png) in zip(axes.flat, snapshots):
        ax.imshow(plt.imread(png))
        ax.set_title(f"t* = {tstar:.2f}   Pmax = {pmax / (RHO * G * H):.2f} rho g H", fontsize=9)
        ax.axis("off")
    figure.suptitle(f"{preset}: particles coloured by p/Pmax (blue 0, red 1)")
    figure.tight_layout()
    figure.savefig(picture, dpi=110)
    plt.close(figure)


def main():
    a = arguments()
    os.makedirs(a.out, exist_ok=True)
    presets = [p for p in a.presets.split(",") if p]
    buchner = metrics.read_reference(metrics.BUCHNER_P1)
    koshizuka = metrics.read_reference(metrics.KOSHIZUKA_OKA_FRONT)
    surge_l0 = a.l0 * 0.00365 / PAPER_L0
    end = a.tstar_end * math.sqrt(H / G)
    results, histories, fronts = {}, {}, {}
    for preset in presets:
        dt = REVIEW_DT[preset] * a.l0 / PAPER_L0 * a.dt_factor
        dam_out = os.path.join(a.out, "runs", f"dam_break_{preset}")
        s = run(a.mps, os.path.join(HERE, "case.json"), dam_out, preset,
                {"l0": a.l0, "time.dt": dt, "time.end": end, "time.output_interval": 0.05}, a.settings,
                f"dam break {preset}")
        surge_out = os.path.join(a.out, "runs", f"surge_front_{preset}")
        surge = run(a.mps, os.path.join(HERE, "..", "surge_front_2d", "case.json"), surge_out, preset,
                    {"l0": surge_l0, "time.dt": dt * surge_l0 / a.l0}, a.settings, f"surge front {preset}")
        entry = {"status": s["status"], "simulated_tstar": s["simulated_time_s"] * math.sqrt(G / H),
                 "l0": s["l0"], "dt": s["dt"], "wall_time_s": s["wall_time_s"],
                 "particle_steps_per_second": s["particle_steps_per_second"], "max_courant": s["max_courant"],
                 "solver_iterations": s["solver_iterations"], "surge_status": surge["status"],
                 "dt_factor": a.dt_factor, "set": a.settings}
        for column in ("P", "P_sensor", "P012", "P012_sensor"):
            tstar, pstar = probe_series(dam_out, column)
            entry[column] = metrics.pressure_metrics(tstar, pstar, buchner)
            histories[(preset, column)] = (tstar, pstar)
        T, Z = surge_front(surge_out, surge_l0)
        fronts[preset] = (T, Z)
        entry.update(metrics.front_metrics(T, Z, koshizuka))
        results[preset] = entry
        if not a.no_render:
            render_pressure_field(dam_out, preset, os.path.join(a.out, f"pressure_field_{preset}.png"))
    with open(os.path.join(a.out, "validation.json"), "w") as f:
        json.dump(results, f, indent=2)
    plot_pressure(presets, histories, buchner, os.path.join(a.out, "impact_pressure.png"))
    plot_front(presets, fronts, koshizuka, os.path.join(a.out, "surge_front.png"))
    print_table(results)


def plot_pressure(presets, histories, buchner, path):
    figure, axes = plt.subplots(2, 1, figsize=(10, 8), sharex=True)
    for ax, raw in zip(axes, (True, False)):
        ax.plot(buchner["tstar"], buchner["pstar"], "k-", lw=2, label="Buchner (2002) P1")
        for preset in presets:
            tstar, pstar = histories[(preset, "P")]
            shown = pstar if raw else metrics.moving_average(tstar, pstar, metrics.SMOOTHING_TSTAR)
            ax.plot(tstar, shown, lw=0.8 if raw else 1.5, label=preset)
        ax.set_ylabel("p / (rho g H)")
        ax.set_title("raw (nearest wall particle to P)" if raw else
                     f"moving average over t* = {metrics.SMOOTHING_TSTAR}")
        ax.set_xlim(0, 7.5)
        ax.set_ylim(-0.1, 2.0)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left")
    axes[-1].set_xlabel("t sqrt(g/H)")
    figure.suptitle("Impact pressure at P, 0.16 m above the floor on the right wall")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def plot_front(presets, fronts, koshizuka, path):
    figure, ax = plt.subplots(figsize=(8, 6))
    ax.plot(koshizuka["T"], koshizuka["Z"], "ko", label="Koshizuka & Oka (1996)")
    for series, marker in (("a_1.125in", "s"), ("a_2.25in", "^")):
        mm = metrics.read_reference(metrics.MARTIN_MOYCE_FRONT, series)
        ax.plot(mm["T"], mm["Z"], marker, mfc="none", color="gray", label=f"Martin & Moyce (1952) {series}")
    for preset in presets:
        ax.plot(*fronts[preset], label=preset)
    ax.set_xlabel("T = t sqrt(2g/L)")
    ax.set_ylabel("Z = x_front / L")
    ax.set_xlim(0, 3.5)
    ax.set_ylim(1, 4)
    ax.grid(alpha=0.3)
    ax.legend()
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def print_table(results):
    print("| preset | arrival t* (exp) | plateau p* (exp) | zeros in plateau | RMS p* | noise | front RMS | "
          "front RMS, best dT | wall s |")
    print("|---|---|---|---|---|---|---|---|---|")
    for preset, r in results.items():
        p = r["P"]
        print(f"| {preset} | {p['arrival_tstar']:.2f} ({p['experiment_arrival_tstar']:.2f}) | "
              f"{p['plateau_mean_pstar']:.3f} ({p['experiment_plateau_pstar']:.3f}) | {100 * p['plateau_zero_share']:.0f}% | "
              f"{p['rms_error_smoothed_pstar']:.3f} | {p['noise_index_pstar']:.3f} | "
              f"{100 * r['front_rms_relative_error']:.1f}% | "
              f"{100 * r['front_rms_relative_error_best_shift']:.1f}% ({r['front_best_shift_T']:+.2f}) | "
              f"{r['wall_time_s']:.0f} |")


if __name__ == "__main__":
    main()
