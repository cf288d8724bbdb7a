"""Runs at the extremes (issue 7), each with its physical assertion:

- drop:  a drop falling on still water (tests/integration/extreme_cases/drop_on_pool.json): before it
         touches the pool it falls freely (its mean vertical velocity is -g t within 2 %, i.e. its
         momentum is M g t); the run completes, no particle is lost or goes
         through a wall, the fluid particle count is conserved, and the fluid's energy (kinetic +
         potential above the fluid's lowest state) never rises above its initial value by more than 1 %
         of that initial value;
- film:  a thin film running up a wall (extreme_cases/film_run_up.json): it completes, no particle is
         lost or goes through a wall, the film runs up the wall (to at least half its head u^2/2g), and
         its energy (the same measure) never rises by more than 1 % of its initial value;
- dt_limit: the coarse dam break of tests/benchmarks/stability_limits.py at the dt just under and
         just over the limit its bisection found: under, the run completes and is stable by the
         bisection's criteria; over, mps exits 1 with summary.json's status naming the cause and the
         step, and the frames written before the step are kept, the last one finite.

usage: python3 extremes_check.py MPS WORKDIR drop|film [--set k=v ...]
       python3 extremes_check.py MPS WORKDIR dt_limit FORMULATION L0 COURANT_UNDER COURANT_OVER
"""
import json
import os
import shutil
import subprocess
import sys

import numpy as np

from run_case import Checks, frames, read_frame, run_mps, summary

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "benchmarks"))
import stability_limits  # noqa: E402

mps, work, mode = sys.argv[1:4]
checks = Checks()
# The step may only dissipate. The energy is datum-free: kinetic plus the potential above the fluid's
# lowest state (its particles at rest on the floor's lattice, the bottom rows full), i.e. the energy the
# scene can still turn into motion; a rise is measured against that initial energy (the drop's fall onto the
# pool, the film's kinetic energy), so 1 % is 1 % of what the flow has to spend, not of an origin's choice.
ENERGY_GROWTH = 0.01


def lowest_potential_heights(tank, count, l0, up):
    """The summed heights of `count` particles in the minimum-potential arrangement in the tank: rows of
    the floor's lattice (l0/2 + k l0 above the floor), each full before the next."""
    per_row = 1
    for a in range(up):
        per_row *= round((tank["max"][a] - tank["min"][a]) / l0)
    full, rest = divmod(count, per_row)
    heights = tank["min"][up] + l0 * (0.5 + np.arange(full))
    return float(per_row * heights.sum() + rest * (tank["min"][up] + l0 * (0.5 + full)))


def energy(points, arrays, rho, l0, g, up, lowest):
    """Kinetic plus potential energy above the lowest state (`lowest`: its summed heights)."""
    fluid = arrays["type"] == 0
    mass = rho * l0 ** (up + 1)
    return mass * (0.5 * float((arrays["velocity"][fluid] ** 2).sum()) + g * (float(points[fluid, up].sum()) - lowest))


def run_scene(name, *extra):
    """Runs an extreme case, checks what every scene must hold; returns (spec, frames)."""
    case = os.path.join(HERE, "extreme_cases", name + ".json")
    with open(case) as f:
        spec = json.load(f)
    out = os.path.join(work, name)
    code, stderr = run_mps(mps, case, out, *extra)
    checks.expect(code == 0, f"mps run exits 0 (got {code}: {stderr.strip()[-300:]})")
    s = summary(out)
    checks.expect(s["status"] == "completed", f"status completed ({s['status']})")
    checks.expect(s["particles"]["lost"] == 0, f"no particle lost ({s['particles']['lost']})")
    listed = [(t, *read_frame(path)) for t, path in frames(out)]
    l0, up = spec["l0"], spec["dimension"] - 1
    rho, g = spec["physics"]["density"], abs(spec["physics"]["gravity"][up])
    tank = spec["geometry"]["tanks"][0]
    fluid_count = int((listed[0][2]["type"] == 0).sum())
    lowest = lowest_potential_heights(tank, fluid_count, l0, up)
    e0 = energy(listed[0][1], listed[0][2], rho, l0, g, up, lowest)
    print(f"initial energy above the lowest state: {e0:.4f} {'J/m' if up == 1 else 'J'}")
    worst_energy, beyond, counts = 0.0, 0, set()
    for t, points, arrays in listed:
        fluid = arrays["type"] == 0
        counts.add(int(fluid.sum()))
        # Through a wall: the centre more than l0/2 past a wall face, beyond the first wall layer's centre.
        x = points[fluid]
        outside = (x[:, 0] < tank["min"][0] - 0.5 * l0) | (x[:, 0] > tank["max"][0] + 0.5 * l0)
        outside |= x[:, up] < tank["min"][up] - 0.5 * l0
        beyond = max(beyond, int(outside.sum()))
        worst_energy = max(worst_energy, (energy(points, arrays, rho, l0, g, up, lowest) - e0) / e0)
    checks.expect(beyond == 0, f"no fluid particle through a wall (at most {beyond} in a frame)")
    checks.expect(counts == {fluid_count}, f"fluid particle count conserved ({sorted(counts)})")
    print(f"largest energy rise over the initial energy: {100 * worst_energy:+.3f} %")
    checks.expect(worst_energy <= ENERGY_GROWTH,
                  f"energy above the lowest state rises by at most {100 * ENERGY_GROWTH:.0f} % of its initial value")
    return spec, listed


