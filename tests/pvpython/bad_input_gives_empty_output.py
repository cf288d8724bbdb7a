"""pv.bad_input_gives_empty_output: an unknown catalogue name, a missing case file, a
bad --set override or, with AdaptiveTimeStep on, a Courant number outside (0, 1] is
reported (vtkErrorMacro) and gives no time steps and an empty output; the session goes
on and a good setting works again on the same proxy.

    pvpython --dr bad_input_gives_empty_output.py PLUGIN CASE
"""
import sys

import paraview.simple as pv

import tiny_dam_break as tiny
from tiny_dam_break import check

plugin, case_file = sys.argv[1:3]
tiny.mps_pipeline.load_plugin(plugin)
source = tiny.simulation(case_file)


def refused(prop, bad, good):
    """Setting `bad` gives no time steps and an empty output; `good` gives the 20 again."""
    setattr(source, prop, bad)
    source.UpdatePipelineInformation()
    check(len(source.TimestepValues) == 0, f"{prop}={bad!r}: time steps {list(source.TimestepValues)}")
    check(tiny.frame(source, 0.1)["points"] == [], f"{prop}={bad!r}: the output is not empty")
    setattr(source, prop, good)
    source.UpdatePipelineInformation()
    check(len(source.TimestepValues) == 20, f"{prop} set back: {len(source.TimestepValues)} time steps")


for prop, bad, good in (("Kernel", "no_such_kernel", "(case)"),
                        ("WallPressure", "no_such_wall_pressure", "(case)"),
                        ("CaseFile", case_file + ".missing", case_file),
                        ("Overrides", ["time.no_such_key=1"], [f"time.output_interval={tiny.INTERVAL}"])):
    refused(prop, bad, good)
source.AdaptiveTimeStep = 1
for bad in (0.0, 1.5):  # time.adaptive.courant: 0 < C <= 1
    refused("CourantNumber", bad, 0.2)
print("bad_input_gives_empty_output: passed")
