"""Checkpoints and resume (issue 8): a run killed (SIGKILL) at random steps and resumed,
or stopped by SIGTERM, by a full disk or by its wall-time limit and resumed, ends with the
same frames (every array, bit for bit) and the same probes.csv as the uninterrupted run.
Every moment of the killed run's folder is valid: probes.csv has whole rows, particles.pvd
parses and names frames that exist.

usage: python3 resume_after_kill_check.py MPS CASE WORKDIR [SEED]
The kill points are drawn from SEED, else from $MPS_TEST_SEED, else from the clock; the seed is printed
first, so that a failure can be run again with the same kill points.
"""
import os
import random
import resource
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import numpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "integration"))
from run_case import Checks, read_frame  # noqa: E402

mps, case, work = sys.argv[1:4]
seed = int(sys.argv[4] if len(sys.argv) > 4 else os.environ.get("MPS_TEST_SEED", time.time_ns()))
print(f"seed {seed} (rerun with: MPS_TEST_SEED={seed}, or SEED as the 4th argument)", flush=True)
rng = random.Random(seed)
# Bit for bit needs one thread count; one keeps the test fast on a loaded machine (MPS_TEST_THREADS).
environment = dict(os.environ, OMP_NUM_THREADS=os.environ.get("MPS_TEST_THREADS", "1"))
checks = Checks()
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)


def start(*arguments, **options):
    return subprocess.Popen([mps, "run", *arguments, "--quiet"], env=environment, stderr=subprocess.PIPE,
                            text=True, **options)


def probe_rows(out):
    try:
        with open(os.path.join(out, "probes.csv")) as f:
            return f.read().count("\n") - 1
    except FileNotFoundError:
        return 0


def frames(out):
    """(time, file) of every frame particles.pvd lists."""
    index = ET.parse(os.path.join(out, "particles.pvd")).getroot()
    return [(d.get("timestep"), d.get("file")) for d in index.find("Collection").findall("DataSet")]


def frame_arrays(path):
    points, arrays = read_frame(path)
    arrays["points"] = points
    return arrays


def folder_is_valid(out, what):
    with open(os.path.join(out, "probes.csv")) as f:
        text = f.read()
    lines = text.split("\n")
    width = lines[0].count(",")
    whole = text.endswith("\n") and all(line.count(",") == width for line in lines[:-1])
    checks.expect(whole, f"{what}: probes.csv holds whole rows only ({len(lines) - 2} rows)")
    listed = frames(out) if os.path.exists(os.path.join(out, "particles.pvd")) else []
    checks.expect(all(os.path.exists(os.path.join(out, f)) for _, f in listed),
                  f"{what}: particles.pvd parses and its {len(listed)} frames exist")


def same_as_reference(out, what):
    with open(os.path.join(reference, "probes.csv"), "rb") as a, open(os.path.join(out, "probes.csv"), "rb") as b:
        checks.expect(a.read() == b.read(), f"{what}: probes.csv is byte for byte the uninterrupted run's")
    listed = frames(out)
    checks.expect(listed == frames(reference), f"{what}: particles.pvd lists the same {len(listed)} frames")
    differing = []
    for _, name in frames(reference):
        mine = os.path.join(out, name)
        if not os.path.exists(mine):
            differing.append(name + " (missing)")
            continue
        ours, theirs = frame_arrays(mine), frame_arrays(os.path.join(reference, name))
        if ours.keys() != theirs.keys() or not all(numpy.array_equal(ours[k], theirs[k]) for k in ours):
            differing.append(name)
    checks.expect(not differing, f"{what}: every array of every frame is identical" +
                  (f" (differ: {differing[:3]})" if differing else ""))
    stray = sorted(f for f in os.listdir(out) if f.endswith(".vtp") and f not in dict((b, a) for a, b in listed))
    checks.expect(not stray, f"{what}: no frame beyond the index ({stray[:3]})")


def resume_to_end(out, what):
    done = subprocess.run([mps, "run", "--resume", out, "--quiet"], env=environment, capture_output=True, text=True)
    checks.expect(done.returncode == 0, f"{what}: the resumed run completes (exit {done.returncode}) {done.stderr.strip()}")


reference = os.path.join(work, "uninterrupted")
done = subprocess.run([mps, "run", case, "--out", reference, "--quiet"], env=environment, capture_output=True, text=True)
checks.expect(done.returncode == 0, f"the uninterrupted run completes ({done.stderr.strip()})")
total_rows = probe_rows(reference)


def kill_at(out, arguments, rows):
    """Starts `mps run arguments`, SIGKILLs it once probes.csv has `rows` rows; False if it ended first."""
    run = start(*arguments)
    while run.poll() is None and probe_rows(out) < rows:
        time.sleep(0.002)
    ended_first = run.poll() is not None
    run.kill()
    run.wait()
    return not ended_first


