"""Still water in a tank: the floor probe's time-averaged pressure over the last
0.5 s is rho g H within the given tolerance, no particle leaves the tank and the
fluid particle count is conserved.

usage: pvpython hydrostatic_check.py MPS CASE OUT TOLERANCE [--set k=v ...]
"""
import json
import sys

import numpy as np

from run_case import Checks, last_frame, probe_history, run_mps, summary, time_average

mps, case, out, tolerance = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
extra = sys.argv[5:]
with open(case) as f:
    spec = json.load(f)
for item in extra[1::2]:  # --set k=v pairs: only the ones this check must know
    key, value = item.split("=", 1)
    if key == "time.end":
        spec["time"]["end"] = float(value)

checks = Checks()
code, stderr = run_mps(mps, case, out, *extra)
checks.expect(code == 0, f"mps run exits 0 (got {code}: {stderr.strip()[-300:]})")
if code != 0:
    checks.finish()

s = summary(out)
rho = spec.get("physics", {}).get("density", 1000.0)
gravity = spec.get("physics", {}).get("gravity")
g = abs(gravity[-1]) if gravity else 9.81
up = spec["dimension"] - 1
fluid_box = spec["geometry"]["fluid_boxes"][0]
depth = fluid_box["max"][up] - fluid_box["min"][up]
expected = rho * g * depth
times, bottom = probe_history(out, "bottom")
mean = time_average(times, bottom, spec["time"]["end"] - 0.5)
error = (mean - expected) / expected
print(f"bottom pressure, mean over the last 0.5 s: {mean:.1f} Pa; rho g H = {expected:.1f} Pa; error {100 * error:+.2f}%")
checks.expect(abs(error) <= tolerance, f"bottom pressure within {100 * tolerance:.0f}% of rho g H")
checks.expect(s["status"] == "completed", f"status completed ({s['status']})")
checks.expect(s["particles"]["lost"] == 0, "no particle lost")

points, arrays = last_frame(out)
fluid = arrays["type"] == 0
lattice_count = 1
for a in range(spec["dimension"]):
    lattice_count *= round((fluid_box["max"][a] - fluid_box["min"][a]) / spec["l0"])
checks.expect(int(fluid.sum()) == lattice_count, f"fluid particle count conserved ({int(fluid.sum())} of {lattice_count})")
# The wall is the line of the first wall layer's particles, l0/2 outside the tank's inner box:
# a fluid particle beyond it has started through the wall.
tank = spec["geometry"]["tanks"][0]
half = 0.5 * spec["l0"]
inside = np.ones(len(points), dtype=bool)
for a in range(spec["dimension"]):
    inside &= points[:, a] > tank["min"][a] - half
    if a != up:
        inside &= points[:, a] < tank["max"][a] + half
checks.expect(bool(inside[fluid].all()),
              f"no fluid particle beyond the first wall layer ({int((~inside[fluid]).sum())} beyond)")
speed = np.linalg.norm(arrays["velocity"][fluid], axis=1).max()
print(f"largest fluid speed at the end: {speed:.4f} m/s ({speed / np.sqrt(g * depth):.4f} sqrt(gH))")
checks.finish()
