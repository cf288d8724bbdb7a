"""Bad input: exit code 2, exactly one line on stderr that names the problem,
and nothing written (an earlier result in the output folder stays as it was).

usage: python3 bad_input_check.py MPS CASE WORKDIR
"""
import json
import os
import shutil
import subprocess
import sys

mps, case, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
with open(case) as f:
    good = json.load(f)


def write_case(name, change):
    document = json.loads(json.dumps(good))
    change(document)
    path = os.path.join(work, name)
    with open(path, "w") as f:
        json.dump(document, f)
    return path


cases = {
    "unknown solver name": (write_case("unknown_name.json", lambda d: d["solver"].update(linear_solver={"name": "gauss"})), [], "solver.linear_solver.name"),
    "negative l0": (write_case("negative_l0.json", lambda d: d.update(l0=-0.02)), [], "l0"),
    "missing file": (os.path.join(work, "no_such_case.json"), [], "no_such_case.json"),
    "unknown key": (case, ["--set", "time.ennd=1"], "time.ennd"),
    "unknown preset": (case, ["--preset", "paper-nothing"], "preset"),
}

failures = 0
earlier = os.path.join(work, "earlier_result")
os.makedirs(earlier)
marker = os.path.join(earlier, "summary.json")
with open(marker, "w") as f:
    f.write('{"status": "completed"}\n')
for what, (path, extra, field) in cases.items():
    done = subprocess.run([mps, "run", path, "--out", earlier, *extra], capture_output=True, text=True)
    lines = done.stderr.strip().splitlines()
    problems = []
    if done.returncode != 2:
        problems.append(f"exit code {done.returncode}, not 2")
    if len(lines) != 1:
        problems.append(f"{len(lines)} lines on stderr, not 1")
    if field not in done.stderr:
        problems.append(f"the message does not name '{field}'")
    if sorted(os.listdir(earlier)) != ["summary.json"] or open(marker).read() != '{"status": "completed"}\n':
        problems.append("the earlier result was touched")
    status = "FAIL" if problems else "ok  "
    print(f"{status} {what}: {done.stderr.strip()} {'; '.join(problems)}")
    failures += bool(problems)
sys.exit(1 if failures else 0)
