"""Stability limits (issue 7): for each formulation and spacing, the largest stable dt of the coarse
dam break (cases/dam_break_2d/case_small.json) run over the dam break's whole validation window, to
t* = t sqrt(g / H) = 7.5 (1.85 s for H = 0.6 m; the case file's own time.end is overridden), found by
bisection on the Courant number C = dt U / l0, U = sqrt(2 g H) (the column's free-fall speed).
The window's end, not the first impact on the far wall (~0.6 s): runs at limits found to 0.9 s blew up
in the plunging second impact, at t = 1.34-1.78 s (commit e5d7cee's message).

A run is stable when all of these hold:
- it completes: exit code 0, summary.json status "completed" (no NaN, no Courant number above 2,
  no diverged pressure solve: the mps command's blow-up rule);
- no particle through a wall: particles lost = 0, and in every frame no fluid particle's centre lies
  beyond the centres of the first wall layer (beside the walls: above their tops it is over them);
- energy bounded: in every frame the fluid's kinetic energy is at most the potential energy that the
  column can release, m g (sum of heights at t = 0) - M g h_f / 2, h_f the depth of the same water
  spread flat over the tank's floor (energy conservation: the solver may only dissipate);
- pressure bounded: in every frame max p <= 10 rho g H + rho c U, the hydrostatic head with a margin
  for MPS's pressure noise plus the water-hammer pressure of water (c = 1480 m/s) hitting a rigid wall
  at U, the most an impact can give.

Bisection takes stability as monotonic in dt: it keeps the largest stable C (lo) and the smallest
unstable one (hi) until hi / lo <= --precision. It is not, near the limit: there the outcome
alternates from one dt to the next (docs/stability.md, 'The largest stable time step'), and lo is one
point of that band. Writes CSV (one row per run) and a summary CSV and PNG
(largest stable dt against l0, and as C). Not a test; its costs are those of a shared machine.

usage: /usr/bin/python3 tests/benchmarks/stability_limits.py [--mps build/bin/mps]
       [--formulations paper-original,...] [--l0 0.04,0.03,0.024] [--end 1.855] [--out results/stability]
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "cases"))
from run_folder import frames, read_frame  # noqa: E402

CASE = os.path.join(HERE, "..", "..", "cases", "dam_break_2d", "case_small.json")
# name -> (preset or "", extra --set values): the four presets and catalogue combinations of them.
FORMULATIONS = {
    "paper-original": ("paper-original", []),
    "paper-divergence": ("paper-divergence", []),
    "paper-wc": ("paper-wc", []),
    "accurate": ("accurate", []),
    "case-pnd": ("", []),  # case_small.json's own solver: pnd, kernel 3, gradient pmin, collision
    "divergence": ("paper-divergence", ["solver.pressure=divergence"]),
    "pnd_highorder": ("paper-original", ["solver.pressure=pnd_highorder"]),
}
SOUND_SPEED_WATER = 1480.0  # m/s
PRESSURE_HEAD_MARGIN = 10.0


with open(CASE) as f:
    case = json.load(f)
RHO = case["physics"]["density"]
G = abs(case["physics"]["gravity"][1])
TANK_MIN, TANK_MAX = case["geometry"]["tanks"][0]["min"], case["geometry"]["tanks"][0]["max"]
FLUID_MIN, FLUID_MAX = case["geometry"]["fluid_boxes"][0]["min"], case["geometry"]["fluid_boxes"][0]["max"]
H = FLUID_MAX[1] - FLUID_MIN[1]
U = math.sqrt(2.0 * G * H)
END_OF_WINDOW = 7.5 * math.sqrt(H / G)  # t* = 7.5, the end of the dam break's validation window (Buchner 2002)
P_BOUND = PRESSURE_HEAD_MARGIN * RHO * G * H + RHO * SOUND_SPEED_WATER * U


def parse_arguments():
    parser = argparse.ArgumentParser()
    parser.add_argument("--mps", default="build/bin/mps")
    parser.add_argument("--formulations", default=",".join(FORMULATIONS), help="names of: " + ", ".join(FORMULATIONS))
    parser.add_argument("--l0", default="0.04,0.03,0.024", help="spacings [m]")
    parser.add_argument("--end", type=float, default=END_OF_WINDOW,
                        help=f"simulated seconds (default t* = 7.5, {END_OF_WINDOW:.3f} s: the validation window's end, "
                             "past the plunging second impact where runs blow up; the first impact is at ~0.6 s)")
    parser.add_argument("--courant", default="0.025,1.6", help="bisection bracket of C = dt U / l0")
    parser.add_argument("--precision", type=float, default=1.1, help="stop when hi / lo is at most this")
    parser.add_argument("--frame-interval", type=float, default=0.02, help="s between the frames checked")
    parser.add_argument("--out", default="results/stability")
    return parser.parse_args()


def first_wall_layer(points, arrays):
    """(left x, right x, floor y) of the wall particles nearest the fluid at t = 0: where they sit
    depends on how the tank's faces fall on the lattice (between l0/6 and l0 outside them here)."""
    wall = arrays["type"] == 1
    x, y = points[wall, 0], points[wall, 1]
    return x[x < TANK_MIN[0]].max(), x[x > TANK_MAX[0]].min(), y[y < TANK_MIN[1]].max()


