"""Reordering the particles by cell (solver.reorder_interval, issue 27) changes only the order of
the sums: the same case run with reordering every K steps and never (K = 0) gives the same probes
and the same last frame (the frames are in the scene's order either way) to a tolerance.

usage: pvpython reorder_check.py MPS CASE WORKDIR K TOLERANCE [--set ...]
TOLERANCE: the largest difference allowed, relative to the largest magnitude of the column or array
(positions: to the extent of the particles).
"""
import os
import sys

import numpy

from run_case import Checks, last_frame, run_mps

mps, case, work, interval, tolerance = sys.argv[1:6]
extra = sys.argv[6:]
tolerance = float(tolerance)
checks = Checks()


def run(k):
    out = os.path.join(work, f"reorder_{k}")
    code, stderr = run_mps(mps, case, out, *extra, "--set", f"solver.reorder_interval={k}")
    checks.expect(code == 0, f"reorder_interval {k}: the run completes (exit {code}) {stderr.strip()[-300:]}")
    return out


def probes(out):
    with open(os.path.join(out, "probes.csv")) as f:
        header = f.readline().strip().split(",")
    return header, numpy.loadtxt(os.path.join(out, "probes.csv"), delimiter=",", skiprows=1, ndmin=2)


def relative(a, b, scale):
    return float(numpy.max(numpy.abs(a - b))) / max(scale, 1e-300)


never, often = run(0), run(int(interval))
if not checks.failures:
    (names, a), (other_names, b) = probes(never), probes(often)
    checks.expect(names == other_names and a.shape == b.shape, f"probes.csv: the same columns and {a.shape[0]} rows")
    for c, name in enumerate(names):
        worst = relative(a[:, c], b[:, c], float(numpy.max(numpy.abs(a[:, c]))))
        checks.expect(worst <= tolerance, f"probes.csv {name}: largest relative difference {worst:.3g} <= {tolerance:g}")
    (points_a, arrays_a), (points_b, arrays_b) = last_frame(never), last_frame(often)
    extent = float(numpy.max(numpy.ptp(points_a, axis=0)))
    worst = relative(points_a, points_b, extent)
    checks.expect(worst <= tolerance, f"last frame points: largest difference {worst:.3g} of the extent <= {tolerance:g}")
    checks.expect(arrays_a.keys() == arrays_b.keys(), f"last frame: the same arrays {sorted(arrays_a)}")
    for name in sorted(arrays_a):
        x, y = arrays_a[name].astype(float), arrays_b[name].astype(float)
        if name in ("type", "free_surface"):
            # Flags: the same, but for a free-surface particle whose n* lies within round-off of beta n0.
            differing = int(numpy.count_nonzero(x != y))
            allowed = 0 if name == "type" else max(1, len(x) // 1000)
            checks.expect(differing <= allowed, f"last frame {name}: {differing} particles differ (<= {allowed})")
            continue
        worst = relative(x, y, float(numpy.max(numpy.abs(x))))
        checks.expect(worst <= tolerance, f"last frame {name}: largest relative difference {worst:.3g} <= {tolerance:g}")
checks.finish()
