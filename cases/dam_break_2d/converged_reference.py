"""The issue-4 pressure metrics of independent converged 2D solvers of the same dam break, against
Buchner's P1 curve (data/reference/buchner_2002/buchner_2002_P1.csv), at their sensor heights.

The solvers' wall-pressure histories are those distributed with TrixiParticles.jl
(github.com/trixi-framework/TrixiParticles.jl, validation/dam_break_2d/, read at commit a720b1d54):
its WCSPH and EDAC runs at H/40, H/80, H/400 (validation_reference_<method>_<res>.json) and the
incompressible delta-SPH of De Courcy et al. (2024, CMAME 420:116700) at H/400, digitised
(decourcy_pressure_sensor_P<k>.csv). Sensors on the right wall, centred at 6, 30, 60 and 160 mm
above the floor (setup_marrone_2011.jl: top edge (y + 4.2)/600 H, 8.4 mm high). The files are copied,
with their attribution, in data/reference/trixi_dam_break_2d/ (its README); that is the default folder.

usage: python3 converged_reference.py [FOLDER]   (FOLDER: e.g. a checkout's validation/dam_break_2d)
"""
import json
import math
import os
import sys

import numpy as np

import dam_break_metrics as metrics

H, G, RHO = metrics.H, metrics.G, metrics.RHO
SENSOR_HEIGHT_MM = {"P1": 6, "P2": 30, "P3": 60, "P4": 160}


def trixi_series(folder, method, resolution, probe):
    with open(os.path.join(folder, f"validation_reference_{method}_{resolution}.json")) as f:
        series = json.load(f)[f"pressure_{probe}_fluid_1"]
    return np.array(series["time"]) * math.sqrt(G / H), np.array(series["values"]) / (RHO * G * H)


def decourcy_series(folder, probe):
    data = np.genfromtxt(os.path.join(folder, f"decourcy_pressure_sensor_{probe}.csv"), delimiter=",",
                         skip_header=1)
    data = data[np.argsort(data[:, 0], kind="stable")]
    return data[:, 0], data[:, 1]


def row(label, probe, tstar, pstar, experiment):
    m = metrics.pressure_metrics(tstar, pstar, experiment)
    print(f"| {label} | {probe} ({SENSOR_HEIGHT_MM[probe]} mm) | {m['arrival_tstar']:.2f} "
          f"({m['arrival_error_tstar']:+.2f}) | {m['plateau_mean_pstar']:.3f} "
          f"({100 * m['plateau_relative_error']:+.0f} %) |")


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else metrics.TRIXI_DAM_BREAK_2D
    experiment = metrics.read_reference(metrics.BUCHNER_P1)
    print("| solver | sensor (height) | arrival t* (error) | plateau p* (error) |")
    print("|---|---|---|---|")
    for method in ("wcsph", "edac"):
        for resolution in (40, 80, 400):
            for probe in SENSOR_HEIGHT_MM:
                row(f"TrixiParticles {method} H/{resolution}", probe,
                    *trixi_series(folder, method, resolution, probe), experiment)
    for probe in SENSOR_HEIGHT_MM:
        row("De Courcy et al. 2024, H/400", probe, *decourcy_series(folder, probe), experiment)


if __name__ == "__main__":
    main()
