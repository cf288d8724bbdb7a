"""Spurious currents of still water (issue 7): runs cases/hydrostatic/case.json (0.6 m deep) for
--end seconds and prints, in m/s and as a fraction of sqrt(g H), the largest fluid speed of any step
(summary.json max_courant l0 / dt) and the mean fluid speed over the frames (every --interval s after
t = 0), for the case's pnd solver, the mixed settings of the integration test
integration.hydrostatic_2d_pressure_mixed_paper_divergence_settings, and each preset. Not a test.

Where the motion starts: the first frame whose fastest fluid particle exceeds 1 % of sqrt(g H), that
particle's place (lattice columns from the nearer side wall and rows below the initial surface, 0 = the
particles next to the wall and at the surface), and the growth rate of the frames' mean speed from its
least value after the start-up transient until it exceeds 1 % of sqrt(g H) (least squares on its
logarithm), to compare with tests/benchmarks/lattice_shear_stability.py.

usage: /usr/bin/python3 tests/benchmarks/still_tank_speeds.py [--mps build/bin/mps] [--end 20]
       [--interval 0.1] [--formulations pnd,mixed,paper-original,paper-divergence,paper-wc] [--set k=v ...]
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "cases"))
from run_folder import frames, read_frame  # noqa: E402

CASE = os.path.join(HERE, "..", "..", "cases", "hydrostatic", "case.json")
SETTINGS = {
    "pnd": [],
    "mixed": ["--set", "solver.pressure=mixed", "--set", "solver.kernel=lee", "--set", "solver.gradient=sanchez_mondragon",
              "--set", "solver.lambda=corrected", "--set", "solver.radii.number_density=3.1", "--set",
              "solver.radii.gradient=3.1", "--set", "solver.radii.laplacian=3.1", "--set", "time.dt=0.0014"],
}
# A preset leaves dt to the case: each runs at the review's (the dt these runs always had).
for preset, dt in [("paper-original", 0.0014), ("paper-divergence", 0.0014), ("paper-wc", 0.0004)]:
    SETTINGS[preset] = ["--preset", preset, "--set", f"time.dt={dt}"]

parser = argparse.ArgumentParser()
parser.add_argument("--mps", default="build/bin/mps")
parser.add_argument("--end", type=float, default=20.0)
parser.add_argument("--interval", type=float, default=0.1)
parser.add_argument("--formulations", default="pnd,mixed")
parser.add_argument("--set", action="append", default=[], help="one more override for every run")
args = parser.parse_args()

with open(CASE) as f:
    case = json.load(f)
box = case["geometry"]["fluid_boxes"][0]
depth = box["max"][1] - box["min"][1]
scale = math.sqrt(abs(case["physics"]["gravity"][1]) * depth)


def place(x, l0):
    """(columns from the nearer side wall, rows below the initial surface) of a point, in l0."""
    column = min(x[0] - box["min"][0], box["max"][0] - x[0]) / l0 - 0.5
    row = (box["max"][1] - x[1]) / l0 - 0.5
    return column, row


def growth_rate(times, means):
    """Slope of log(mean speed) from its least value after the start-up transient (before the mean first
    exceeds 1 % of sqrt(gH)) to that frame: how fast the motion of the whole fluid grows."""
    top = next((k for k, v in enumerate(means) if v > 0.01 * scale), None)
    if top is None:
        return None
    low = int(np.argmin(means[:top + 1]))
    if top - low < 2:
        return None
    return float(np.polyfit(times[low:top + 1], np.log(means[low:top + 1]), 1)[0])


print("| formulation | end [s] | status | max speed [m/s] | max / sqrt(gH) | mean speed [m/s] | mean / sqrt(gH) "
      "| first frame over 1 % [s] | its fastest particle (columns from wall, rows below surface) "
      "| growth of the mean [1/s] |")
print("|---|---|---|---|---|---|---|---|---|---|")
for name in args.formulations.split(","):
    with tempfile.TemporaryDirectory() as out:
        command = [args.mps, "run", CASE, "--out", out, "--quiet", "--set", f"time.end={args.end}",
                   "--set", f"time.output_interval={args.interval}", "--set", 'output.fields=["velocity","type"]']
        command += SETTINGS[name]
        for s in args.set:
            command += ["--set", s]
        subprocess.run(command, env=dict(os.environ, OMP_NUM_THREADS="1"))
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
        times, means, onset = [], [], None
        for t, path in frames(out)[1:]:  # frame 0 is at rest
            points, arrays = read_frame(path)
            fluid = arrays["type"] == 0
            speed = np.linalg.norm(arrays["velocity"][fluid], axis=1)
            times.append(t)
            means.append(float(speed.mean()))
            if onset is None and speed.max() > 0.01 * scale:
                onset = (t, place(points[fluid][int(np.argmax(speed))], s["l0"]))
    dt = s["dt"]
    top = s["max_courant"] * s["l0"] / dt
    mean = sum(means) / len(means) if means else float("nan")
    where = f"{onset[0]:.2f} | ({onset[1][0]:.1f}, {onset[1][1]:.1f})" if onset else "never | -"
    rate = growth_rate(times, means)
    print(f"| {name} | {s['simulated_time_s']:.1f} | {s['status'][:40]} | {top:.4f} | {top / scale:.4f} | "
          f"{mean:.5f} | {mean / scale:.5f} | {where} | {'-' if rate is None else f'{rate:.1f}'} |", flush=True)
