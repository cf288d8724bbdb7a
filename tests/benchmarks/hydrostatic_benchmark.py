"""Benchmark of the hydrostatic tank (cases/hydrostatic): particle-steps per second,
time by phase and conjugate-gradient iterations with and without warm start, at
l0 = 0.02 and 0.01 m. Prints a Markdown table. Not a test: it asserts nothing.

usage: /usr/bin/python3 tests/benchmarks/hydrostatic_benchmark.py [--mps build/bin/mps] [--end 0.5]
"""
import argparse
import json
import os
import subprocess
import tempfile

parser = argparse.ArgumentParser()
parser.add_argument("--mps", default="build/bin/mps")
parser.add_argument("--case", default="cases/hydrostatic/case.json")
parser.add_argument("--end", type=float, default=0.5, help="simulated seconds per run")
parser.add_argument("--threads", default=os.environ.get("OMP_NUM_THREADS", ""))
args = parser.parse_args()

# dt scales with l0 (the case's dt = 1 ms at l0 = 0.02 m).
runs = [(l0, 0.001 * l0 / 0.02, warm) for l0 in (0.02, 0.01) for warm in (True, False)]
phases = ["neighbours", "explicit_terms", "pressure_assembly", "pressure_solve", "correction", "output"]
print(f"| l0 [m] | dt [s] | warm start | particles | steps | particle-steps/s | CG its mean / max | "
      + " | ".join(f"{p} [s]" for p in phases) + " |")
print("|" + "---|" * (7 + len(phases)))
env = dict(os.environ)
if args.threads:
    env["OMP_NUM_THREADS"] = args.threads
for l0, dt, warm in runs:
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([args.mps, "run", args.case, "--out", out, "--quiet", "--set", f"l0={l0}",
                        "--set", f"time.dt={dt}", "--set", f"time.end={args.end}",
                        "--set", f"time.output_interval={args.end}",
                        "--set", f"solver.linear_solver.warm_start={'true' if warm else 'false'}"],
                       check=True, env=env)
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
    its = s["solver_iterations"]
    print(f"| {l0} | {dt:g} | {'yes' if warm else 'no'} | {s['particles']['total']} | {s['steps']} | "
          f"{s['particle_steps_per_second']:.3g} | {its['mean']:.1f} / {its['max']} | "
          + " | ".join(f"{s['phases_s'].get(p, 0.0):.2f}" for p in phases) + " |")
