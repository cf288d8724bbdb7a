"""The dam-break study in one command (issues 4 and 26).

For each preset and each l0: the MARIN dam break (case.json) to t* = 7.5 and the Koshizuka & Oka
surge front (../surge_front_2d/case.json). The yardstick is the converged 2D solution (issue 26: the mean
of TrixiParticles' WCSPH and EDAC at H/400, dam_break_metrics.converged_reference) at the four wall sensors
S6, S30, S60, S160 and its front; the experiments are shown beside it. Into OUT:
  convergence.md             per preset, the sensors' metrics at every l0 against the H/400 reference, the
                             observed orders, TrixiParticles' H/40 and H/80 beside, and the front (also printed)
  sensors.png                the four sensors' moving-averaged p* at the finest l0, the H/400 reference,
                             De Courcy et al. (2024) and, at 160 mm, Buchner's P1
  convergence.png            plateau error and RMS against l0 (log-log), per sensor and preset
  impact_pressure.png        p* at P (0.16 m) against Buchner (2002) P1, raw and smoothed (finest l0)
  pressure_field_<preset>.png particles coloured by p/Pmax at several times (ParaView, finest l0)
  surge_front.png            Z against T against Koshizuka & Oka (1996) and Martin & Moyce (1952) (finest l0)
  validation.json            every metric of every preset and l0 ("runs": preset -> l0 -> entry), the
                             reference's own readings and TrixiParticles' H/40, H/80 rows
Runs go to OUT/runs/ (OUT/runs/l0_<l0>/ when several l0 are run). Rendering needs a display: run it as
`scripts/with_display.sh pvpython study.py`. The dam break writes a frame every FRAME_INTERVAL_S s (the front
before impact is read from them): about 1.2 MB a frame at l0 0.006, 110 MB a run.

usage: pvpython study.py --mps build/bin/mps --out results/dam_break_2d [--l0 0.024,0.012 --l0 0.006]
                         [--presets a,b] [--dt-factor F] [--set KEY=VALUE ...] [--reuse]
--l0 (repeatable, or a comma list; default 0.012): the dam-break spacings, dt scaled with l0 (same Courant number).
--dt-factor multiplies each preset's dt (REVIEW_DT scaled with l0) in both runs (a time-step study at the same l0).
--set (repeatable) goes to every `mps run` after the study's own settings (l0, dt, end, output
interval), so a variant row is one command; validation.json records the settings under "set".
--reuse reads each run folder this study already made with the same mps arguments (recorded in its
study_command.json) instead of running it again: adding a preset or an l0 to a study runs only what is new.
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
import converged_reference  # noqa: E402
import dam_break_metrics as metrics  # noqa: E402
from run_folder import frames, read_frame  # noqa: E402

PRESETS = ["paper-original", "paper-divergence", "paper-wc", "accurate"]
H, G, RHO = metrics.H, metrics.G, metrics.RHO
L_SURGE = 0.146                        # Koshizuka & Oka's column width
PAPER_L0 = 0.012                       # the spacing of the review's dt
# The review's time step of each simulation at PAPER_L0 (section 2): a preset leaves dt to the case,
# so the study sets it, scaled with l0 (the same Courant number at every l0).
# accurate is not the review's: its dt is half of paper-original's (C 0.2), where its time-step error is
# small (docs/tradeoff.md: at l0 0.012 m C 0.4 reads the 160 mm sensor 19 % low, C 0.2 7 %).
REVIEW_DT = {"paper-original": 0.0014, "paper-divergence": 0.0014, "paper-wc": 0.0004, "accurate": 0.0007}
SNAPSHOT_TSTAR = [0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5]
FRAME_INTERVAL_S = 0.02                # dam-break frames: about 28 before the front meets the right wall
EXPERIMENT_COLUMNS = ("P", "P_sensor", "P012", "P012_sensor")  # against Buchner's P1 (issue 4), shown beside


def arguments():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--mps", default="build/bin/mps")
    p.add_argument("--out", default="results/dam_break_2d")
    p.add_argument("--l0", action="append", default=[], metavar="L0[,L0...]",
                   help=f"dam-break spacing [m], repeatable or a comma list (default {PAPER_L0})")
    p.add_argument("--presets", default=",".join(PRESETS))
    p.add_argument("--tstar-end", type=float, default=7.5)
    p.add_argument("--no-render", action="store_true", help="skip the ParaView pictures")
    p.add_argument("--reuse", action="store_true",
                   help="read a run folder the study already made with the same mps arguments instead of running it")
    p.add_argument("--dt-factor", type=float, default=1.0, help="times each preset's (review's, l0-scaled) dt, both runs")
    p.add_argument("--set", dest="settings", action="append", default=[], metavar="KEY=VALUE",
                   help="a case setting for every run (mps run --set), after the study's own; repeatable")
    a = p.parse_args()
    for setting in a.settings:
        key, equals, _ = setting.partition("=")
        if not key or not equals:
            print(f"study: --set {setting}: expected KEY=VALUE (a dotted case key, as mps run --set)", file=sys.stderr)
            sys.exit(2)
    try:
        a.l0 = [float(v) for item in a.l0 for v in item.split(",") if v.strip()] or [PAPER_L0]
    except ValueError:
        print(f"study: --l0 {a.l0}: expected numbers (m), e.g. 0.024,0.012", file=sys.stderr)
        sys.exit(2)
    if any(not v > 0 for v in a.l0) or len(set(a.l0)) != len(a.l0):
        print(f"study: --l0 {a.l0}: expected distinct positive spacings", file=sys.stderr)
        sys.exit(2)
    a.l0 = sorted(a.l0, reverse=True)  # coarse to fine
    return a


def l0_key(l0):
    """validation.json's key of an l0: 0.024 -> "0.024"."""
    return f"{l0:g}"


