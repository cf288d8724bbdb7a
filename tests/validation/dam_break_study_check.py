"""The dam-break study (cases/dam_break_2d/study.py) at l0 = 0.024 m, checked against the issue-4
bounds widened by half (the coarse study; the l0 = 0.012 m one is the README's main job).

paper-original and paper-divergence, each:
- the dam break runs past the plateau window (t* 5.3) and the surge-front case completes;
- surge front: RMS relative error against Koshizuka & Oka (1996) over T in [0.5, 3.1] <= 1.5 x 15 %;
- at 0.12 m on the right wall (P012, where PySPH's Buchner example reads P1: y = 0.2 H) against
  Buchner's P1: |arrival error| <= 1.5 x 0.3 in t*, |plateau error| <= 1.5 x 25 %;
- at 0.16 m (P) the experiment's curve is not the reference: converged 2D solvers read it late
  and low there (docs/validation.md, "What the experiment's curve is at 0.16 m": the
  incompressible delta-SPH of De Courcy et al. 2024 at H/400 arrives at t* 2.85 with a plateau
  of 0.356 p*, TrixiParticles' WCSPH and EDAC at H/400 at 2.82 with 0.350 and 0.354), so P is
  held to that converged solution with the same widened bounds: |arrival - 2.85| <= 0.45,
  |plateau / 0.356 - 1| <= 37.5 %.
paper-wc is run and printed (the review's finding is judged on the issue, not asserted).

usage: pvpython dam_break_study_check.py MPS OUT [--study-done]
--study-done: OUT already holds the study at this l0 (`study.py --out OUT --l0 0.024 --no-render`, as the
standalone-clone test runs it): it is checked, not run again.
"""
import argparse
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
STUDY = os.path.join(HERE, "..", "..", "cases", "dam_break_2d")
sys.path.insert(0, STUDY)
sys.path.insert(0, os.path.join(HERE, "..", "integration"))
import study  # noqa: E402
from run_case import Checks  # noqa: E402

WIDENING = 1.5
ARRIVAL_TSTAR, PLATEAU_RELATIVE, FRONT_RMS = 0.3 * WIDENING, 0.25 * WIDENING, 0.15 * WIDENING
PLATEAU_WINDOW_END = 5.3
CONVERGED_AT_016 = {"arrival_tstar": 2.85, "plateau_pstar": 0.356}  # De Courcy et al. 2024, H/400
L0 = 0.024  # the spacing these bounds are for

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("mps")
parser.add_argument("out")
parser.add_argument("--study-done", action="store_true", help="check the study already in OUT")
a = parser.parse_args()
if not a.study_done:
    sys.argv = ["study.py", "--mps", a.mps, "--out", a.out, "--l0", str(L0), "--no-render"]
    study.main()
with open(os.path.join(a.out, "validation.json")) as f:
    results = json.load(f)

checks = Checks()
for preset in ("paper-original", "paper-divergence"):
    r = results[preset]
    checks.expect(math.isclose(r["l0"], L0), f"{preset}: run at l0 {r['l0']} (the bounds are for {L0})")
    checks.expect(r["simulated_tstar"] > PLATEAU_WINDOW_END,
                  f"{preset}: dam break past t* {PLATEAU_WINDOW_END} ({r['simulated_tstar']:.2f}, {r['status']})")
    checks.expect(r["surge_status"] == "completed", f"{preset}: surge front completed ({r['surge_status']})")
    checks.expect(r["front_rms_relative_error"] <= FRONT_RMS,
                  f"{preset}: front RMS {100 * r['front_rms_relative_error']:.1f} % <= {100 * FRONT_RMS:.1f} %")
    low = r["P012"]
    checks.expect(abs(low["arrival_error_tstar"]) <= ARRIVAL_TSTAR,
                  f"{preset}: P012 arrival error {low['arrival_error_tstar']:+.2f} within +-{ARRIVAL_TSTAR:.2f}")
    checks.expect(abs(low["plateau_relative_error"]) <= PLATEAU_RELATIVE,
                  f"{preset}: P012 plateau error {100 * low['plateau_relative_error']:+.0f} % within "
                  f"+-{100 * PLATEAU_RELATIVE:.1f} %")
    p = r["P"]
    arrival = p["arrival_tstar"] - CONVERGED_AT_016["arrival_tstar"]
    plateau = p["plateau_mean_pstar"] / CONVERGED_AT_016["plateau_pstar"] - 1.0
    checks.expect(abs(arrival) <= ARRIVAL_TSTAR,
                  f"{preset}: P arrival {p['arrival_tstar']:.2f} vs converged 2D {CONVERGED_AT_016['arrival_tstar']} "
                  f"({arrival:+.2f}; vs experiment {p['arrival_error_tstar']:+.2f})")
    checks.expect(abs(plateau) <= PLATEAU_RELATIVE,
                  f"{preset}: P plateau {p['plateau_mean_pstar']:.3f} vs converged 2D {CONVERGED_AT_016['plateau_pstar']} "
                  f"({100 * plateau:+.0f} %; vs experiment {100 * p['plateau_relative_error']:+.0f} %)")
wc = results["paper-wc"]
print(f"paper-wc (reported): {wc['status']}; P arrival {wc['P']['arrival_error_tstar']:+.2f}, plateau "
      f"{100 * wc['P']['plateau_relative_error']:+.0f} %; P012 {wc['P012']['arrival_error_tstar']:+.2f}, "
      f"{100 * wc['P012']['plateau_relative_error']:+.0f} %; front RMS {100 * wc['front_rms_relative_error']:.1f} %")
checks.finish()
