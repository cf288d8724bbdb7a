"""Bad input: exit code 2, exactly one line on stderr that names the problem (and,
where given, the values it is about), and nothing written (an earlier result in the
output folder stays as it was). The case is a 2D tank (cases/hydrostatic: 1 m x 0.8 m,
l0 0.02 m, a probe "bottom" on the floor).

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


def probes(*entries):
    return lambda d: d.update(probes=[dict(e) for e in entries])


BOTTOM = {"name": "bottom", "position": [0.5, 0.0]}
# A closed cube, 0.1 m a side, for `mps particles`.
cube = os.path.join(work, "cube.obj")
with open(cube, "w") as f:
    f.write("".join(f"v {x} {y} {z}\n" for x in (0, 0.1) for y in (0, 0.1) for z in (0, 0.1)))
    for a, b, c in ((1, 3, 4), (1, 4, 2), (5, 6, 8), (5, 8, 7), (1, 2, 6), (1, 6, 5),
                    (3, 7, 8), (3, 8, 4), (1, 5, 7), (1, 7, 3), (2, 4, 8), (2, 8, 6)):
        f.write(f"f {a} {b} {c}\n")


def run_case(path, *extra):
    # A short run: a check that no longer refuses shows as exit 0 at once, not as a time-out.
    return lambda out: ["run", path, "--out", out, "--set", "time.end=0.002", *extra]


# what: (the command's arguments given the output folder, the words the one line must hold)
cases = {
    "unknown solver name": (run_case(write_case("unknown_name.json", lambda d: d["solver"].update(linear_solver={"name": "gauss"}))), ["solver.linear_solver.name"]),
    "negative l0": (run_case(write_case("negative_l0.json", lambda d: d.update(l0=-0.02))), ["l0"]),
    "missing file": (run_case(os.path.join(work, "no_such_case.json")), ["no_such_case.json"]),
    "unknown key": (run_case(case, "--set", "time.ennd=1"), ["time.ennd"]),
    "unknown preset": (run_case(case, "--preset", "paper-nothing"), ["preset"]),
    # Issue 25: the policy for a solve that misses its tolerance has two values.
    "unknown on_unconverged": (run_case(case, "--set", 'solver.linear_solver.on_unconverged="ignore"'),
                               ["solver.linear_solver.on_unconverged", "'ignore'", "stop, warn"]),
    # A probe reads the nearest wall particle: 0.3 m above the floor that is 0.31 m away.
    "probe away from the walls": (run_case(write_case("probe_in_the_fluid.json", probes({"name": "mid", "position": [0.5, 0.3]}))),
                                  ["probes.mid", "0.31", "sensor radius plus a lattice cell's diagonal (0.0282843 m)"]),
    "probe name twice": (run_case(write_case("probe_twice.json", probes(BOTTOM, {"name": "bottom", "position": [0.2, 0.0]}))),
                         ["probes.1.name", "'bottom'", "unique"]),
    "probe named time": (run_case(write_case("probe_time.json", probes({"name": "time", "position": [0.5, 0.0]}))),
                         ["probes.0.name", "'time'"]),
    "probe named like a sensor column": (run_case(write_case("probe_sensor.json", probes(BOTTOM, {"name": "bottom_sensor", "position": [0.2, 0.0]}))),
                                         ["probes.1.name", "'bottom_sensor'"]),
    # probes[].kind: one of the core's kinds; a wall_pressure field on a water_height gauge is refused by name.
    "probe of an unknown kind": (run_case(write_case("probe_kind.json", probes({"name": "H", "kind": "wave", "position": [0.5, 0.0]}))),
                                 ["probes.0.kind", "'wave'", "wall_pressure, water_height"]),
    "water height with a sensor face": (run_case(write_case("gauge_sensor.json", probes({"name": "H", "kind": "water_height", "position": [0.5, 0.0], "sensor_radius": 0.01}))),
                                        ["probes.0.sensor_radius", "wall_pressure probe's field"]),
    # Fluid beside the tank falls out of the scene: refused, with the box and where.
    "fluid outside every tank": (run_case(write_case("fluid_outside.json", lambda d: d["geometry"]["fluid_boxes"].append({"min": [1.5, 0.0], "max": [1.7, 0.2]}))),
                                 ["geometry.fluid_boxes.1", "outside every tank"]),
    # mps particles applies the run limits: 0.1 m at l0 = 1e-5 m is some 1e12 lattice points.
    "mps particles past the particle limit": (lambda out: ["particles", cube, "--l0", "1e-5", "--layers", "2,2", "--out", os.path.join(out, "layers.vtp")],
                                              ["cube.obj", "limits.max_particles"]),
}

failures = 0
earlier = os.path.join(work, "earlier_result")
os.makedirs(earlier)
marker = os.path.join(earlier, "summary.json")
with open(marker, "w") as f:
    f.write('{"status": "completed"}\n')
for what, (arguments, words) in cases.items():
    try:
        done = subprocess.run([mps, *arguments(earlier)], capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:
        print(f"FAIL {what}: still running after 60 s")
        failures += 1
        continue
    lines = done.stderr.strip().splitlines()
    problems = []
    if done.returncode != 2:
        problems.append(f"exit code {done.returncode}, not 2")
    if len(lines) != 1:
        problems.append(f"{len(lines)} lines on stderr, not 1")
    problems += [f"the message does not name '{w}'" for w in words if w not in done.stderr]
    if sorted(os.listdir(earlier)) != ["summary.json"] or open(marker).read() != '{"status": "completed"}\n':
        problems.append("the earlier result was touched")
    status = "FAIL" if problems else "ok  "
    print(f"{status} {what}: {done.stderr.strip()} {'; '.join(problems)}")
    failures += bool(problems)
sys.exit(1 if failures else 0)
