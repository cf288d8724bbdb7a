"""The water against the right wall of a dam-break run, frame by frame (issue 4's diagnosis).

Prints, from a run folder of case.json (write frames often: time.output_interval 0.01):
1. per t* bin: the depth of water at the wall (the contiguous fluid column from the floor in the
   strip within 2 l0 of the wall, top particle + l0/2), the thickness of the layer at the probe's
   height (contiguous from the wall), the hydrostatic estimate of that depth at the probe's wall
   particle, rho g (h_wall - y_P), the probe's own reading, the mean pressure of the fluid within
   2 l0 of that wall particle, the share of frames with the wall particle flagged free surface and
   the mean vertical velocity of that fluid;
2. the wall's pressure profile over the plateau window (first wall layer, each height);
3. the horizontal momentum budget over the plateau window: -dMx/dt of all the fluid against the
   pressures of the right and left walls integrated over their height (a wall pressure that
   under-reads the force the wall puts on the flow would leave the budget open);
4. the fluid's energy (kinetic + potential) relative to the start, and the depth at the left wall;
5. the arrival at the probe: when the front first comes within 1.5 l0 of the wall, when the water
   at the wall first reaches the probe's height, the probe's first non-zero reading and its
   arrival (the smoothed p* above 0.1, dam_break_metrics.py), and the share of the frames
   between the water's arrival and the probe's with the probe flagged free surface;
6. the share of the covered first-layer particles of the right wall (below the water's top
   at the wall minus 2 l0) flagged free surface over the plateau, and Ritter's (1892)
   momentum flux rho (u^2 h + g h^2 / 2) of the ideal dam-break wave at the wall's distance
   from the dam, averaged over the plateau, against the right wall's integrated pressure;
7. the interior fluid's number density next to the right wall by distance from its surface (crowding).
A probe reading below the pressure of the fluid next to it points at the wall's pressure; a
closed budget says the wall pressure is the force that decelerates the simulated flow.

usage: pvpython wall_water.py RUN_DIR [--probe-y 0.16] [--column P] [--from 2.4] [--to 5.3] [--bin 0.2]
"""
import argparse
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.dirname(HERE))
import dam_break_metrics as metrics  # noqa: E402
from run_folder import frames, read_frame  # noqa: E402

H, G, RHO = metrics.H, metrics.G, metrics.RHO
WALL_X = 3.22                  # the right wall's surface (the tank's inner box)
DAM_X = 1.2                    # the column's right face at t = 0
PLATEAU = (3.0, 5.3)           # t* window of the plateau metric (dam_break_metrics.py)
ENERGY_TSTAR = (1.0, 2.0, 2.5, 3.0, 4.0, 5.0)
FLUID, WALL = 0, 1
SCALE = RHO * G * H            # p* = p / SCALE


def contiguous_extent(values, start, step, l0):
    """From `start`, walking through the sorted `values` (step +1 up, -1 down) while no gap
    reaches 2 l0: the last value reached, or None when the first is already 2 l0 away."""
    reached = None
    last = start
    for v in sorted(values, reverse=step < 0):
        if abs(v - last) >= 2 * l0:
            break
        reached = last = v
    return reached


class Frame:
    """One frame's particles, with the right and left walls' first-layer columns."""

    def __init__(self, t, path, l0):
        self.tstar = t * math.sqrt(G / H)
        self.points, self.arrays = read_frame(path)
        self.l0 = l0
        self.fluid = self.arrays["type"] == FLUID
        self.x, self.y = self.points[:, 0], self.points[:, 1]

    def wall_column(self, right):
        walls = np.nonzero((self.arrays["type"] == WALL) & (self.y > 0.0))[0]
        xs = self.x[walls]
        face = xs[xs > WALL_X].min() if right else xs[xs < 0.0].max()
        column = walls[np.abs(xs - face) < 1e-9]
        return column[np.argsort(self.y[column])]

    def near(self, k, radius):
        return self.fluid & (np.hypot(self.x - self.x[k], self.y - self.y[k]) < radius * self.l0)


def wall_depth(f):
    """The depth of the contiguous water at the wall (strip of 2 l0), 0 when none touches the floor."""
    top = contiguous_extent(f.y[f.fluid & (f.x > WALL_X - 2 * f.l0)], 0.0, +1, f.l0)
    return top + 0.5 * f.l0 if top is not None else 0.0


def probe_row(f, probe):
    l0, y_probe = f.l0, f.y[probe]
    depth = wall_depth(f)
    inner = contiguous_extent(f.x[f.fluid & (np.abs(f.y - y_probe) < l0)], WALL_X, -1, l0)
    near = f.near(probe, 2.0)
    return {
        "depth": depth,
        "thickness": WALL_X - inner + 0.5 * l0 if inner is not None else 0.0,
        "hydrostatic": RHO * G * max(depth - y_probe, 0.0),
        "probe": float(f.arrays["pressure"][probe]),
        "adjacent_fluid": float(f.arrays["pressure"][near].mean()) if near.any() else 0.0,
        "probe_free_surface": float(f.arrays["free_surface"][probe]),
        "vy": float(f.arrays["velocity"][near, 1].mean()) if near.any() else 0.0,
    }


