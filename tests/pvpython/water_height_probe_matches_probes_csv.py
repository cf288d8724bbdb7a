"""pv.water_height_probe_matches_probes_csv: the probe filter with Kind water_height gives, at every
output time of the tiny dam break, the water height that `mps run` writes into probes.csv for the
same gauges (the same core function): under the column (0.6 m deep at t = 0), in the path of the
front (dry at t = 0, wet later) and a dry one the front does not reach by the end.

    pvpython --dr water_height_probe_matches_probes_csv.py PLUGIN MPS CASE OUT
"""
import json
import sys

import paraview.simple as pv

import tiny_dam_break as tiny
from tiny_dam_break import check

plugin, mps, case_file, out = sys.argv[1:5]
tiny.mps_pipeline.load_plugin(plugin)

GAUGES = {"H_column": 0.6, "H_front": 2.0, "H_dry": 3.1}  # x [m] of each gauge on the floor
case_probes = [{"name": name, "kind": "water_height", "position": [x, 0.0]} for name, x in GAUGES.items()]
reference = tiny.run_mps(mps, case_file, out, ["probes=" + json.dumps(case_probes)])

source = tiny.simulation(case_file)
probe = pv.MPSWallPressureProbe(Input=source, Probes=[f"{name} {x} 0 0" for name, x in GAUGES.items()],
                                Kind="water_height", L0=tiny.L0)
history = tiny.mps_pipeline.probe_history(probe)
csv_times = reference["time"]
for name in GAUGES:
    check("water_height" in history[name], f"{name}: no water_height array (have {sorted(history[name])})")
    for t, value in zip(history[name]["time"], history[name]["water_height"]):
        row = min(range(len(csv_times)), key=lambda r: abs(csv_times[r] - t))
        check(csv_times[row] == t, f"probes.csv has no row at t = {t!r} (nearest {csv_times[row]!r})")
        check(abs(value - reference[name][row]) <= 1e-12, f"{name} at t = {t}: pipeline {value!r}, probes.csv "
              f"{reference[name][row]!r}")
check(abs(reference["H_column"][0] - 0.6) < 1e-12, f"H_column reads {reference['H_column'][0]} m at t = 0, not 0.6")
check(reference["H_front"][0] == 0.0 and max(reference["H_front"]) >= tiny.L0,  # one particle: l0
      f"H_front: {reference['H_front'][0]} m at t = 0, at most {max(reference['H_front'])} m: the front never passed")
check(max(reference["H_dry"]) == 0.0, f"H_dry reads up to {max(reference['H_dry'])} m: the front reached it?")
print("water_height_probe_matches_probes_csv: passed")
