#!/usr/bin/env bash
# The main job from a fresh Debian 12 machine: dependencies, build, then the paper's
# dam break (cases/dam_break_2d/study.py): every preset against the converged 2D solution, with
# its plots, pictures and validation.json in results/dam_break_2d/.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install_dependencies.sh"
"$root/scripts/build.sh"
cd "$root"
scripts/with_display.sh pvpython cases/dam_break_2d/study.py --mps build/bin/mps --out results/dam_break_2d "$@"