def mean_rows(rows):
    return {k: float(np.mean([r[k] for r in rows])) for k in rows[0]}


def table(rows, lo, hi, width):
    print("| t* | frames | h_wall m | layer at P m | rho g (h_wall - y_P) p* | probe p* | fluid next to P p* "
          "| P flagged surface | v_y next to P m/s |")
    print("|---|---|---|---|---|---|---|---|---|")
    edges = [(a, a + width) for a in np.arange(lo, hi - 1e-9, width)] + [PLATEAU]
    for a, b in edges:
        picked = [r for t, r in rows if a <= t < b]
        if not picked:
            continue
        s = mean_rows(picked)
        label = f"plateau {a}-{b}" if (a, b) == PLATEAU else f"{a:.1f}-{b:.1f}"
        print(f"| {label} | {len(picked)} | {s['depth']:.3f} | {s['thickness']:.3f} | {s['hydrostatic'] / SCALE:.3f} | "
              f"{s['probe'] / SCALE:.3f} | {s['adjacent_fluid'] / SCALE:.3f} | {100 * s['probe_free_surface']:.0f}% | "
              f"{s['vy']:+.2f} |")


def profile(plateau_frames, top=0.45):
    column = plateau_frames[0].wall_column(right=True)
    pressure = np.array([f.arrays["pressure"][column] for f in plateau_frames])
    flagged = np.array([f.arrays["free_surface"][column] for f in plateau_frames])
    print(f"\nright wall over t* {PLATEAU[0]}-{PLATEAU[1]}: | y m | wall p* | flagged surface |")
    for j, k in enumerate(column):
        if plateau_frames[0].y[k] <= top:
            print(f"| {plateau_frames[0].y[k]:.3f} | {pressure[:, j].mean() / SCALE:.3f} | {100 * flagged[:, j].mean():.0f}% |")


def budget(plateau_frames, l0):
    mass = RHO * l0 * l0
    momentum = [mass * f.arrays["velocity"][f.fluid, 0].sum() for f in plateau_frames]
    right = np.mean([f.arrays["pressure"][f.wall_column(True)].sum() * l0 for f in plateau_frames])
    left = np.mean([f.arrays["pressure"][f.wall_column(False)].sum() * l0 for f in plateau_frames])
    duration = (plateau_frames[-1].tstar - plateau_frames[0].tstar) * math.sqrt(H / G)
    print(f"\nmomentum over t* {plateau_frames[0].tstar:.2f}-{plateau_frames[-1].tstar:.2f}: "
          f"-dMx/dt {-(momentum[-1] - momentum[0]) / duration:.0f} N/m; wall pressure integrated: right {right:.0f}, "
          f"left {left:.0f}, right - left {right - left:.0f} N/m")


def energy(listed, l0):
    mass = RHO * l0 * l0
    line, start = [], None
    for t, path in listed:
        tstar = t * math.sqrt(G / H)
        if start is not None and min(abs(tstar - s) for s in ENERGY_TSTAR) > 0.021:
            continue
        f = Frame(t, path, l0)
        v = f.arrays["velocity"][f.fluid]
        e = mass * (0.5 * (v ** 2).sum() + G * f.y[f.fluid].sum())
        left = f.y[f.fluid & (f.x < 2 * l0)]
        start = e if start is None else start
        line.append(f"t* {tstar:.1f}: E/E0 {e / start:.3f}, left depth {left.max() + 0.5 * l0 if len(left) else 0:.2f} m")
    print("\n" + " | ".join(line))


def arrival(run, listed, l0, probe, y_probe, column):
    """Section 5: the front's, the water's and the probe's arrival times (t*)."""
    rows = []  # per frame: t*, front within 1.5 l0 of the wall, water above the probe, probe flagged
    for t, path in listed:
        f = Frame(t, path, l0)
        rows.append((f.tstar, bool((f.fluid & (f.x > WALL_X - 1.5 * l0)).any()), wall_depth(f) > y_probe + 0.5 * l0,
                     bool(f.arrays["free_surface"][probe])))
    touch = next((r[0] for r in rows if r[1]), math.nan)
    water = next((r[0] for r in rows if r[2]), math.nan)
    data = np.genfromtxt(os.path.join(run, "probes.csv"), delimiter=",", names=True)
    tstar, pstar = data["time"] * math.sqrt(G / H), data[column] / SCALE
    first = tstar[np.nonzero(pstar > 0.0)[0][0]] if (pstar > 0.0).any() else math.nan
    m = metrics.pressure_metrics(tstar, pstar, metrics.read_reference(metrics.BUCHNER_P1))
    between = [r[3] for r in rows if water <= r[0] <= m["arrival_tstar"]]
    print(f"\narrival at {column} (y = {y_probe:.3f} m): front within 1.5 l0 of the wall t* {touch:.2f}, water at the "
          f"wall above the probe t* {water:.2f}, first non-zero reading t* {first:.2f}, arrival (smoothed p* > 0.1) "
          f"t* {m['arrival_tstar']:.2f} (experiment {m['experiment_arrival_tstar']:.2f}); probe flagged free surface in "
          f"{100 * np.mean(between) if between else math.nan:.0f}% of the {len(between)} frames in between")