def frame_violation(points, arrays, l0, bounds):
    """The first bound a frame breaks, or ''. bounds: first_wall_layer's lines, the energy bound."""
    (left, right, floor), energy_bound = bounds
    fluid = arrays["type"] == 0
    x, y = points[fluid, 0], points[fluid, 1]
    beside = y < TANK_MAX[1]  # above the walls' tops a particle is over them, not through
    if x.size and ((x[beside] < left).any() or (x[beside] > right).any() or (y < floor).any()):
        return "fluid through a wall"
    mass = RHO * l0 * l0
    kinetic = 0.5 * mass * float((arrays["velocity"][fluid] ** 2).sum())
    if kinetic > energy_bound:
        return f"kinetic energy {kinetic:.4g} J/m above the {energy_bound:.4g} J/m released"
    p_max = float(arrays["pressure"].max())
    if p_max > P_BOUND:
        return f"max pressure {p_max:.4g} Pa above {P_BOUND:.4g} Pa"
    return ""


def energy_released(points, arrays, l0):
    """m g sum(y) at t = 0 less the same water lying flat on the floor (per metre of depth)."""
    fluid = arrays["type"] == 0
    mass = RHO * l0 * l0
    depth = fluid.sum() * l0 * l0 / (TANK_MAX[0] - TANK_MIN[0])
    return mass * G * float((points[fluid, 1] - TANK_MIN[1]).sum()) - fluid.sum() * mass * G * depth / 2.0


def judge(out, l0):
    """(reason the run in `out` is unstable or '', max kinetic energy, its bound, max pressure)."""
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    reason = "" if s["status"] == "completed" else s["status"]
    if not reason and s["particles"]["lost"] > 0:
        reason = f"{s['particles']['lost']} particles lost"
    listed = frames(out)
    start = read_frame(listed[0][1])
    energy_bound = energy_released(*start, l0)
    bounds = (first_wall_layer(*start), energy_bound)
    kinetic_max = p_max = 0.0
    for t, path in listed:
        points, arrays = read_frame(path)
        fluid = arrays["type"] == 0
        kinetic_max = max(kinetic_max, 0.5 * RHO * l0 * l0 * float((arrays["velocity"][fluid] ** 2).sum()))
        p_max = max(p_max, float(arrays["pressure"].max()))
        if not reason:
            why = frame_violation(points, arrays, l0, bounds)
            reason = f"{why} at t = {t:.3f} s" if why else ""
    return reason, kinetic_max, energy_bound, p_max


def command(mps, name, l0, dt, end, frame_interval):
    """The mps run command line of one formulation at (l0, dt), without --out."""
    preset, settings = FORMULATIONS[name]
    line = [mps, "run", CASE, "--quiet", "--set", f"l0={l0}", "--set", f"time.dt={dt}", "--set", f"time.end={end}",
            "--set", f"time.output_interval={frame_interval}", "--set", 'output.fields=["velocity","pressure","type"]']
    if preset:
        line += ["--preset", preset]
    for s in settings:
        line += ["--set", s]
    return line


