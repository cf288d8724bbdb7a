"""SPHERIC Test 2 (cases/spheric_test2) at l0 = 0.04 m to t = 1.0 s, against the l0 0.02 run.

- the run completes to 1.0 s (a blow-up, a stop or a failed solve fails the test);
- the water's arrival at H2 (> 1 cm), P1's onset (> 500 Pa) and P1's mean over MEAN_S, each within its
  bound of the l0 0.02 run's value (REFERENCE_002). A bound is the 0.04 run's difference from the 0.02 run
  plus the round-off scatter of the 0.04 run (the same run with dt x (1 + 1e-7)), rounded up: the 0.04
  run's own resolution error is inside it, a change of the physics (gravity, the box's place) beyond it.
  The numbers are in cases/spheric_test2/README.md ("The CTest's bounds"); the experiment is printed beside.

usage: pvpython spheric_test2_check.py MPS OUT [--set KEY=VALUE ...] [--run-done]
--set: a further case setting (e.g. a seeded error); --run-done: OUT already holds the run this script
made (with the same --set): it is checked, not run again.
"""
import argparse
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
CASE_DIR = os.path.join(HERE, "..", "..", "cases", "spheric_test2")
sys.path.insert(0, CASE_DIR)
sys.path.insert(0, os.path.join(HERE, "..", "integration"))
import spheric_metrics as metrics  # noqa: E402
from run_case import Checks  # noqa: E402

L0, DT, END = 0.04, 0.0024, 1.0     # dt: case.json's 0.2 l0 / sqrt(2 g H) at this l0
MEAN_S = (0.6, 1.0)                 # P1's mean over the part of the quasi-steady flow a 1.0 s run has
# The l0 0.02 run's value and each bound (README.md, "The CTest's bounds"): the 0.04 run's difference from
# it plus the 0.04 run's round-off scatter (none in the two timings, one sample of 2.4 ms allowed for a
# reading that a round-off flip moves by a step), rounded up:
#   H2 arrival: 0.04 run 0.3792 s, 0.02 run 0.3756 s: 0.0036 + 0.0024 -> 0.01 s;
#   P1 onset:   0.04 run 0.4320 s, 0.02 run 0.4260 s: 0.0060 + 0.0024 -> 0.01 s;
#   P1 mean:    0.04 run 3435 Pa, 0.02 run 4196 Pa (dt x (1 + 1e-7): 3441 Pa): 761 + 6 -> 800 Pa. Not
#               converged (18 % between the two l0; the experiment's 3662 Pa lies between them): a guard
#               against a gross error of the flow after the impact, not an accuracy bound.
REFERENCE_002 = {"H2_arrival_s": (0.3756, 0.01), "P1_onset_s": (0.426, 0.01), "P1_mean_pa": (4196.0, 800.0)}


def arguments():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("mps")
    p.add_argument("out")
    p.add_argument("--set", dest="settings", action="append", default=[])
    p.add_argument("--run-done", action="store_true")
    return p.parse_args()


def run(a):
    command = [a.mps, "run", os.path.join(CASE_DIR, "case.json"), "--out", a.out, "--quiet",
               "--set", f"l0={L0}", "--set", f"time.dt={DT}", "--set", f"time.end={END}",
               "--set", "time.output_interval=0.5"]
    for setting in a.settings:
        command += ["--set", setting]
    print(" ".join(command), flush=True)
    code = 0 if a.run_done else subprocess.run(command).returncode
    with open(os.path.join(a.out, "summary.json")) as f:
        return code, json.load(f)


def readings(series):
    """The three checked readings of a probes.csv series or of the experiment (same keys)."""
    t = series["time"]
    picked = metrics.window(t, *MEAN_S)
    return {"H2_arrival_s": metrics.first_time(t, series["H2"], metrics.ARRIVAL_M),
            "P1_onset_s": metrics.first_time(t, series["P1"], metrics.ONSET_PA),
            "P1_mean_pa": float(series["P1"][picked].mean()) if picked.any() else math.nan}


def main():
    a = arguments()
    checks = Checks()
    code, summary = run(a)
    checks.expect(code == 0 and summary["status"] == "completed" and summary["simulated_time_s"] >= END - 1e-9,
                  f"the run completes to {END} s (exit {code}, status {summary['status']!r}, "
                  f"t = {summary['simulated_time_s']:.4f} s)")
    if code != 0:
        checks.finish()
    got = readings(metrics.read_probes(a.out))
    seen = readings(metrics.read_experiment())
    for key, (reference, bound) in REFERENCE_002.items():
        checks.expect(abs(got[key] - reference) <= bound,
                      f"{key}: {got[key]:.4f}, l0 0.02 run {reference:.4f}, bound {bound} "
                      f"(experiment {seen[key]:.4f})")
    checks.finish()


if __name__ == "__main__":
    main()