def ritter_flux(t):
    """Ritter's momentum flux at the right wall's distance from the dam (N/m), 0 before the front."""
    c, x = math.sqrt(G * H), WALL_X - DAM_X
    if x / t >= 2 * c:
        return 0.0
    u, h = 2.0 / 3.0 * (c + x / t), (2 * c - x / t) ** 2 / (9 * G)
    return RHO * (u * u * h + 0.5 * G * h * h)


def covered_wall(plateau_frames):
    """Section 6: flagged covered wall particles and the wall force against Ritter's momentum flux."""
    covered = flagged = 0
    for f in plateau_frames:
        column = f.wall_column(right=True)
        below = column[f.y[column] < wall_depth(f) - 2.5 * f.l0]
        covered += len(below)
        flagged += int(f.arrays["free_surface"][below].sum())
    force = np.mean([f.arrays["pressure"][f.wall_column(True)].sum() * f.l0 for f in plateau_frames])
    flux = np.mean([ritter_flux(f.tstar * math.sqrt(H / G)) for f in plateau_frames])
    print(f"\ncovered first-layer right-wall particles flagged free surface over t* {PLATEAU[0]}-{PLATEAU[1]}: "
          f"{flagged}/{covered} ({100 * flagged / max(covered, 1):.1f}%); right wall pressure integrated {force:.0f} N/m, "
          f"Ritter's momentum flux at x = {WALL_X - DAM_X:.2f} m from the dam {flux:.0f} N/m")


def crowding(plateau_frames, first, low=0.25, bins=4):
    """Section 7: the interior fluid's number density against the lattice's n0 (the first frame's median
    of interior fluid) by distance from the right wall's surface, in l0/2 bins, below `low` m: a
    formulation that lets water pile onto the wall shows n/n0 above 1 and many particles in the first bin."""
    f0 = first.arrays
    n0 = np.median(f0["number_density"][(f0["type"] == FLUID) & (f0["free_surface"] == 0)])
    counts, sums = np.zeros(bins), np.zeros(bins)
    for f in plateau_frames:
        inner = f.fluid & (f.arrays["free_surface"] == 0) & (f.y < low)
        k = np.floor((WALL_X - f.x[inner]) / (0.5 * f.l0)).astype(int)
        for b in range(bins):
            counts[b] += np.count_nonzero(k == b)
            sums[b] += f.arrays["number_density"][inner][k == b].sum() / n0
    cells = " | ".join(f"{b / 2:.1f}-{(b + 1) / 2:.1f} l0: n/n0 {sums[b] / max(counts[b], 1):.3f} ({counts[b]:.0f})"
                       for b in range(bins))
    print(f"\ninterior fluid below {low} m by distance from the right wall's surface over t* "
          f"{plateau_frames[0].tstar:.2f}-{plateau_frames[-1].tstar:.2f}"
          f" (particle-frames): {cells}")


def arguments():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run")
    p.add_argument("--probe-y", type=float, default=0.16)
    p.add_argument("--from", dest="lo", type=float, default=2.4)
    p.add_argument("--to", dest="hi", type=float, default=5.3)
    p.add_argument("--bin", type=float, default=0.2)
    p.add_argument("--column", default="P", help="the probes.csv column of the probe at --probe-y")
    return p.parse_args()


def main():
    a = arguments()
    with open(os.path.join(a.run, "summary.json")) as f:
        summary = json.load(f)
    l0 = summary["l0"]
    listed = frames(a.run)
    picked = [Frame(t, path, l0) for t, path in listed if a.lo <= t * math.sqrt(G / H) <= a.hi]
    column = picked[0].wall_column(right=True)
    probe = int(column[np.argmin(np.abs(picked[0].y[column] - a.probe_y))])
    print(f"{a.run}: l0 {l0} m, dt {summary['dt']} s, probe wall particle at y = {picked[0].y[probe]:.4f} m")
    table([(f.tstar, probe_row(f, probe)) for f in picked], a.lo, a.hi, a.bin)
    plateau_frames = [f for f in picked if PLATEAU[0] <= f.tstar <= PLATEAU[1]]
    profile(plateau_frames)
    budget(plateau_frames, l0)
    energy(listed, l0)
    arrival(a.run, listed, l0, probe, picked[0].y[probe], a.column)
    covered_wall(plateau_frames)
    crowding(plateau_frames, Frame(*listed[0], l0))


if __name__ == "__main__":
    main()
