"""Still water in a tank: the floor probe (named `bottom`; a case without one is an error) reads,
time-averaged over the last 0.5 s, rho g (H - y) within the given tolerance, y the height of the wall
particle it reads (l0/2 below the floor) and H the water's depth as placed (its weight per floor area:
what the floor carries however the column settles); no particle leaves the tank and the
fluid particle count is conserved. Each probe with a wall normal (a side-wall or
floor probe with a sensor face) reads the hydrostatic pressure of the water above
its wall particle, rho g (h - y), within one l0 of head, h the settled surface.
With --still FRACTION: the water stays still, the fastest fluid particle of any step (summary.json's
max_courant l0 / dt) under FRACTION sqrt(g H).

usage: pvpython hydrostatic_check.py MPS CASE OUT TOLERANCE [--still FRACTION] [--set k=v ...] [--preset NAME]
"""
import json
import sys

import numpy as np

from run_case import Checks, frames, last_frame, probe_history, read_frame, run_mps, summary, time_average

mps, case, out, tolerance = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
extra = sys.argv[5:]
still = None
if extra[:1] == ["--still"]:
    still, extra = float(extra[1]), extra[2:]
with open(case) as f:
    spec = json.load(f)
for flag, item in zip(extra[0::2], extra[1::2]):  # mps run options; of --set k=v, the ones this check must know
    key, _, value = item.partition("=")
    if flag == "--set" and key == "time.end":
        spec["time"]["end"] = float(value)
    if flag == "--set" and key == "l0":
        spec["l0"] = float(value)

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
averaged_from = spec["time"]["end"] - 0.5
first_points, first_arrays = read_frame(frames(out)[0][1])
walls = np.nonzero(first_arrays["type"] == 1)[0]


def probed_particle(probe):
    """The position of the wall particle the probe reads: its nearest (the walls do not move)."""
    distances = ((first_points[walls, :spec["dimension"]] - probe["position"]) ** 2).sum(axis=1)
    return first_points[walls[np.argmin(distances)], :spec["dimension"]]


bottom_probes = [p for p in spec["probes"] if p["name"] == "bottom"]
checks.expect(len(bottom_probes) == 1, "the case has a floor probe named 'bottom'")
if not bottom_probes:
    checks.finish()
height = probed_particle(bottom_probes[0])[up]
expected = rho * g * (fluid_box["max"][up] - height)
times, bottom = probe_history(out, "bottom")
mean = time_average(times, bottom, averaged_from)
error = (mean - expected) / expected
print(f"bottom pressure, mean over the last 0.5 s: {mean:.1f} Pa; rho g (H - y) at its wall particle "
      f"(y = {height:+.4f} m) = {expected:.1f} Pa; error {100 * error:+.2f}%")
checks.expect(abs(error) <= tolerance, f"bottom pressure within {100 * tolerance:g}% of rho g (H - y)")


def settled_surface(out, l0, since):
    """The water's surface height, averaged over the frames from `since`: the median over the
    tank's l0-wide columns of the top fluid particle, plus the l0/2 of water it stands for."""
    heights = []
    for t, path in frames(out):
        if t < since:
            continue
        points, arrays = read_frame(path)
        fluid = arrays["type"] == 0
        x, y = points[fluid, 0], points[fluid, up]
        column = np.floor((x - x.min()) / l0).astype(int)
        tops = [y[column == c].max() for c in np.unique(column)]
        heights.append(np.median(tops) + 0.5 * l0)
    return float(np.mean(heights))


# One l0 of head: the settled surface and the probe's wall particle (l0/2 inside the wall, the
# probe point within l0/2 of it) are each known to about half a particle spacing.
wall_probes = [p for p in spec["probes"] if "normal" in p]
if wall_probes:
    l0 = spec["l0"]
    surface = settled_surface(out, l0, averaged_from)
    for probe in wall_probes:
        # The probe reads its nearest wall particle; the sensor face, centred on the probe point and
        # across the normal, the particles it covers, each with its share of the face: on average the
        # particle's height moved along the face to the point's.
        particle = probed_particle(probe)
        normal = np.array(probe["normal"], dtype=float) / np.linalg.norm(probe["normal"])
        along = np.array(probe["position"]) - particle
        along -= along.dot(normal) * normal
        readings = [(probe["name"], particle[up])]
        if probe.get("sensor_radius", 0) > 0:
            readings.append((probe["name"] + "_sensor", particle[up] + along[up]))
        for column, height in readings:
            times, values = probe_history(out, column)
            head = time_average(times, values, averaged_from) / (rho * g)
            print(f"{column}: at {height:.4f} m reads a head of {head:.4f} m; "
                  f"settled surface {surface:.4f} m, h - y = {surface - height:.4f} m")
            checks.expect(abs(head - (surface - height)) <= l0,
                          f"{column} reads rho g (h - y) within one l0 of head ({1000 * (head - surface + height):+.1f} mm)")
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
if still is not None:
    fastest = s["max_courant"] * s["l0"] / s["dt"]
    print(f"largest fluid speed of any step: {fastest:.4f} m/s ({fastest / np.sqrt(g * depth):.4f} sqrt(gH))")
    checks.expect(fastest < still * np.sqrt(g * depth), f"the fastest particle of any step under {still} sqrt(gH)")
checks.finish()