def check_drop(extra):
    spec, listed = run_scene("drop_on_pool", *extra)
    g = abs(spec["physics"]["gravity"][1])
    pool_top = spec["geometry"]["fluid_boxes"][0]["max"][1]
    drop_bottom = spec["geometry"]["fluid_boxes"][1]["min"][1]
    contact = np.sqrt(2.0 * (drop_bottom - pool_top) / g)
    drop = (listed[0][2]["type"] == 0) & (listed[0][1][:, 1] > pool_top + spec["l0"])
    # The last frame well before contact (within 80 % of the fall): the drop's particles have no neighbour below.
    t, points, arrays = [f for f in listed if f[0] <= 0.8 * contact][-1]
    v = arrays["velocity"][drop, 1].mean()
    print(f"drop at t = {t:.3f} s (contact at {contact:.3f} s): mean v = {v:.4f} m/s, -g t = {-g * t:.4f} m/s")
    checks.expect(abs(v + g * t) <= 0.02 * g * t, "the drop falls freely: mean v = -g t within 2 %")


def check_film(extra):
    spec, listed = run_scene("film_run_up", *extra)
    g = abs(spec["physics"]["gravity"][1])
    u = spec["geometry"]["fluid_boxes"][0]["velocity"][0]
    wall = spec["geometry"]["tanks"][0]["max"][0]
    run_up = max(float(p[(a["type"] == 0) & (p[:, 0] > wall - 0.1), 1].max(initial=0.0)) for _, p, a in listed)
    head = u * u / (2.0 * g)
    print(f"run-up on the wall: {run_up:.3f} m; head u^2/2g = {head:.3f} m")
    checks.expect(run_up >= 0.5 * head, "the film runs up the wall to at least half its head")


def check_dt_limit(formulation, l0, courant_under, courant_over):
    sl = stability_limits
    for label, courant in (("under", courant_under), ("over", courant_over)):
        out = os.path.join(work, "dt_limit_" + label)
        shutil.rmtree(out, ignore_errors=True)
        dt = courant * l0 / sl.U
        line = sl.command(mps, formulation, l0, dt, 0.9, 0.02) + ["--out", out]
        done = subprocess.run(line, capture_output=True, text=True)
        s = summary(out)
        print(f"{label}: C = {courant}, dt = {1e3 * dt:.3f} ms: exit {done.returncode}, {s['status']}")
        if label == "under":
            reason = sl.judge(out, l0)[0]
            checks.expect(done.returncode == 0 and not reason, f"dt just under the limit is stable ({reason})")
            continue
        checks.expect(done.returncode == 1, "dt just over the limit: exit code 1")
        stopped = s["status"].startswith("stopped: ") and " at step " in s["status"]
        checks.expect(stopped, "summary.json status names the cause and the step")
        kept = frames(out)
        last_t, last_path = kept[-1]
        points, arrays = read_frame(last_path)
        finite = bool(np.isfinite(points).all() and np.isfinite(arrays["velocity"]).all())
        checks.expect(len(kept) >= 2 and last_t <= s["simulated_time_s"] and finite,
                      f"the last good frame is kept ({len(kept)} frames, the last at t = {last_t:.2f} s, "
                      f"the run stopped after {s['simulated_time_s']:.3f} s, finite: {finite})")


os.makedirs(work, exist_ok=True)
if mode == "drop":
    check_drop(sys.argv[4:])
elif mode == "film":
    check_film(sys.argv[4:])
else:
    check_dt_limit(sys.argv[4], float(sys.argv[5]), float(sys.argv[6]), float(sys.argv[7]))
checks.finish()
