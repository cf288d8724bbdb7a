"""Issue 7 checks of the mps command on the coarse dam break (cases/dam_break_2d/case_small.json):
- a dt above the Courant bound is warned about on stderr and in summary.json "warnings", a small
  one is not;
- time.adaptive keeps the Courant number at its target (within the 10 % that the speed can grow
  beyond next_dt()'s estimate in one step) and writes frames at the output times exactly;
- output.fields writes only the arrays asked for; a field name that does not exist exits 2.

usage: python3 time_step_and_output_check.py MPS CASE WORKDIR
"""
import json
import os
import re
import shutil
import subprocess
import sys

mps, case, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []


def run(name, *settings):
    out = os.path.join(work, name)
    command = [mps, "run", case, "--out", out, "--quiet", "--preset", "paper-divergence"]
    for s in settings:
        command += ["--set", s]
    done = subprocess.run(command, capture_output=True, text=True)
    summary = None
    if os.path.exists(os.path.join(out, "summary.json")):
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
    return done, summary, out


def check(condition, what):
    if not condition:
        failures.append(what)


# Warnings: l0 = 0.024 m, H = 0.6 m: the Courant bound C = 0.3 is dt <= 2.1 ms.
done, summary, _ = run("too_large_dt", "time.dt=0.004", "time.end=0.004", "time.output_interval=0.004")
courant_lines = [line for line in done.stderr.splitlines() if "warning" in line and "Courant" in line]
check(len(courant_lines) == 1, f"one Courant warning line for dt = 4 ms, got: {done.stderr!r}")
check(summary and any("Courant" in w for w in summary["warnings"]), "summary.json lists the Courant warning")
done, summary, _ = run("good_dt", "time.dt=0.0005", "time.end=0.002", "time.output_interval=0.002")
check("warning" not in done.stderr, f"no warning for dt = 0.5 ms, got: {done.stderr!r}")
check(summary and summary["warnings"] == [], "summary.json has no warnings for dt = 0.5 ms")
check(summary and "linear_solver" in summary["models"] and summary["models"]["pressure"]["name"] == "mixed",
      "summary.json lists the active models")

# Adaptive dt: the column falls and speeds up; frames at 0, 0.05, ..., 0.3 s exactly.
target = 0.2
done, summary, out = run("adaptive", "time.end=0.3", "time.output_interval=0.05",
                         f'time.adaptive={{"courant": {target}, "max_dt": 0.004}}')
check(done.returncode == 0, f"the adaptive run completes: {done.stderr!r}")
if summary:
    # The step's pressure gradient and collisions add speed that next_dt() cannot foresee: 4.7 % with eq. 18's
    # least-pressure ties taken in cell order, 8.6 % with them taken by index (issue 27), 6.6 % with eq. 16.
    check(summary["max_courant"] <= 1.10 * target, f"max Courant {summary['max_courant']} above {target}")
    # The last output time is 6 x 0.05 (= 0.30000000000000004 in doubles), as the frames are.
    check(summary["simulated_time_s"] == 6 * 0.05, f"the run ends at 6 x 0.05 s exactly: {summary['simulated_time_s']!r}")
with open(os.path.join(out, "particles.pvd")) as f:
    times = [float(t) for t in re.findall(r'timestep="([^"]+)"', f.read())]
expected = [0.05 * k for k in range(7)]
check(len(times) == len(expected) and all(abs(a - b) <= 1e-12 for a, b in zip(times, expected)),
      f"frames at the output times exactly: {times}")

# Output fields: only pressure and type in the frames.
done, summary, out = run("fields", "time.dt=0.0014", "time.end=0.0028", "time.output_interval=0.0028",
                         'output.fields=["pressure", "type"]')
with open(os.path.join(out, "particles_000001.vtp"), "rb") as f:
    header = f.read(4096).decode("latin-1")
names = set(re.findall(r'<DataArray[^>]*Name="([^"]+)"', header.split("<Points>")[0]))
check(names == {"pressure", "type"}, f"frame arrays {sorted(names)} are not pressure and type")
done, _, _ = run("bad_field", 'output.fields=["pressure", "vorticity"]')
check(done.returncode == 2 and "output.fields.1" in done.stderr, f"unknown field: exit 2 naming it: {done.stderr!r}")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
