"""Issue 25: what `mps run` says is true, on a 2D tank (cases/hydrostatic: 1 m x 0.8 m, l0 0.02 m,
a probe "bottom" on the floor). One check a call:

- unconverged_stop: a pressure solve that cannot meet its tolerance (max_iterations 1) stops the run
  at step 1 with exit 1, one line giving the step, the residual and the advice; summary.json counts
  it (unconverged_solves 1, worst at step 1) and frame 0, the last good one, is kept.
- unconverged_warn: with solver.linear_solver.on_unconverged "warn" the run goes on (exit 0) and says
  at the end, on stderr and in summary.json's warnings, how many solves missed their tolerance.
- frame_times: with dt 0.003 s and an output interval of 0.01 s (not a multiple of dt) every frame's
  time in particles.pvd is the state's simulated time, a whole number of steps, and the same number
  that probes.csv gives for that state.
- fluid_over_a_wall: a fluid box reaching into the tank's wall is warned about (the wall keeps its
  lattice points, the fluid inside is as asked) and the run goes on.

usage: python3 run_reports_check.py MPS CASE WORKDIR CHECK
"""
import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

mps, case, work, which = sys.argv[1:5]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def run(*settings):
    out = os.path.join(work, "out")
    command = [mps, "run", case, "--out", out, "--quiet"]
    for s in settings:
        command += ["--set", s]
    done = subprocess.run(command, capture_output=True, text=True, timeout=300)
    summary = None
    if os.path.exists(os.path.join(out, "summary.json")):
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
    return done, summary, out


def frame_times(out):
    """The timestep attributes of particles.pvd, as written."""
    return [d.get("timestep") for d in ElementTree.parse(os.path.join(out, "particles.pvd")).iter("DataSet")]


def unconverged_stop():
    done, summary, out = run("solver.linear_solver.max_iterations=1", "time.end=0.01")
    lines = done.stderr.strip().splitlines()
    print(done.stderr.strip())
    check(done.returncode == 1, f"exit code {done.returncode} (expected 1)")
    check(len(lines) == 1, f"{len(lines)} lines on stderr (expected 1)")
    message = lines[-1] if lines else ""
    check(re.search(r"pressure solve did not converge at step 1 \(t = 0 s\): relative residual [0-9.e+-]+ after 1 "
                    r"iterations: it reached its iteration limit \(raise solver\.linear_solver\.max_iterations", message)
          is not None, "the line gives the step, the residual and the advice")
    check("last good frame is kept" in message, "the line says the last good frame is kept")
    check(summary is not None and summary["status"].startswith("stopped: pressure solve did not converge"),
          "summary.json's status says the solve did not converge")
    check(summary is not None and summary["unconverged_solves"] == 1, "summary.json counts one unconverged solve")
    worst = summary and summary["worst_unconverged_solve"]
    check(bool(worst) and worst["step"] == 1 and worst["relative_residual"] > 1e-8,
          f"summary.json's worst unconverged solve {worst} is step 1's, above the tolerance")
    check(frame_times(out) == ["0"] and os.path.exists(os.path.join(out, "particles_000000.vtp")),
          "frame 0 is kept, and only it")


def unconverged_warn():
    done, summary, out = run("solver.linear_solver.max_iterations=1", 'solver.linear_solver.on_unconverged="warn"',
                             "time.end=0.01")
    print(done.stderr.strip())
    check(done.returncode == 0, f"exit code {done.returncode} (expected 0)")
    steps = summary["steps"] if summary else -1
    check(steps == 10, f"{steps} steps (expected 10)")
    said = f"mps: warning: {steps} pressure solves did not converge and the run went on"
    check(said in done.stderr, "stderr says how many solves did not converge")
    check(summary is not None and summary["unconverged_solves"] == steps, "summary.json counts every step's solve")
    check(summary is not None and any("did not converge and the run went on" in w for w in summary["warnings"]),
          "summary.json's warnings say so")
    check(summary is not None and summary["status"] == "completed", "the run completed")


def frame_times_check():
    dt = 0.003
    done, summary, out = run(f"time.dt={dt}", "time.output_interval=0.01", "time.end=0.05")
    check(done.returncode == 0, f"exit code {done.returncode}: {done.stderr.strip()}")
    frames = frame_times(out)
    with open(os.path.join(out, "probes.csv")) as f:
        probe_times = [line.split(",")[0] for line in f.read().splitlines()[1:]]
    print("frame times:", frames)
    # ceil(t / dt) steps for t = 0, 0.01, ..., 0.05: 0, 4, 7, 10, 14, 17.
    check([round(float(t) / dt) for t in frames] == [0, 4, 7, 10, 14, 17], "one frame at each output time's step")
    check(all(float(t) == round(float(t) / dt) * dt for t in frames), "each frame's time is its step count times dt")
    check(all(t in probe_times for t in frames), "each frame's time is a time of probes.csv, as written")
    check(any(abs(float(t) / 0.01 - round(float(t) / 0.01)) > 1e-6 for t in frames),
          "the times are not the nominal output times (the check can see the difference)")


def fluid_over_a_wall():
    with open(case) as f:
        document = json.load(f)
    document["geometry"]["fluid_boxes"][0]["max"][0] = 1.03  # 1.5 l0 into the right wall's 2 + 2 layers
    overlap = os.path.join(work, "fluid_over_the_wall.json")
    with open(overlap, "w") as f:
        json.dump(document, f)
    out = os.path.join(work, "out")
    done = subprocess.run([mps, "run", overlap, "--out", out, "--quiet", "--set", "time.end=0.002"],
                          capture_output=True, text=True, timeout=300)
    print(done.stderr.strip())
    check(done.returncode == 0, f"exit code {done.returncode} (expected 0: warned, not refused)")
    check(re.search(r"mps: warning: geometry\.fluid_boxes\.0: overlaps a solid or a tank's walls; 30 of its lattice "
                    r"points were left to the wall", done.stderr) is not None,
          "stderr names the box and the 30 points (1 column of 30) the wall kept")


{"unconverged_stop": unconverged_stop, "unconverged_warn": unconverged_warn, "frame_times": frame_times_check,
 "fluid_over_a_wall": fluid_over_a_wall}[which]()
sys.exit(1 if failures else 0)
