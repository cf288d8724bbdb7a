#!/bin/sh
# The ship-deck green-water case in one command: the 3D run (case.json, l0 0.01: 24-25 minutes on
# one shared core), its 2D centreline section (case_2d.json, half a minute), the hull and deckhouse as STL
# (gmsh, from ship_deck.geo: the surface the pictures draw), then the pictures and plots
# (plot_results.py) into OUT/pictures. README.md shows and explains them.
# Usage: cases/ship_deck_green_water/run.sh [MPS] [OUT]   (defaults: build/bin/mps, out/ship_deck_green_water)
# One thread unless OMP_NUM_THREADS says otherwise (the runs of README.md took one each).
set -e
here=$(cd "$(dirname "$0")" && pwd)
mps=${1:-build/bin/mps}
out=${2:-out/ship_deck_green_water}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
mkdir -p "$out"
gmsh "$here/ship_deck.geo" -2 -o "$out/ship_deck.stl" >/dev/null
"$mps" run "$here/case.json" --out "$out/3d"
"$mps" run "$here/case_2d.json" --out "$out/2d"
# Rendering needs an X display: a private Xvfb (scripts/with_display.sh says why).
"$here/../../scripts/with_display.sh" pvpython "$here/plot_results.py" "$out/3d" --section "$out/2d" \
  --geometry "$out/ship_deck.stl" --out "$out/pictures"
