"""pvpython helpers for the MPS plugin: load it, run a case in a pipeline, read the
wall-pressure history through PlotDataOverTime, save it (CSV and plot) and render a
snapshot. The case scripts (cases/*/probe_in_pipeline.py) and the pvpython tests use
these, so a script says only which case and which probes.

Rendering needs an X display: run scripts that render as `scripts/with_display.sh pvpython ...`.
Installed (cmake --install), this module is PREFIX/lib/python3/dist-packages/mps_pipeline.py: with that
folder on PYTHONPATH and PREFIX/lib/paraview-5.11/plugins/MPSPlugin on PV_PLUGIN_PATH, ParaView loads the
plugin at start-up and load_plugin() takes it.
"""
import argparse
import csv
import os
from pathlib import Path

from paraview import servermanager
import paraview.simple as pv

REPOSITORY = Path(__file__).resolve().parents[2]  # in the source tree; installed, ParaView finds the plugin
DEFAULT_PLUGIN = REPOSITORY / "build" / "lib" / "paraview-5.11" / "plugins" / "MPSPlugin" / "MPSPlugin.so"


def load_plugin(path=None):
    """Loads the plugin into paraview.simple: `path`, else $MPS_PLUGIN, else the one ParaView loaded at
    start-up (an installed prefix: PV_PLUGIN_PATH or PV_PLUGIN_CONFIG_FILE), else the top-level build's."""
    path = path or os.environ.get("MPS_PLUGIN")
    if not path and hasattr(pv, "MPSSimulation"):
        return
    path = str(path or DEFAULT_PLUGIN)
    if not Path(path).is_file():
        raise SystemExit(f"MPS plugin not found at {path}: build the project, pass --plugin, or set "
                         "PV_PLUGIN_PATH to an installed PREFIX/lib/paraview-5.11/plugins/MPSPlugin")
    pv.LoadPlugin(path, ns=vars(pv))


def script_arguments(description, default_out):
    """The command line every case script shares: --plugin, --out, --set (repeatable)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--plugin", help="MPSPlugin.so (default: $MPS_PLUGIN, the one on PV_PLUGIN_PATH, "
                                         "or build/lib/...)")
    parser.add_argument("--out", default=default_out, help="folder for the CSV, the plot and the snapshot")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="override of the case, as `mps run --set` takes it")
    return parser.parse_args()


def probe_history(probe):
    """{probe name: {"time": [...], "pressure": [...], "pressure_sensor": [...]}} over all output times
    (a water_height probe's: {"time", "water_height"})."""
    history = pv.PlotDataOverTime(Input=probe, OnlyReportSelectionStatistics=0)
    history.UpdatePipeline()
    blocks = servermanager.Fetch(history)
    names = list(probe.Probes)
    result = {}
    for b in range(blocks.GetNumberOfBlocks()):
        table = blocks.GetBlock(b)
        point = int(blocks.GetMetaData(b).Get(blocks.NAME()).split("=")[1])  # blocks are "id=N"
        columns = {}
        for column in ("Time", "pressure", "pressure_sensor", "water_height"):
            array = table.GetColumnByName(column)
            if array is not None:
                columns[column.lower()] = [array.GetValue(i) for i in range(table.GetNumberOfRows())]
        result[names[point].split()[0]] = columns
    pv.Delete(history)
    return result


def save_history_csv(history, path):
    """One row per output time: time, then <name> and <name>_sensor per probe (as probes.csv)."""
    names = list(history)
    header = ["time"]
    for name in names:
        header += [name] + ([name + "_sensor"] if "pressure_sensor" in history[name] else [])
    with open(path, "w", newline="") as out:
        writer = csv.writer(out)
        writer.writerow(header)
        for row, time in enumerate(history[names[0]]["time"]):
            values = [time]
            for name in names:
                values.append(history[name]["pressure"][row])
                if "pressure_sensor" in history[name]:
                    values.append(history[name]["pressure_sensor"][row])
            writer.writerow([repr(v) for v in values])


def save_history_plot(history, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure, axes = plt.subplots(figsize=(7, 4))
    for name, columns in history.items():
        axes.plot(columns["time"], columns["pressure"], label=f"{name} (nearest wall particle)")
        if "pressure_sensor" in columns:
            axes.plot(columns["time"], columns["pressure_sensor"], "--", label=f"{name} (sensor mean)")
    axes.set_xlabel("time [s]")
    axes.set_ylabel("wall pressure [Pa]")
    axes.set_title(title)
    axes.legend()
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)


def render_snapshot(source, time, path, resolution=(1000, 500)):
    """The particles at `time`, coloured by pressure, seen from +z (2D cases lie in z = 0)."""
    view = pv.CreateView("RenderView")
    view.ViewSize = list(resolution)
    view.ViewTime = time
    view.OrientationAxesVisibility = 0
    display = pv.Show(source, view)
    display.SetRepresentationType("Points")
    display.PointSize = 4
    pv.ColorBy(display, ("POINTS", "pressure"))
    display.RescaleTransferFunctionToDataRange(True, False)
    display.SetScalarBarVisibility(view, True)
    view.CameraPosition = [0, 0, 1]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 1, 0]
    view.ResetCamera()
    pv.SaveScreenshot(str(path), view, ImageResolution=list(resolution))
    pv.Delete(view)


def run_case(case_file, probes, sensor_radius, arguments, title):
    """The whole script: the case in a pipeline, its probe history (CSV, plot) and a snapshot at the end."""
    load_plugin(arguments.plugin)
    out = Path(arguments.out)
    out.mkdir(parents=True, exist_ok=True)
    simulation = pv.MPSSimulation(CaseFile=str(case_file), Overrides=arguments.set)
    probe = pv.MPSWallPressureProbe(Input=simulation, Probes=probes, SensorRadius=sensor_radius)
    history = probe_history(probe)
    save_history_csv(history, out / "probe_history.csv")
    save_history_plot(history, out / "probe_history.png", title)
    render_snapshot(simulation, simulation.TimestepValues[-1], out / "snapshot.png")
    print(f"wrote {out}/probe_history.csv, probe_history.png, snapshot.png")
