"""pv.ship_deck_pictures: cases/ship_deck_green_water/plot_results.py on a coarse, short run of the case
(l0 0.04 m to 0.1 s) writes its plots and tables, and its deck view shows the water: over 1 % of the
pixels carry the pressure colour map's colours (1.9 % with the water, 0.4 % without it: the colour bar;
the hull, deckhouse and tank are grey, the background white). Runs under `scripts/with_display.sh
pvpython` (ParaView renders through X).

    scripts/with_display.sh pvpython ship_deck_pictures.py MPS GMSH OUT
"""
import csv
import runpy
import subprocess
import sys
from pathlib import Path

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

from tiny_dam_break import check

mps, gmsh, out = sys.argv[1], sys.argv[2], Path(sys.argv[3])
case = Path(__file__).resolve().parents[2] / "cases" / "ship_deck_green_water"
out.mkdir(parents=True, exist_ok=True)
subprocess.run([gmsh, str(case / "ship_deck.geo"), "-2", "-o", str(out / "ship_deck.stl")], check=True,
               stdout=subprocess.DEVNULL)
subprocess.run([mps, "run", str(case / "case.json"), "--out", str(out / "run"), "--quiet", "--set", "l0=0.04",
                "--set", "time.dt=0.002", "--set", "time.end=0.1", "--set", "time.output_interval=0.02"], check=True)
sys.argv = ["plot_results.py", str(out / "run"), "--geometry", str(out / "ship_deck.stl"), "--out",
            str(out / "pictures"), "--times", "0.1", "--strip", "0.02", "0.06", "0.1"]
runpy.run_path(str(case / "plot_results.py"), run_name="__main__")

pictures = out / "pictures"
for name in ("deckhouse_pressure.png", "water_height_on_deck.png", "frame_strip.png"):
    check((pictures / name).stat().st_size > 1000, f"{name} is (nearly) empty")
with open(pictures / "water_height_on_deck.csv") as f:
    rows = list(csv.reader(f))
check(len(rows) == 7, f"water_height_on_deck.csv has {len(rows)} lines, header + 6 frames expected")
with open(pictures / "deckhouse_pressure.csv") as f:
    check(len(list(csv.reader(f))) == 4, "deckhouse_pressure.csv: header + 3 probes expected")

reader = vtkPNGReader()
reader.SetFileName(str(pictures / "deck_view_0.10.png"))
reader.Update()
rgb = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
coloured = (rgb.max(axis=1) - rgb.min(axis=1)) > 60  # greys and white have equal channels
check(coloured.mean() > 0.01, f"only {coloured.mean():.2%} of deck_view_0.10.png's pixels show the water's colours")
print(f"ship_deck_pictures: passed ({coloured.mean():.1%} of the deck view's pixels show water)")
