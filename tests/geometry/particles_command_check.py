"""mps particles on a cut (open) STL exits 2 with one line naming the file, the
problem and where; on the closed cube it writes the layers as a .vtp file.
Usage: particles_command_check.py MPS OUT_DIR"""
import os
import shutil
import subprocess
import sys

mps, out = sys.argv[1], sys.argv[2]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)


data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")
# A 0.2 m cube, and the same cube without its top (z = 0.2) face.
cut, box = os.path.join(data, "open_box.stl"), os.path.join(data, "box.stl")
failures = []

run = subprocess.run([mps, "particles", cut, "--l0", "0.02", "--layers", "2,2", "--out",
                      os.path.join(out, "cut.vtp")], capture_output=True, text=True)
lines = run.stderr.strip().splitlines()
if run.returncode != 2:
    failures.append("open STL: exit %d, expected 2" % run.returncode)
if len(lines) != 1 or not lines[0].startswith("mps: " + cut + ": not closed: 4 border edges, e.g. near ("):
    failures.append("open STL: message %r" % run.stderr)
if os.path.exists(os.path.join(out, "cut.vtp")):
    failures.append("open STL: a .vtp was written")

vtp = os.path.join(out, "box.vtp")
run = subprocess.run([mps, "particles", box, "--l0", "0.02", "--layers", "2,2", "--out", vtp],
                     capture_output=True, text=True)
if run.returncode != 0 or not os.path.getsize(vtp) > 0:
    failures.append("closed STL: exit %d (%s), no .vtp" % (run.returncode, run.stderr.strip()))

print("\n".join(failures) or "ok")
sys.exit(1 if failures else 0)
