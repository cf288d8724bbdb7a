"""Run by install_prefix_check.py in pvpython, from a copy in the temporary working folder, with only the
installed prefix to go on: ParaView loaded MPSPlugin at start-up (PV_PLUGIN_PATH or PV_PLUGIN_CONFIG_FILE),
mps_pipeline comes from PYTHONPATH. Runs the installed small dam break through MPSSimulation and checks the
particles, their pressure, and how Show() presents them (Point Gaussian, coloured by pressure).
Usage: pvpython --dr installed_plugin_check.py PREFIX"""
import math
import sys
from pathlib import Path

import mps_pipeline
import paraview.simple as pv
from paraview import servermanager

PREFIX = Path(sys.argv[1]).resolve()
CASE = PREFIX / "share" / "mps" / "cases" / "dam_break_2d" / "case_small.json"


def check(condition, message):
    if not condition:
        raise SystemExit("FAILED: " + message)


def inside_prefix(path):
    return Path(path).resolve().is_relative_to(PREFIX)


def loaded_plugin_file(name):
    """The file ParaView loaded the plugin `name` from, or None."""
    info = servermanager.vtkSMProxyManager.GetProxyManager().GetPluginManager().GetLocalInformation()
    for i in range(info.GetNumberOfPlugins()):
        if info.GetPluginName(i) == name and info.GetPluginLoaded(i):
            return info.GetPluginFileName(i)
    return None


def mapped_libraries(name):
    """Paths of the shared objects called `name` mapped into this process."""
    with open("/proc/self/maps") as maps:
        return {line.split()[-1] for line in maps if line.rstrip().endswith("/" + name)}


check(inside_prefix(mps_pipeline.__file__), f"mps_pipeline imported from {mps_pipeline.__file__}")
plugin = loaded_plugin_file("MPSPlugin")
check(plugin is not None and inside_prefix(plugin), f"MPSPlugin not loaded at start-up from the prefix: {plugin}")
mps_pipeline.load_plugin()  # nothing to load: it must take the plugin ParaView found
check(hasattr(pv, "MPSSimulation"), "paraview.simple has no MPSSimulation")

# The tiny settings of tests/pvpython/tiny_dam_break.py, ten steps.
simulation = pv.MPSSimulation(CaseFile=str(CASE), L0=0.05, Dt=0.004, EndTime=0.04, LinearSolver="cg")
simulation.UpdatePipeline(simulation.TimestepValues[-1])
particles = servermanager.Fetch(simulation)
pressure = particles.GetPointData().GetArray("pressure")
check(particles.GetNumberOfPoints() > 100, f"{particles.GetNumberOfPoints()} particles")
check(pressure is not None and pressure.GetNumberOfTuples() == particles.GetNumberOfPoints(), "no pressure array")
values = [pressure.GetValue(i) for i in range(pressure.GetNumberOfTuples())]
check(all(math.isfinite(p) for p in values) and max(values) > 1000, f"pressure up to {max(values)} Pa")
libraries = mapped_libraries("libmpsFilters.so") | mapped_libraries("libmps_core.so")
check(len(libraries) == 2 and all(inside_prefix(p) for p in libraries), f"libraries loaded: {sorted(libraries)}")

display = pv.Show(simulation)
check(display.Representation == "Point Gaussian", f"shown as {display.Representation}")
check(list(display.ColorArrayName) == ["POINTS", "pressure"], f"coloured by {list(display.ColorArrayName)}")
print(f"installed plugin {plugin}: {particles.GetNumberOfPoints()} particles, pressure up to {max(values):.0f} Pa,"
      f" shown as {display.Representation} coloured by pressure")
