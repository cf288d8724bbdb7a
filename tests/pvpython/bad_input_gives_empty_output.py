"""pv.bad_input_gives_empty_output: an unknown catalogue name, a missing case file, a
bad --set override or, with AdaptiveTimeStep on, a Courant number outside (0, 1] is
reported (vtkErrorMacro) and gives no time steps and an empty output; the session goes
on and a good setting works again on the same proxy. A pressure solve that misses its
tolerance (max_iterations 1) is reported as the run's failure with an empty output, or,
with solver.linear_solver.on_unconverged "warn", as a warning beside the frame.

    pvpython --dr bad_input_gives_empty_output.py PLUGIN CASE
"""
import sys

import paraview.simple as pv
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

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


def frame_and_messages(overrides):
    """The frame at 0.1 s with these --set strings, and what the output window received meanwhile."""
    console, messages = vtkOutputWindow.GetInstance(), vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(messages)
    try:
        source.Overrides = [f"time.output_interval={tiny.INTERVAL}"] + overrides
        points = tiny.frame(source, 0.1)["points"]
    finally:
        vtkOutputWindow.SetInstance(console)
    return points, messages.GetOutput()


source.AdaptiveTimeStep = 0
points, said = frame_and_messages(["solver.linear_solver.max_iterations=1"])
check(points == [] and "pressure solve did not converge at step 1" in said,
      f"max_iterations 1: {len(points)} points, the output window had {said!r}")
points, said = frame_and_messages(["solver.linear_solver.max_iterations=1", 'solver.linear_solver.on_unconverged="warn"'])
check(len(points) > 0 and "pressure solves did not converge and the run went on" in said,
      f"max_iterations 1, warn: {len(points)} points, the output window had {said!r}")
print("bad_input_gives_empty_output: passed")