def resolution_label(l0):
    """H/n of an l0 (0.024 -> H/25)."""
    return f"H/{H / l0:.0f}"


COMMAND_RECORD = "study_command.json"  # in each run folder: the mps arguments that made it (--reuse)


def recorded_run(out, arguments):
    """The summary of the run already in `out` if the study made it with these mps arguments, else None."""
    try:
        with open(os.path.join(out, COMMAND_RECORD)) as f:
            if json.load(f) != arguments:
                return None
        with open(os.path.join(out, "summary.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def run(mps, case, out, preset, overrides, settings, label, reuse=False):
    """One mps run; returns its summary. `settings` (KEY=VALUE) come after the study's overrides, so they win.
    With `reuse`, a run folder that this study made with the same arguments (case, preset, settings; the mps
    binary is not compared) is read instead of run again."""
    command = [mps, "run", os.path.abspath(case), "--out", out, "--preset", preset]  # its progress line shows
    for setting in [f"{key}={value}" for key, value in overrides.items()] + settings:
        command += ["--set", setting]
    summary = recorded_run(out, command[1:]) if reuse else None
    if summary is not None:
        print(f"[study] {label}: reusing {out} ({summary['status']})", flush=True)
        return summary
    print(f"[study] {label}: {' '.join(command)}", flush=True)
    start = time.time()
    done = subprocess.run(command)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(out, COMMAND_RECORD), "w") as f:
        json.dump(command[1:], f)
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


def run_preset(a, preset, l0, runs_dir):
    """Both runs of one preset at one l0 and every metric of them; (entry, histories, front series)."""
    surge_l0 = l0 * 0.00365 / PAPER_L0
    end = a.tstar_end * math.sqrt(H / G)
    dt = REVIEW_DT[preset] * l0 / PAPER_L0 * a.dt_factor
    dam_out = os.path.join(runs_dir, f"dam_break_{preset}")
    s = run(a.mps, os.path.join(HERE, "case.json"), dam_out, preset,
            {"l0": l0, "time.dt": dt, "time.end": end, "time.output_interval": FRAME_INTERVAL_S}, a.settings,
            f"dam break {preset} l0 {l0:g}", a.reuse)
    surge_out = os.path.join(runs_dir, f"surge_front_{preset}")
    surge = run(a.mps, os.path.join(HERE, "..", "surge_front_2d", "case.json"), surge_out, preset,
                {"l0": surge_l0, "time.dt": dt * surge_l0 / l0}, a.settings, f"surge front {preset} l0 {l0:g}",
                a.reuse)
    entry = {"status": s["status"], "simulated_tstar": s["simulated_time_s"] * math.sqrt(G / H),
             "l0": s["l0"], "dt": s["dt"], "wall_time_s": s["wall_time_s"],
             "particle_steps_per_second": s["particle_steps_per_second"], "max_courant": s["max_courant"],
             "solver_iterations": s["solver_iterations"], "surge_status": surge["status"],
             "dt_factor": a.dt_factor, "set": a.settings}
    entry["complete"] = entry["simulated_tstar"] >= metrics.COMPLETE_TSTAR - 1e-6
    histories = {}
    buchner = metrics.read_reference(metrics.BUCHNER_P1)
    for column in EXPERIMENT_COLUMNS:  # against the experiment, beside
        tstar, pstar = probe_series(dam_out, column)
        entry[column] = metrics.pressure_metrics(tstar, pstar, buchner)
        histories[column] = (tstar, pstar)
    reference = a.reference
    entry["sensors"] = {}
    for sensor in metrics.SENSORS:  # against the converged 2D solution: the yardstick
        tstar, pstar = probe_series(dam_out, f"{sensor}_sensor")
        entry["sensors"][sensor] = metrics.sensor_metrics(tstar, pstar, reference[sensor])
        histories[sensor] = (tstar, pstar)
    t, x = dam_break_front(dam_out, l0)
    entry["front"] = metrics.converged_front_metrics(t, x, reference["front"])
    T, Z = surge_front(surge_out, surge_l0)
    entry.update(metrics.front_metrics(T, Z, metrics.read_reference(metrics.KOSHIZUKA_OKA_FRONT)))
    if not a.no_render and l0 == a.l0[-1]:
        render_pressure_field(dam_out, preset, os.path.join(a.out, f"pressure_field_{preset}.png"))
    return entry, histories, (T, Z), (t, x)


def dam_break_front(out, l0):
    """The dam break's leading edge on the floor (front_position, x in m) in each frame, with its time in s."""
    t, x = [], []
    for time_s, path in frames(out):
        points, arrays = read_frame(path)
        t.append(time_s)
        x.append(metrics.front_position(points[:, 0], points[:, 1], arrays["type"] == 0, l0))
    return np.array(t), np.array(x)


def main():
    a = arguments()
    os.makedirs(a.out, exist_ok=True)
    presets = [p for p in a.presets.split(",") if p]
    a.reference = metrics.converged_reference()
    trixi = converged_reference.trixi_rows(a.reference)
    results = {"l0": a.l0, "presets": presets, "reference": converged_reference.reference_readings(a.reference),
               "trixi": trixi, "runs": {p: {} for p in presets}}
    histories, fronts, dam_fronts = {}, {}, {}
    for l0 in a.l0:
        runs_dir = os.path.join(a.out, "runs") if len(a.l0) == 1 else os.path.join(a.out, "runs", f"l0_{l0_key(l0)}")
        for preset in presets:
            entry, h, front, dam_front = run_preset(a, preset, l0, runs_dir)
            results["runs"][preset][l0_key(l0)] = entry
            histories[(preset, l0)], fronts[(preset, l0)], dam_fronts[(preset, l0)] = h, front, dam_front
    add_orders(results)
    with open(os.path.join(a.out, "validation.json"), "w") as f:
        json.dump(results, f, indent=2)
    finest = a.l0[-1]
    plot_pressure(presets, {(p, c): histories[(p, finest)][c] for p in presets for c in ("P",)},
                  metrics.read_reference(metrics.BUCHNER_P1), os.path.join(a.out, "impact_pressure.png"))
    plot_front(presets, {p: fronts[(p, finest)] for p in presets},
               metrics.read_reference(metrics.KOSHIZUKA_OKA_FRONT), os.path.join(a.out, "surge_front.png"))
    plot_sensors(presets, finest, histories, a.reference, os.path.join(a.out, "sensors.png"))
    plot_convergence(results, os.path.join(a.out, "convergence.png"))
    table = convergence_tables(results)
    print(table)
    with open(os.path.join(a.out, "convergence.md"), "w") as f:
        f.write(table)


def add_orders(results):
    """The observed order of the plateau error, the RMS and the front error between successive l0 of each
    preset (l0 halved: log2 of the error ratio; None where the error changes sign or is within noise)."""
    for preset, by_l0 in results["runs"].items():
        keys = [l0_key(l0) for l0 in results["l0"]]
        for coarse, fine in zip(keys, keys[1:]):
            c, f = by_l0[coarse], by_l0[fine]
            ratio = c["l0"] / f["l0"]
            for sensor in metrics.SENSORS:
                cs, fs = c["sensors"][sensor], f["sensors"][sensor]
                cf, ff = metrics.plateau_floor(cs), metrics.plateau_floor(fs)
                fs["order_plateau"] = metrics.observed_order(
                    cs["plateau_relative_error"] * cs["reference_plateau_pstar"],
                    fs["plateau_relative_error"] * fs["reference_plateau_pstar"], cf, ff, ratio)
                fs["order_rms"] = metrics.observed_order(cs["rms_pstar"], fs["rms_pstar"], cf, ff, ratio)
            f["front"]["order"] = metrics.observed_order(
                c["front"]["front_converged_rms_relative_error"], f["front"]["front_converged_rms_relative_error"],
                0.0, 0.0, ratio)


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


def fmt(v, spec, none="n/a"):
    return none if v is None or (isinstance(v, float) and not math.isfinite(v)) else format(v, spec)


def order_cell(m, key):
    """The observed order to this row from the row above (blank on the coarsest row, n/a where undefined)."""
    return fmt(m[key], ".2f") if key in m else ""


def sensor_cells(m):
    """arrival (err) | peak (t*) | plateau (err %) | RMS | noise, of sensor_metrics or signal_metrics."""
    err = "error" in "".join(m)
    arrival = fmt(m["arrival_tstar"], ".2f") + (f" ({fmt(m['arrival_error_tstar'], '+.2f')})" if err else "")
    plateau = fmt(m["plateau_pstar"], ".3f") + (
        f" ({fmt(100 * m['plateau_relative_error'], '+.1f')} %)" if err else "")
    return [arrival, f"{fmt(m['peak_pstar'], '.2f')} ({fmt(m['peak_tstar'], '.2f')})", plateau,
            fmt(m.get("rms_pstar"), ".3f", "") if err else "", fmt(m["noise_index_pstar"], ".3f")]


def convergence_tables(results):
    """The markdown tables: per preset, sensor x l0 against the H/400 reference, TrixiParticles beside; the front."""
    lines = ["# Dam break against the converged 2D solution (issue 26)", "",
             "Reference: mean of TrixiParticles' WCSPH and EDAC at H/400. t* = t sqrt(g/H), p* = p/(rho g H). "
             "arrival: first t* > 1.5 where the 0.1-t* moving average exceeds 0.1 and stays above it for 0.1 t*; "
             "peak: max of the raw signal within 0.5 t* after arrival (its t*); plateau: mean of the moving "
             "average over t* 3.5-5.5; RMS: moving average against the reference's over t* 2.0-7.0; noise: RMS "
             "of raw minus moving average over t* 3.5-5.5. Order: log2 of the error ratio for halved l0 "
             "(n/a: the error changes sign or is within noise). Our l0 0.024/0.012/0.006 is H/25/H/50/H/100; "
             "TrixiParticles' runs end at t* 7.0.", ""]
    header = ("| sensor | run | reached t* | arrival t* (err) | peak p* (t*) | plateau p* (err) | RMS p* | noise p* "
              "| order plateau | order RMS |")
    rule = "|---|---|---|---|---|---|---|---|---|---|"
    keys = [l0_key(l0) for l0 in results["l0"]]
    for preset, by_l0 in results["runs"].items():
        lines += [f"## {preset}", "", header, rule]
        for sensor, (_, height) in metrics.SENSORS.items():
            name = f"{sensor} ({1000 * height:.0f} mm)"
            lines.append("| " + " | ".join([name, "reference H/400", "7.00"] + sensor_cells(
                results["reference"][sensor]) + ["", ""]) + " |")
            for key in keys:
                r = by_l0[key]
                m = r["sensors"][sensor]
                lines.append("| " + " | ".join(
                    [name, f"l0 {key} ({resolution_label(r['l0'])})", f"{r['simulated_tstar']:.2f}"
                     + ("" if r["complete"] else " (stopped)")] + sensor_cells(m)
                    + [order_cell(m, "order_plateau"), order_cell(m, "order_rms")]) + " |")
            for label, row in results["trixi"].items():
                m = row[sensor]
                lines.append("| " + " | ".join([name, f"TrixiParticles {label}", f"{m['simulated_tstar']:.2f}"]
                                                + sensor_cells(m) + [order_cell(m, "order_plateau"),
                                                                     order_cell(m, "order_rms")]) + " |")
        lines += ["", f"Front ({preset}): the leading edge on the floor against the H/400 runs' max_x_coord "
                  f"(+dp/2) until the reference is {metrics.FRONT_WALL_MARGIN} m from the right wall "
                  "(target 3 % RMS at l0 0.012); beside, the surge-front case against Koshizuka & Oka (1996).", "",
                  "| run | front RMS vs H/400 (mean) | order | frames | surge front RMS vs Koshizuka & Oka | wall s |",
                  "|---|---|---|---|---|---|"]
        for key in keys:
            r = by_l0[key]
            f = r["front"]
            lines.append(f"| l0 {key} ({resolution_label(r['l0'])}) | "
                         f"{fmt(100 * f['front_converged_rms_relative_error'], '.2f')} % "
                         f"({fmt(100 * f['front_converged_mean_relative_error'], '+.2f')} %) | {order_cell(f, 'order')} | "
                         f"{f['front_frames_compared']} | {fmt(100 * r['front_rms_relative_error'], '.1f')} % | "
                         f"{r['wall_time_s']:.0f} |")
        for label, row in results["trixi"].items():
            f = row["front"]
            lines.append(f"| TrixiParticles {label} | {fmt(100 * f['front_converged_rms_relative_error'], '.2f')} % "
                         f"({fmt(100 * f['front_converged_mean_relative_error'], '+.2f')} %) | "
                         f"{order_cell(f, 'order')} | {f['front_frames_compared']} | | |")
        lines.append("")
    return "\n".join(lines) + "\n"


def plot_sensors(presets, l0, histories, reference, path):
    """Moving-averaged p* at the four sensors at l0, the H/400 reference, De Courcy (2024), Buchner's P1 at 160 mm."""
    figure, axes = plt.subplots(2, 2, figsize=(13, 8.5), sharex=True)
    buchner = metrics.read_reference(metrics.BUCHNER_P1)
    for ax, (sensor, (name, height)) in zip(axes.flat, metrics.SENSORS.items()):
        rt, rp = reference[sensor]
        ax.plot(rt, metrics.moving_average(rt, rp, metrics.SMOOTHING_TSTAR), "k-", lw=2,
                label="TrixiParticles H/400 (WCSPH/EDAC mean)")
        dt_, dp_ = converged_reference.decourcy_series(metrics.TRIXI_DAM_BREAK_2D, name)
        ax.plot(dt_, dp_, "k--", lw=1, label="De Courcy et al. 2024 (delta-SPH, H/400)")
        if sensor == "S160":
            ax.plot(buchner["tstar"], buchner["pstar"], color="gray", ls=":", lw=1.5,
                    label="Buchner 2002 P1 (experiment; its effective height is uncertain)")
        for preset in presets:
            tstar, pstar = histories[(preset, l0)][sensor]
            ax.plot(tstar, metrics.moving_average(tstar, pstar, metrics.SMOOTHING_TSTAR), lw=1.2, label=preset)
        ax.axvspan(*metrics.PLATEAU_TSTAR, color="0.9", zorder=0)
        ax.set_title(f"{sensor}: {1000 * height:.0f} mm above the floor (8.4 mm face), l0 {l0:g} ({resolution_label(l0)})",
                     fontsize=10)
        ax.set_xlim(1.5, 7.5)
        ax.set_ylim(-0.1, 3.0 if height < 0.01 else 2.2 if height < 0.05 else 1.6 if height < 0.1 else 1.0)
        ax.grid(alpha=0.3)
        ax.set_ylabel("p / (rho g H), 0.1-t* moving average")
        ax.legend(fontsize=7, loc="upper right")
    for ax in axes[-1]:
        ax.set_xlabel("t sqrt(g/H)")
    figure.suptitle("Right-wall sensors against the converged 2D solution (grey band: plateau window)")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def plot_convergence(results, path):
    """|plateau error| and RMS against l0, log-log, per sensor and preset (TrixiParticles' H/40, H/80 as crosses)."""
    figure, axes = plt.subplots(2, len(metrics.SENSORS), figsize=(16, 7.5), sharex=True)
    keys = [l0_key(l0) for l0 in results["l0"]]
    for col, sensor in enumerate(metrics.SENSORS):
        for row, (quantity, label) in enumerate((("plateau", "|plateau error|"), ("rms_pstar", "RMS p*"))):
            ax = axes[row][col]
            for preset, by_l0 in results["runs"].items():
                l0s = [by_l0[k]["l0"] for k in keys]
                ms = [by_l0[k]["sensors"][sensor] for k in keys]
                ys = [abs(m["plateau_relative_error"]) if quantity == "plateau" else m["rms_pstar"] for m in ms]
                ax.loglog(l0s, ys, "o-", label=preset)
            for trixi_label, trixi_row in results["trixi"].items():
                m = trixi_row[sensor]
                y = abs(m["plateau_relative_error"]) if quantity == "plateau" else m["rms_pstar"]
                ax.loglog([H / float(trixi_label.split("/")[-1])], [y], "kx" if "WCSPH" in trixi_label else "k+",
                          label=f"TrixiParticles {trixi_label}")
            ax.set_title(f"{sensor}: {label}", fontsize=10)
            ax.grid(alpha=0.3, which="both")
            if row == 1:
                ax.set_xlabel("l0 [m]")
    axes[0][0].legend(fontsize=7)
    figure.suptitle("Errors against the converged 2D solution (H/400) against l0")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


if __name__ == "__main__":
    main()