# SIGKILL at random steps, twice in one run (the second during the resumed part), then resume.
for trial in range(3):
    out = os.path.join(work, f"killed_{trial}")
    first = rng.randrange(15, total_rows // 2)
    second = rng.randrange(first + 10, total_rows - 5)
    killed = kill_at(out, [case, "--out", out], first)
    checks.expect(killed, f"trial {trial}: killed near row {first} of {total_rows} (at row {probe_rows(out)})")
    folder_is_valid(out, f"trial {trial}, after the kill")
    if trial == 0 and killed:
        killed_again = kill_at(out, ["--resume", out], second)
        checks.expect(killed_again, f"trial {trial}: its resumed run killed again near row {second}")
        folder_is_valid(out, f"trial {trial}, after the second kill")
    resume_to_end(out, f"trial {trial}")
    same_as_reference(out, f"trial {trial}")

# SIGTERM: a checkpoint at the end of the step, a clear line, exit 128 + 15; then resume.
out = os.path.join(work, "terminated")
run = start(case, "--out", out)
while run.poll() is None and probe_rows(out) < total_rows // 3:
    time.sleep(0.002)
run.send_signal(signal.SIGTERM)
_, stderr = run.communicate()
checks.expect(run.returncode == 128 + signal.SIGTERM and "--resume" in stderr and len(stderr.strip().splitlines()) == 1,
              f"SIGTERM: exit {run.returncode} with one line: {stderr.strip()}")
resume_to_end(out, "SIGTERM")
same_as_reference(out, "SIGTERM")

# limits.max_wall_minutes: each invocation checkpoints and exits 75 (EX_TEMPFAIL) once its
# time slot is spent, with one line; resumed again and again it ends as the uninterrupted run.
out = os.path.join(work, "time_slots")
slot = ["--set", "limits.max_wall_minutes=0.001"]  # 60 ms: several slots on any machine
run = subprocess.run([mps, "run", case, "--out", out, "--quiet", *slot], env=environment, capture_output=True, text=True)
checks.expect(run.returncode == 75 and "--resume" in run.stderr and len(run.stderr.strip().splitlines()) == 1,
              f"wall-time limit: exit {run.returncode} with one line: {run.stderr.strip()}")
slots = 1
while run.returncode == 75 and slots < 1000:  # a slot takes at least one step: the loop ends
    folder_is_valid(out, f"time slot {slots}")
    run = subprocess.run([mps, "run", "--resume", out, "--quiet"], env=environment, capture_output=True, text=True)
    slots += 1
checks.expect(run.returncode == 0 and slots > 2, f"wall-time limit: completed in {slots} slots (exit {run.returncode})")
same_as_reference(out, "wall-time limit")

# A full disk, made by a file-size limit (SIGXFSZ ignored, so writes fail with EFBIG): the run
# stops with exit 1 and one line, keeps its last checkpoint and resumes once there is room.
out = os.path.join(work, "disk_full")
limit = os.path.getsize(os.path.join(reference, "probes.csv")) * 2 // 3


def small_disk():
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))


run = start(case, "--out", out, preexec_fn=small_disk)
_, stderr = run.communicate()
checks.expect(run.returncode == 1 and "checkpoint is kept" in stderr and len(stderr.strip().splitlines()) == 1,
              f"full disk: exit {run.returncode} with one line: {stderr.strip()}")
folder_is_valid(out, "full disk")
resume_to_end(out, "full disk")
same_as_reference(out, "full disk")

# A completed run has nothing to resume; a damaged checkpoint is refused: exit 2, one line.
done = subprocess.run([mps, "run", "--resume", reference], env=environment, capture_output=True, text=True)
checks.expect(done.returncode == 2 and "no checkpoint" in done.stderr and len(done.stderr.strip().splitlines()) == 1,
              f"resume of a completed run: exit {done.returncode}: {done.stderr.strip()}")
out = os.path.join(work, "damaged")
kill_at(out, [case, "--out", out], total_rows // 2)
checkpoint = os.path.join(out, "checkpoint.bin")
with open(checkpoint, "r+b") as f:
    f.seek(os.path.getsize(checkpoint) // 2)
    byte = f.read(1)
    f.seek(-1, os.SEEK_CUR)
    f.write(bytes([byte[0] ^ 0xFF]))
done = subprocess.run([mps, "run", "--resume", out], env=environment, capture_output=True, text=True)
checks.expect(done.returncode == 2 and "checksum" in done.stderr and len(done.stderr.strip().splitlines()) == 1,
              f"damaged checkpoint: exit {done.returncode}: {done.stderr.strip()}")
checks.finish()
