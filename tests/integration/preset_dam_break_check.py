"""A preset runs the coarse dam break to t* = 7.5 (past the plunging jet's second impact, where
the review's simulations used to blow up): status completed (no NaN, no Courant blow-up, every
pressure solve converged), every fluid particle inside the tank at the last frame, and no particle
lost through a wall. The tank is open, so a splash of the run-up jet may leave over the top of
the right wall and be lost outside: each lost particle, in the first frame that finds it outside
the tank's span, must stand no lower under the walls' top than a particle can move between two
frames at the run's largest Courant number (max_courant l0 / dt per second); a particle that
crossed a wall stands far lower, where the water is.

usage: pvpython preset_dam_break_check.py MPS CASE OUT PRESET [MPS RUN OPTIONS ...]
(the test passes --set time.end=1.855 --set time.output_interval=0.01 and the review's dt)
"""
import json
import sys

import numpy as np

from run_case import Checks, frames, last_frame, read_frame, run_mps, summary

mps, case, out, preset, *options = sys.argv[1:]
with open(case) as f:
    spec = json.load(f)
checks = Checks()
code, stderr = run_mps(mps, case, out, "--preset", preset, *options)
checks.expect(code == 0, f"mps run --preset {preset} exits 0 (got {code}: {stderr.strip()[-300:]})")
if code != 0:
    checks.finish()
s = summary(out)
checks.expect(s["status"] == "completed", f"status completed ({s['status']})")
checks.expect(s.get("unconverged_solves", 0) == 0, f"every pressure solve converged ({s.get('unconverged_solves')})")
tstar = s["simulated_time_s"] * np.sqrt(9.81 / 0.6)
checks.expect(tstar >= 7.5 - 1e-6, f"reaches t* 7.5 (t* {tstar:.3f})")
points, arrays = last_frame(out)
fluid = arrays["type"] == 0
tank = spec["geometry"]["tanks"][0]
up = spec["dimension"] - 1
inside = np.ones(len(points), dtype=bool)
for a in range(spec["dimension"]):  # the tank is open at the top: splashes above it are inside
    inside &= points[:, a] >= tank["min"][a]
    if a != up:
        inside &= points[:, a] <= tank["max"][a]
checks.expect(bool(inside[fluid].all()), f"every fluid particle inside the tank ({int((~inside[fluid]).sum())} outside)")
checks.expect(bool(np.isfinite(arrays["pressure"]).all()), "finite pressure everywhere")

# Where each lost particle first stood outside the tank's horizontal span.
lost = np.flatnonzero(arrays["type"] == 3)
first_outside = {}
for _, path in frames(out):
    frame_points, frame_arrays = read_frame(path)
    for i in lost:
        if i in first_outside or frame_arrays["type"][i] != 0:
            continue
        x = frame_points[i]
        if any(x[a] < tank["min"][a] or x[a] > tank["max"][a] for a in range(spec["dimension"]) if a != up):
            first_outside[i] = x[up]
times = [t for t, _ in frames(out)]
frame_interval = min(b - a for a, b in zip(times, times[1:]))
reach = s["max_courant"] * spec["l0"] / s["dt"] * frame_interval  # the farthest a particle moves between frames
top = tank["max"][up]
for i in lost:
    height = first_outside.get(i)
    checks.expect(height is not None and height >= top - reach,
                  f"lost particle {i} left over the walls' top ({top} m): first outside at height "
                  f"{'never seen' if height is None else f'{height:.3f} m'}, at least {top - reach:.3f} m")
print(f"{preset}: {s['steps']} steps to t* {tstar:.2f}, max Courant {s['max_courant']:.3f}, "
      f"{len(lost)} lost over the top, {s['wall_time_s']:.1f} s")
checks.finish()
