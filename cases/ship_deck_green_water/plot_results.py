"""Pressure histories (probes.csv -> pressure_history.png) and snapshots
(snapshot_T.png: particles coloured by pressure) of ship-deck runs.
Usage (with an X display, see run.sh): pvpython plot_results.py RUN_DIR [RUN_DIR ...]"""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, PVDReader, Render,
                             SaveScreenshot, Show, Threshold)

SNAPSHOT_TIMES = (0.0, 0.3, 0.5, 0.7, 1.0)


def plot_probes(run):
    with open(os.path.join(run, "probes.csv")) as f:
        rows = list(csv.reader(f))
    names, values = rows[0], [[float(v) for v in r] for r in rows[1:]]
    fig, ax = plt.subplots(figsize=(7, 4))
    for k, name in enumerate(names[1:], start=1):
        ax.plot([r[0] for r in values], [r[k] for r in values], label=name)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("pressure [Pa]")
    ax.set_title("deckhouse front: " + os.path.basename(os.path.normpath(run)))
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(run, "pressure_history.png"), dpi=120)


def snapshots(run):
    reader = PVDReader(FileName=os.path.join(run, "particles.pvd"))
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [1200, 600]
    # Fluid coloured by pressure; walls (type 1) shown grey for the shape, dummies left out.
    fluid = Threshold(Input=reader, Scalars=["POINTS", "type"], LowerThreshold=0, UpperThreshold=0)
    walls = Threshold(Input=reader, Scalars=["POINTS", "type"], LowerThreshold=1, UpperThreshold=1)
    fluid_display = Show(fluid, view)
    ColorBy(fluid_display, ("POINTS", "pressure"))
    GetColorTransferFunction("pressure").RescaleTransferFunction(0.0, 4000.0)
    wall_display = Show(walls, view)
    wall_display.DiffuseColor = [0.6, 0.6, 0.6]
    wall_display.Opacity = 0.3
    for display in (fluid_display, wall_display):
        display.SetRepresentationType("Points")
        display.PointSize = 3
    view.CameraPosition = [0.15, -2.2, 1.0]
    view.CameraFocalPoint = [0.15, 0.15, 0.2]
    view.CameraViewUp = [0, 0, 1]
    if "2d" in os.path.basename(os.path.normpath(run)):
        view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = [0.15, 0.25, 3.0], [0.15, 0.25, 0], [0, 1, 0]
    for t in SNAPSHOT_TIMES:
        if t <= max(reader.TimestepValues):
            view.ViewTime = t
            Render(view)
            SaveScreenshot(os.path.join(run, "snapshot_%.2f.png" % t), view)


for run_dir in sys.argv[1:]:
    plot_probes(run_dir)
    snapshots(run_dir)
    print("wrote", os.path.join(run_dir, "pressure_history.png"), "and snapshots")
