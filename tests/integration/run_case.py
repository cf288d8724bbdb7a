"""Helpers shared by the integration tests: run `mps run`, read what it wrote."""
import csv
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases"))
from run_folder import frames, read_frame  # noqa: E402


def run_mps(mps, case, out, *extra):
    """Runs a case into a fresh folder; returns (exit code, stderr)."""
    shutil.rmtree(out, ignore_errors=True)
    command = [mps, "run", case, "--out", out, "--quiet", *extra]
    done = subprocess.run(command, capture_output=True, text=True)
    return done.returncode, done.stderr


def summary(out):
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def probe_history(out, column):
    with open(os.path.join(out, "probes.csv")) as f:
        rows = list(csv.DictReader(f))
    return [float(r["time"]) for r in rows], [float(r[column]) for r in rows]


def time_average(times, values, start):
    picked = [v for t, v in zip(times, values) if t >= start]
    return sum(picked) / len(picked)


def last_frame(out):
    """Points and point arrays of the last frame listed in particles.pvd."""
    return read_frame(frames(out)[-1][1])


class Checks:
    """Collects failed checks so one run reports all of them, then exits non-zero."""

    def __init__(self):
        self.failures = []

    def expect(self, condition, message):
        print(("ok:   " if condition else "FAIL: ") + message)
        if not condition:
            self.failures.append(message)

    def finish(self):
        sys.exit(1 if self.failures else 0)
