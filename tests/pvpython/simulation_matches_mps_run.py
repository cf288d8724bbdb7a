"""pv.simulation_matches_mps_run: the plugin's source gives the case's output times,
the particle arrays of DESIGN.md at the size of the run, the same last frame as
`mps run`, and a probe filter whose PlotDataOverTime history equals probes.csv.
Twice: at the tiny case's dt (4 ms, the output interval 0.02 s is 5 steps) and at
dt = 3 ms, of which the interval is no multiple: the time steps are then the simulated
times ceil(t / dt) dt, before anything has run, and the very times of mps run's pvd.

    pvpython --dr simulation_matches_mps_run.py PLUGIN MPS CASE OUT
"""
import json
import math
import sys
import xml.etree.ElementTree as ElementTree
from pathlib import Path

from paraview import servermanager
import paraview.simple as pv

import tiny_dam_break as tiny
from tiny_dam_break import check

plugin, mps, case_file, out = sys.argv[1:5]
tiny.mps_pipeline.load_plugin(plugin)


def compare(dt, out):
    source = tiny.simulation(case_file)
    source.Dt = dt
    source.UpdatePipelineInformation()
    times = list(source.TimestepValues)  # before any step is taken
    check(len(times) == 20, f"20 output times expected, got {len(times)}")
    steps = [math.ceil(t / dt - 1e-3) for t in tiny.OUTPUT_TIMES]  # Simulation::steps_to_reach
    check(times == [k * dt for k in steps], f"dt {dt}: output times {times} are not the steps' times")
    reference = tiny.run_mps(mps, case_file, out, [f"time.dt={dt!r}"])
    summary = json.loads((Path(out) / "summary.json").read_text())
    pvd = [float(d.get("timestep")) for d in ElementTree.parse(Path(out) / "particles.pvd").iter("DataSet")]
    check(times == pvd, f"dt {dt}: the source's times {times} are not the pvd's {pvd}")

    last = tiny.frame(source, times[-1])
    count = summary["particles"]["total"]
    for name, components in [("pressure", 1), ("velocity", 3), ("type", 1), ("number_density", 1), ("free_surface", 1)]:
        check(name in last, f"array {name} missing (have {sorted(last)})")
        check(len(last[name]) == count, f"{name}: {len(last[name])} tuples, the run has {count} particles")
        check(len(last[name][0]) == components, f"{name}: {len(last[name][0])} components, {components} expected")
    walls = sum(1 for (t,) in last["type"] if t == 1)
    check(walls == summary["particles"]["wall"], f"{walls} wall particles, the run has {summary['particles']['wall']}")

    # The last frame of the pipeline is the last frame `mps run` wrote, to the bit.
    written = tiny.written_frame(out, 19)
    for name in ("points", "pressure", "velocity"):
        check(written[name] == last[name], f"{name} of the last frame differs from mps run's particles_000019.vtp")

    # The probe filter's history against probes.csv at the output times.
    probe = pv.MPSWallPressureProbe(Input=source, Probes=tiny.PROBES, SensorRadius=tiny.SENSOR_RADIUS)
    history = tiny.mps_pipeline.probe_history(probe)
    csv_times = reference["time"]
    largest = max(abs(v) for key, values in reference.items() if key != "time" for v in values)
    check(largest > 1000.0, f"the probes read at most {largest} Pa: the test would compare zeros")
    for spec in tiny.PROBES:
        name = spec.split()[0]
        check(history[name]["time"] == times, f"{name}: history times {history[name]['time']}")
        for column, key in (("pressure", name), ("pressure_sensor", name + "_sensor")):
            for t, value in zip(history[name]["time"], history[name][column]):
                row = min(range(len(csv_times)), key=lambda r: abs(csv_times[r] - t))
                check(csv_times[row] == t, f"probes.csv has no row at t = {t!r} (nearest {csv_times[row]!r})")
                expected = reference[key][row]
                check(abs(value - expected) <= 1e-9 * max(abs(expected), 1e-3 * largest),
                      f"{key} at t = {t}: pipeline {value!r}, probes.csv {expected!r}")


for dt, folder in ((tiny.DT, "dt_4ms"), (0.003, "dt_3ms")):
    compare(dt, Path(out) / folder)
print("simulation_matches_mps_run: passed")
