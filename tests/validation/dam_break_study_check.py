"""The dam-break study (cases/dam_break_2d/study.py) at l0 = 0.024 m against the converged 2D solution
(issue 26: the mean of TrixiParticles' WCSPH and EDAC at H/400, at the wall sensors S6, S30, S60, S160).

paper-original and accurate, each:
- the run is at l0 0.024 (the bounds are for it) and the dam break completes to t* 7.5 (a run that stops
  before that, or blows up, has failed the comparison); the surge-front case completes;
- every sensor's metrics against the converged reference are printed (arrival, first peak, plateau, RMS,
  noise), with the front against the H/400 runs' front and the experiments' (Buchner P012/P, Koshizuka &
  Oka) beside;
- the accuracy bounds of BOUNDS below, each justified there from the convergence table.
paper-divergence (a third low below 60 mm: docs/validation.md) and paper-wc are run and printed.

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
import dam_break_metrics as metrics  # noqa: E402
import study  # noqa: E402
from run_case import Checks  # noqa: E402

L0 = 0.024  # the spacing these bounds are for
CHECKED = ("paper-original", "accurate")
# The accuracy bounds at l0 0.024 (H/25) against the converged reference, per preset and sensor; None:
# printed, not checked. Each is the preset's own error at this l0 in the convergence table
# (docs/validation.md, "Convergence in l0"), whose errors fall with l0, plus the scatter of the same run
# with dt changed by 1e-7 (the chaos of the impact: "Reading the numbers"), rounded up:
#   accurate (at its C 0.2): plateau -1..-7 / -7..-10 / -6..-10 / -14..-20 % over three runs (its own, dt
#                   x (1 + 1e-7), the trade-off grid's), arrival +0.13 / +0.11 / +0.07 t*: plateau 10 % at
#                   6 mm, 15 % at 30 and 60 mm, 25 % at 160 mm, arrival 0.25 t*;
#   paper-original: plateau -7 / -10 / -13 / -1 % (scatter up to 11 points: 160 mm moved to +10 %),
#                   arrival +0.16 / +0.19 / +0.17 t* (scatter 0.2 at 160 mm): plateau 20 %, arrival 0.3 t*.
# The arrival at 160 mm is a one-particle jet's (issue 26): printed, not checked. The front against the
# H/400 runs' front: 3.1 % for both; bound 5 %, beyond which the surge itself is wrong.
#   arrival_tstar:  |arrival - reference arrival| in t*
#   plateau:        |plateau / reference plateau - 1| (a fraction: 0.10 is 10 %)
#   rms_pstar:      RMS of the moving average against the reference's over t* 2.0-7.0, in p*
#   noise_pstar:    noise index (RMS of raw minus moving average over t* 3.5-5.5), in p*
#   front:          RMS relative error of the dam-break front against the H/400 runs' front (a fraction)


def bounds(arrival, plateau):
    """plateau: the bound of each sensor, S6, S30, S60, S160 in order."""
    sensors = {sensor: {"arrival_tstar": arrival, "plateau": bound, "rms_pstar": None, "noise_pstar": None}
               for sensor, bound in zip(metrics.SENSORS, plateau)}
    sensors["S160"]["arrival_tstar"] = None
    return {"sensors": sensors, "front": 0.05}


BOUNDS = {"accurate": bounds(0.25, (0.10, 0.15, 0.15, 0.25)), "paper-original": bounds(0.3, (0.20,) * 4)}


def within(checks, bound, value, what):
    """Checks |value| <= bound where a bound is set; prints the value either way."""
    if bound is None:
        print(f"  {what}: {value:+.3f} (no bound yet)")
    else:
        checks.expect(math.isfinite(value) and abs(value) <= bound, f"{what}: {value:+.3f} within +-{bound}")


def main():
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
    key = study.l0_key(L0)
    for preset in CHECKED + ("paper-divergence", "paper-wc"):
        runs = results["runs"].get(preset, {})
        checked = preset in CHECKED
        if key not in runs:
            if checked:
                checks.expect(False, f"{preset}: the study has a run at l0 {key} ({sorted(runs)})")
            continue
        r = runs[key]
        print(f"{preset} at l0 {key}{'' if checked else ' (reported)'}: {r['status']}, t* {r['simulated_tstar']:.2f}, "
              f"{r['wall_time_s']:.0f} s")
        for sensor, m in r["sensors"].items():
            print(f"  {sensor}: arrival {m['arrival_tstar']:.2f} ({m['arrival_error_tstar']:+.2f} vs "
                  f"{m['reference_arrival_tstar']:.2f}), peak {m['peak_pstar']:.2f} at {m['peak_tstar']:.2f} "
                  f"({m['reference_peak_pstar']:.2f}), plateau {m['plateau_pstar']:.3f} "
                  f"({100 * m['plateau_relative_error']:+.1f} % vs {m['reference_plateau_pstar']:.3f}), "
                  f"RMS {m['rms_pstar']:.3f}, noise {m['noise_index_pstar']:.3f}")
        front = r["front"]
        print(f"  front vs H/400: RMS {100 * front['front_converged_rms_relative_error']:.2f} % "
              f"(mean {100 * front['front_converged_mean_relative_error']:+.2f} %, {front['front_frames_compared']} frames); "
              f"surge front vs Koshizuka & Oka {100 * r['front_rms_relative_error']:.1f} %")
        print(f"  beside (experiment, Buchner P1): P012 arrival {r['P012']['arrival_error_tstar']:+.2f}, plateau "
              f"{100 * r['P012']['plateau_relative_error']:+.0f} %; P arrival {r['P']['arrival_error_tstar']:+.2f}, "
              f"plateau {100 * r['P']['plateau_relative_error']:+.0f} %")
        if not checked:
            continue
        checks.expect(math.isclose(r["l0"], L0), f"{preset}: run at l0 {r['l0']} (the bounds are for {L0})")
        checks.expect(r["simulated_tstar"] >= metrics.COMPLETE_TSTAR - 1e-6 and r["status"] == "completed",
                      f"{preset}: dam break completes to t* {metrics.COMPLETE_TSTAR} "
                      f"({r['simulated_tstar']:.2f}, {r['status']})")
        checks.expect(r["surge_status"] == "completed", f"{preset}: surge front completed ({r['surge_status']})")
        for sensor, m in r["sensors"].items():
            b = BOUNDS[preset]["sensors"][sensor]
            within(checks, b["arrival_tstar"], m["arrival_error_tstar"], f"{preset} {sensor} arrival error (t*)")
            within(checks, b["plateau"], m["plateau_relative_error"], f"{preset} {sensor} plateau error")
            within(checks, b["rms_pstar"], m["rms_pstar"], f"{preset} {sensor} RMS (p*)")
            within(checks, b["noise_pstar"], m["noise_index_pstar"], f"{preset} {sensor} noise index (p*)")
        within(checks, BOUNDS[preset]["front"], front["front_converged_rms_relative_error"],
               f"{preset} front RMS vs H/400")
    checks.finish()


if __name__ == "__main__":
    main()
