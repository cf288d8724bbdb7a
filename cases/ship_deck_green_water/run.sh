#!/bin/sh
# Runs the ship-deck green-water case (3D, then its 2D centreline section) and
# writes the deckhouse pressure histories and snapshots of the flow.
# Usage: cases/ship_deck_green_water/run.sh [MPS] [OUT]   (defaults: build/bin/mps, out/ship_deck_green_water)
set -e
here=$(cd "$(dirname "$0")" && pwd)
mps=${1:-build/bin/mps}
out=${2:-out/ship_deck_green_water}
mkdir -p "$out"
# ship_deck.step is committed (small text); its STL export is made here, for a look or for an STL case.
if command -v gmsh >/dev/null; then gmsh "$here/ship_deck.geo" -2 -o "$out/ship_deck.stl" >/dev/null; fi
"$mps" particles "$here/ship_deck.step" --l0 0.02 --layers 2,2 --out "$out/ship_deck_layers.vtp"
"$mps" run "$here/case.json" --out "$out/3d"
"$mps" run "$here/case_2d.json" --out "$out/2d"
# Rendering needs an X display: a private Xvfb (scripts/with_display.sh says why).
"$here/../../scripts/with_display.sh" pvpython "$here/plot_results.py" "$out/3d" "$out/2d"