def run(args, name, l0, courant):
    """Runs one case; returns a dict of what was measured, with 'stable' and 'reason'."""
    dt = courant * l0 / U
    with tempfile.TemporaryDirectory() as out:
        start = time.time()
        done = subprocess.run(command(args.mps, name, l0, dt, args.end, args.frame_interval) + ["--out", out],
                              capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
        wall = time.time() - start
        if done.returncode == 2:
            sys.exit(f"{name}: mps refused the case: {done.stderr.strip()}")
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
        reason, kinetic_max, energy_bound, p_max = judge(out, l0)
    return {"formulation": name, "l0": l0, "courant": courant, "dt": dt, "stable": not reason, "reason": reason,
            "exit_code": done.returncode, "steps": s["steps"], "max_courant": s["max_courant"],
            "kinetic_max_J_per_m": kinetic_max, "energy_bound_J_per_m": energy_bound, "p_max_Pa": p_max,
            "p_bound_Pa": P_BOUND, "wall_s": round(wall, 1)}


def bisect(args, name, l0, log):
    """(largest stable C, smallest unstable C): geometric bisection within the bracket."""
    lo, hi = (float(c) for c in args.courant.split(","))
    top = log(run(args, name, l0, hi))
    if top["stable"]:
        return hi, float("inf")
    lo_checked = False
    while hi / lo > args.precision:
        mid = math.sqrt(lo * hi)
        if log(run(args, name, l0, mid))["stable"]:
            lo, lo_checked = mid, True
        else:
            hi = mid
    if not lo_checked and not log(run(args, name, l0, lo))["stable"]:
        return 0.0, lo  # unstable over the whole bracket
    return lo, hi


def plot(args, rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax_dt, ax_c) = plt.subplots(1, 2, figsize=(11, 4.5))
    for name in dict.fromkeys(r["formulation"] for r in rows):
        mine = [r for r in rows if r["formulation"] == name and r["largest_stable_dt"] > 0]
        l0s = [r["l0"] for r in mine]
        ax_dt.plot(l0s, [1e3 * r["largest_stable_dt"] for r in mine], "o-", label=name)
        ax_c.plot(l0s, [r["largest_stable_courant"] for r in mine], "o-", label=name)
    ax_dt.set_xlabel("l0 [m]")
    ax_dt.set_ylabel("largest stable dt [ms]")
    ax_c.set_xlabel("l0 [m]")
    ax_c.set_ylabel("largest stable C = dt sqrt(2gH) / l0")
    for ax in (ax_dt, ax_c):
        ax.grid(True, alpha=0.3)
    ax_dt.legend(fontsize=8)
    fig.suptitle(f"Dam break (case_small.json) to t = {args.end:.3f} s: largest stable dt by bisection "
                 f"(within {round(100 * (args.precision - 1))} %)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    args = parse_arguments()
    names = args.formulations.split(",")
    for n in names:
        if n not in FORMULATIONS:
            sys.exit(f"--formulations: {n!r} is not one of {', '.join(FORMULATIONS)}")
    l0s = [float(v) for v in args.l0.split(",")]
    os.makedirs(args.out, exist_ok=True)
    runs, limits = [], []
    started = time.time()

    def log(r):
        runs.append(r)
        print(f"[{time.time() - started:6.0f} s] {r['formulation']} l0={r['l0']} C={r['courant']:.3f} "
              f"dt={1e3 * r['dt']:.3f} ms: {'stable' if r['stable'] else 'unstable: ' + r['reason']} "
              f"({r['steps']} steps, {r['wall_s']} s)", file=sys.stderr, flush=True)
        return r

    for name in names:
        for l0 in l0s:
            lo, hi = bisect(args, name, l0, log)
            limits.append({"formulation": name, "l0": l0, "largest_stable_courant": round(lo, 4),
                           "smallest_unstable_courant": round(hi, 4), "largest_stable_dt": lo * l0 / U,
                           "smallest_unstable_dt": hi * l0 / U})
            # Written after every bisection, so that an interrupted study keeps what it found.
            for filename, rows in (("stability_runs.csv", runs), ("stability_limits.csv", limits)):
                with open(os.path.join(args.out, filename), "w", newline="") as f:
                    writer = csv.DictWriter(f, fieldnames=list(rows[0]))
                    writer.writeheader()
                    writer.writerows(rows)
    plot(args, limits, os.path.join(args.out, "stability_limits.png"))
    print("| formulation | l0 [m] | largest stable dt [ms] | C | smallest unstable C |")
    print("|---|---|---|---|---|")
    for r in limits:
        print(f"| {r['formulation']} | {r['l0']} | {1e3 * r['largest_stable_dt']:.3f} | "
              f"{r['largest_stable_courant']} | {r['smallest_unstable_courant']} |")


if __name__ == "__main__":
    main()
