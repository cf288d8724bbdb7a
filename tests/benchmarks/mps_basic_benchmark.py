"""MPS-Basic's dam break benchmark (issue 27, "Speed per particle: five times MPS-Basic on its own
dam break"): MPS-Basic's 2D dam break (tank interior 1.0 x 0.6 m, 2 wall and 2 dummy layers, water
column 0.25 x 0.5 m at the left, l0 = 0.005 m, dt = 0.2 ms, to t = 0.4 s, one output at the end)
written in our case format and run by our solver with four solver settings:

  (a) mps-basic-radii   --preset paper-original with MPS-Basic's radii (number density 3.1,
                        gradient 2.1, Laplacian 3.1 l0)
  (b) paper-original    the preset as it is (2.1, 2.1, 4.0 l0)
  (c) paper-divergence
  (d) accurate

each on 1 and 2 threads (OMP_NUM_THREADS). With --mps-basic PATH, MPS-Basic's own program runs the
same dam break (its input files, .prof and settings.yml, generated here from its generator's rules
at this l0) on the same thread counts, timed as a whole process: particle-steps/s = particles x
steps / wall seconds. Our rows give both our rate over the step phases (summary.json) and the
whole-process rate, which is the one compared with MPS-Basic's.

Prints two Markdown tables: (1) per run: particles, particle-steps/s on 1 and 2 threads, the 2/1
speedup, peak memory per particle (peak RSS less that of `mps list`, as solver_benchmark.py does),
mean CG iterations; (2) time by phase on 1 thread (summary.json phases_s) with, per phase, ns per
particle-step, the bytes a particle-step moves by a stated model (PHASE_MODEL below: a model, not
a measurement), the GB/s this gives and its ratio to the STREAM triad bandwidth that
build/bin/stream_probe measures in the same rounds on the same thread count.

Not a test: it asserts nothing. With --repeat N each configuration runs N times, the thread counts
and runs taking turns so that they see the same machine, and the tables give the fastest run of
each (other work can only slow a run down) with the range of all N.

usage: /usr/bin/python3 tests/benchmarks/mps_basic_benchmark.py [--mps build/bin/mps]
       [--mps-basic /tmp/mpsbasic-src/build/mps] [--stream-probe build/bin/stream_probe]
       [--end 0.4] [--threads 1,2] [--repeat 1] [--out DIR]
How to build MPS-Basic for --mps-basic: tests/benchmarks/README.md.
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import tempfile
import time

parser = argparse.ArgumentParser()
parser.add_argument("--mps", default="build/bin/mps")
parser.add_argument("--mps-basic", default="", metavar="PATH", help="MPS-Basic's mps program (optional)")
parser.add_argument("--stream-probe", default="", help="default: stream_probe beside --mps, else build/bin/stream_probe")
parser.add_argument("--end", type=float, default=0.4, help="simulated seconds of every run")
parser.add_argument("--threads", default="1,2")
parser.add_argument("--repeat", type=int, default=1, help="runs of each configuration; the tables give the fastest")
parser.add_argument("--out", default="", help="keep the run folders under this folder (default: a temporary one)")
args = parser.parse_args()

L0 = 0.005
DT = 0.0002
PHASES = ["neighbours", "explicit_terms", "pressure_assembly", "pressure_solve", "correction", "collision"]

# Our runs: name -> mps run arguments (over the case below).
RUNS = {
    "mps-basic-radii": ["--preset", "paper-original", "--set", "solver.radii.number_density=3.1",
                        "--set", "solver.radii.gradient=2.1", "--set", "solver.radii.laplacian=3.1"],
    "paper-original": ["--preset", "paper-original"],
    "paper-divergence": ["--preset", "paper-divergence"],
    "accurate": ["--preset", "accurate"],
}


def dam_break_case(end):
    """MPS-Basic's dam break in our case format. The solver block is overridden by each run's
    preset; the radii here are those the presets replace anyway."""
    return {
        "name": "mps_basic_dam_break",
        "description": "MPS-Basic's dam break: tank 1.0 x 0.6 m, water column 0.25 x 0.5 m",
        "dimension": 2,
        "l0": L0,
        "physics": {"density": 1000.0, "viscosity": 1.0e-6, "gravity": [0.0, -9.8]},
        "time": {"dt": DT, "end": end, "output_interval": end},
        "geometry": {
            "tanks": [{"min": [0.0, 0.0], "max": [1.0, 0.6], "wall_layers": 2, "dummy_layers": 2}],
            "fluid_boxes": [{"min": [0.0, 0.0], "max": [0.25, 0.5]}],
        },
        "solver": {
            "kernel": "koshizuka", "gradient": "pmin", "pressure": "pnd", "beta": 0.97, "collision": "koshizuka",
            "radii": {"number_density": 2.1, "gradient": 2.1, "laplacian": 2.1},
            "linear_solver": {"name": "cg", "preconditioner": "two_level_aggregation", "tolerance": 1e-8},
        },
    }


# ---------------------------------------------------------------------------------------------
# MPS-Basic's input: generator/generate_dambreak.cpp's rules (at its commit 334886f) at L0.
# ---------------------------------------------------------------------------------------------
GHOST, FLUID, WALL, DUMMY = 0, 1, 2, 3  # MPS-Basic's ParticleType numbers in a .prof file


def mps_basic_particles(l0):
    """(type, x, y) of MPS-Basic's dam break: a lattice from -4 l0 to the tank plus 4 l0, each
    point typed by the last of its generator's boxes (inclusive, to 1 % of l0) that holds it."""
    eps = 0.01 * l0

    def inside(x, y, xr, yr):
        return xr[0] - eps < x < xr[1] + eps and yr[0] - eps < y < yr[1] + eps

    particles = []
    for ix in range(round(0.0 / l0) - 4, round(1.0 / l0) + 5):
        for iy in range(round(0.0 / l0) - 4, round(0.6 / l0) + 5):
            x, y = ix * l0, iy * l0
            kind = GHOST
            if inside(x, y, (-4 * l0, 1.0 + 4 * l0), (-4 * l0, 0.6)):
                kind = DUMMY
            if inside(x, y, (-2 * l0, 1.0 + 2 * l0), (-2 * l0, 0.6)):
                kind = WALL
            if inside(x, y, (-4 * l0, 1.0 + 4 * l0), (0.6 - 2 * l0, 0.6)):  # the generator's top two rows
                kind = WALL
            if inside(x, y, (0.0, 1.0), (0.0, 0.6)):
                kind = GHOST
            if inside(x, y, (0.0, 0.25), (0.0, 0.5)):
                kind = FLUID
            if kind != GHOST:
                particles.append((kind, x, y))
    return particles


def mps_basic_settings(threads, end):
    """MPS-Basic's input/dambreak/settings.yml with this benchmark's l0, dt, end and one output at the
    end (numPhysicalCores is read but not used by its code: OMP_NUM_THREADS sets the threads)."""
    return f"""dim: 2
particleDistance: {L0}
dt: {DT}
endTime: {end}
outputPeriod: {end}
cflCondition: 0.3
numPhysicalCores: {threads}
domainMin: [-0.1, -0.1, 0.0]
domainMax: [1.1, 2.0, 0.0]
defaultDensity: 1000.0
kinematicViscosity: 1.0e-06
xyz-input: true
gravity: [0.0, -9.8, 0.0]
gravity-norm: 9.8
gravity-angle: 0
surfaceDetection-numberDensity-threshold: 0.97
surfaceDetection-particleDistribution: true
surfaceDetection-particleDistribution-threshold: 1.0
pressureCalculationMethod: Implicit
compressibility: 0.45e-09
relaxationCoefficientForPressure: 0.2
soundSpeed: 17.1
collisionDistanceRatio: 0.5
coefficientOfRestitution: 0.2
radiusRatioForNumberDensity: 3.1
radiusRatioForGradient: 2.1
radiusRatioForLaplacian: 3.1
particlesPath: ./input.prof
outputVtkInBinary: true
"""


def write_mps_basic_input(folder, threads, end):
    particles = mps_basic_particles(L0)
    with open(os.path.join(folder, "input.prof"), "w") as f:
        f.write(f"0\n{len(particles)}\n")
        for kind, x, y in particles:
            f.write(f"{kind} {x:.10g} {y:.10g} 0 0 0 0\n")
    with open(os.path.join(folder, "settings.yml"), "w") as f:
        f.write(mps_basic_settings(threads, end))
    return len(particles)


# ---------------------------------------------------------------------------------------------
# The bytes-moved model. A model, not a measurement: per particle-step, what each phase must read
# and write at least once from memory, from the quantities of summary.json (Q below). Per pair: a
# 4-byte neighbour index, 8 B per cached weight read, 24 B for the neighbour's position or velocity
# where the phase reads it; per particle: the Vec3 (24 B) and double (8 B) arrays it reads and
# writes. Type bytes, flags, temporaries kept in cache and the candidate pairs a search rejects
# are not counted, so it is a lower bound of the traffic, as reuse in cache would also make it an
# upper bound of what must come from DRAM: read its GB/s as "how far from streaming".
# Q: B builds (pair requests) a step; S searches a step; P listed pairs a particle (within the
# largest radius); V Verlet pairs a particle; pairs(re) = P (re / re_max)^d, the pairs within a
# smaller radius (uniform density): an operator at re reads only those (its class of the row,
# NeighbourSearch::end(i, re)); I CG iterations a step; rows = unknowns a particle (fluid and wall,
# dummies have none); at_r_star: pressure at the predicted positions.
# ---------------------------------------------------------------------------------------------
def stored_weights(q):
    """Each build stores, for each distinct radius, the weights of the pairs within it (8 B each)."""
    return sum(q.pairs(re) * 8 for re in q.distinct_radii)


PHASE_MODEL = {
    "neighbours": [
        # each build: the Verlet check reads position and the search's position (24 + 24 B)
        lambda q: q.B * 48,
        # each build: the filter reads every Verlet pair's index and its neighbour's position
        lambda q: q.B * q.V * (4 + 24),
        # each build: writes the listed pairs' indices, begin/end (8 + 8 B), the radius ends (4 B each)
        # and the weights within each radius
        lambda q: q.B * (q.P * 4 + 16 + 4 * (q.radii_count - 1) + stored_weights(q)),
        # each search: binning reads position, writes cell-ordered positions (24), cell slots (4 + 8),
        # and the search positions (24)
        lambda q: q.S * (24 + 24 + 12 + 24),
        # each search: the scan reads each Verlet pair's neighbour position, writes its index
        lambda q: q.S * q.V * (24 + 4),
        # at r*: start position copied (24 + 24), r* = r + dt u (24 + 48), the lost-particle check (24)
        lambda q: (48 + 72 + 24) if q.at_r_star else 0,
    ],
    "explicit_terms": [
        # viscous Laplacian: the index, weight and neighbour velocity of the pairs within re; from the
        # Verlet list (a step at r* without turbulence model): each Verlet pair's index and neighbour
        # position, the velocity of those within re; reads velocity, writes the acceleration
        lambda q: (q.V * (4 + 24) + q.pairs(q.re_lap) * 24 if q.viscous_on_verlet_list
                   else q.pairs(q.re_lap) * (4 + 8 + 24)) + 48,
        # a = nu a + g (24 + 24), u* = u + dt a (24 + 24 + 24)
        lambda q: 48 + 72,
    ],
    "collision": [
        # each pair's index, neighbour position and velocity (48): the Verlet list's at r*, the listed
        # pairs at r^n; reads position and velocity, writes velocity and position
        lambda q: (q.V if q.at_r_star else q.P) * (4 + 48) + 96,
        # the NaN checks of velocity and position, the fastest speed (24 each)
        lambda q: 72,
    ],
    "pressure_assembly": [
        # number density: the index and weight of the pairs within re; writes n (8)
        lambda q: q.pairs(q.re_nd) * (4 + 8) + 8,
        # free surface (pnd_beta): reads n, writes the flag (8 + 1)
        lambda q: 9,
        # lambda (corrected): the index, weight and neighbour velocity within re; writes lambda
        lambda q: q.pairs(q.re_lap) * (4 + 8 + 24) + 8,
        # source: reads n and velocity, writes the source (8 + 24 + 8)
        lambda q: 40,
        # matrix: twice (count, fill) the index and row number (4 + 4) within re, once the weight (8),
        # one entry (4 + 8) written each; per row: lambda, source, position read, right-hand side and
        # warm-start pressure written
        lambda q: q.pairs(q.re_lap) * (2 * 8 + 8 + 12) + q.rows * (8 + 8 + 24 + 8 + 16),
    ],
    "pressure_solve": [
        # per CG iteration: the matrix read three times (product and the two Gauss-Seidel sweeps of
        # the preconditioner: 12 B an entry plus the 8 B value of its column), entries = pairs within
        # the Laplacian's radius + the diagonal; about ten vector streams (8 B each) for the dot
        # products and updates. The coarse solve (one unknown per 3 x 3 cells) is not counted.
        lambda q: q.I * q.rows * (3 * (q.pairs(q.re_lap) + 1) * (12 + 8) + 10 * 8),
    ],
    "correction": [
        # least pressure (eq. 16/18): the index and neighbour pressure within re
        lambda q: q.pairs(q.re_grad) * (4 + 8),
        # gradient: the index, weight, neighbour position and pressure within re; reads position and
        # pressure, writes the acceleration
        lambda q: q.pairs(q.re_grad) * (4 + 8 + 24 + 8) + 24 + 8 + 24,
        # u += dt a (24 + 48), r = r0 + dt u (24 + 24 + 24, r0 the start position at r*)
        lambda q: 72 + 72,
        # the NaN checks, the fastest speed and the lost-particle check (24 each)
        lambda q: 4 * 24,
    ],
}


class ModelInputs:
    """The model's quantities (Q above) of one run, from its summary.json."""

    def __init__(self, summary):
        searches = summary["neighbour_searches"]
        steps = max(summary["steps"], 1)
        particles = summary["particles"]
        self.B = searches["requests"] / steps
        self.S = searches["searches"] / steps
        self.P = searches["pairs_per_particle"]
        self.V = searches["verlet_pairs_per_particle"]
        self.I = summary["solver_iterations"]["mean"]
        self.rows = (particles["fluid"] + particles["wall"]) / particles["total"]
        self.re_nd, self.re_grad, self.re_lap = summary["reference"]["re_m"]
        self.re_max = max(self.re_nd, self.re_grad, self.re_lap)
        self.distinct_radii = sorted({self.re_nd, self.re_grad, self.re_lap})
        self.radii_count = len(self.distinct_radii)
        self.dimension = summary["dimension"]
        self.at_r_star = summary["models"]["pressure"]["name"] in ("pnd", "pnd_highorder", "eos")
        # the viscous term then reads the Verlet list, unless a turbulence model needs rows at r^n
        self.viscous_on_verlet_list = self.at_r_star and summary["models"]["turbulence"]["name"] == "none"

    def pairs(self, re):
        return self.P * (re / self.re_max) ** self.dimension


def modelled_bytes(summary):
    """Bytes per particle-step of each phase by PHASE_MODEL."""
    q = ModelInputs(summary)
    return {phase: sum(term(q) for term in terms) for phase, terms in PHASE_MODEL.items()}


# ---------------------------------------------------------------------------------------------
# Running: solver_benchmark.py's conventions (os.wait4's peak RSS of the one child, fastest of N).
# ---------------------------------------------------------------------------------------------
def timed_run(command, env, cwd=None, stdout=subprocess.DEVNULL, stderr=None):
    """Runs command: (exit code, wall seconds of the whole process, its own peak resident memory)."""
    start = time.perf_counter()
    child = subprocess.Popen(command, env=env, cwd=cwd, stdout=stdout, stderr=stderr)
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - start
    return os.waitstatus_to_exitcode(status), wall, usage.ru_maxrss * 1024  # Linux reports kilobytes


def environment(threads):
    return dict(os.environ, OMP_NUM_THREADS=str(threads))


def run_ours(case_path, name, threads, folder):
    out = os.path.join(folder, f"{name}-t{threads}")
    shutil.rmtree(out, ignore_errors=True)
    command = [args.mps, "run", case_path, "--out", out, "--quiet"] + RUNS[name]
    code, wall, rss = timed_run(command, environment(threads))
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    if code != 0:
        print(f"<!-- {name} on {threads} threads: exit {code}, {summary.get('status')} -->")
    n = summary["particles"]["total"]
    return {"rate": summary["particle_steps_per_second"], "whole": n * summary["steps"] / wall,
            "rss": rss, "particles": n, "summary": summary}


def run_mps_basic(threads, folder):
    """MPS-Basic on its dam break: the rate over the whole process (load, steps, the two outputs)."""
    run_folder = os.path.join(folder, f"mps-basic-t{threads}")
    shutil.rmtree(run_folder, ignore_errors=True)
    os.makedirs(os.path.join(run_folder, "result"))  # its program wants the output folder to exist
    n = write_mps_basic_input(run_folder, threads, args.end)
    # It prints a line a step on stdout and on stderr: both to files, so that the terminal stays readable.
    with open(os.path.join(run_folder, "stdout.txt"), "w") as log, open(os.path.join(run_folder, "stderr.txt"), "w") as err:
        code, wall, rss = timed_run([os.path.abspath(args.mps_basic), "-s", "settings.yml", "-o", "result"],
                                    environment(threads), cwd=run_folder, stdout=log, stderr=err)
    steps = last_step_of(os.path.join(run_folder, "stdout.txt"))
    if code != 0:
        print(f"<!-- MPS-Basic on {threads} threads: exit {code} after {steps} steps -->")
    return {"rate": n * steps / wall, "whole": n * steps / wall, "rss": rss, "particles": n, "summary": None}


def last_step_of(stdout_path):
    """The last step number of MPS-Basic's per-step lines ("2001: dt=0.0002s ...")."""
    steps = 0
    with open(stdout_path) as f:
        for line in f:
            match = re.match(r"(\d+): dt=", line)
            if match:
                steps = int(match.group(1))
    return steps


def mps_basic_baseline_rss(folder):
    """MPS-Basic's peak memory when it stops at once (a missing setting file): its libraries."""
    _, _, rss = timed_run([os.path.abspath(args.mps_basic), "-s", os.path.join(folder, "none.yml"), "-o", folder],
                          dict(os.environ), stderr=subprocess.DEVNULL)
    return rss


def stream_probe_path():
    if args.stream_probe:
        return args.stream_probe
    beside = os.path.join(os.path.dirname(args.mps), "stream_probe")
    return beside if os.access(beside, os.X_OK) else "build/bin/stream_probe"


def stream_triad(threads):
    """STREAM triad GB/s on this many threads (stream_probe.cpp), or None without the tool."""
    tool = stream_probe_path()
    if not os.access(tool, os.X_OK):
        return None
    result = subprocess.run([tool], env=environment(threads), capture_output=True, text=True)
    return json.loads(result.stdout)["gb_per_s"]["triad"] if result.returncode == 0 else None


# ---------------------------------------------------------------------------------------------
# Tables
# ---------------------------------------------------------------------------------------------
def fastest(tries):
    return max(tries, key=lambda t: t["rate"])


def rate_cell(tries):
    if not tries:
        return ""
    rates = [t["rate"] for t in tries]
    best = max(rates)
    return f"{best:.3g}" if len(rates) == 1 else f"{best:.3g} ({min(rates):.3g}-{best:.3g})"


def print_run_table(results, thread_counts, bases, mps_basic_note):
    t1, t2 = thread_counts[0], thread_counts[-1]
    header = ["run", "particles", f"particle-steps/s, {t1} thread", f"{t2} threads", f"speedup {t2}/{t1}",
              f"whole process, {t1} / {t2}", f"over MPS-Basic, {t1} / {t2} (whole process)",
              "bytes/particle (peak)", "CG its mean"]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    basic = results.get("MPS-Basic")
    for name, by_threads in results.items():
        one, two = fastest(by_threads[t1]), fastest(by_threads[t2])
        over = ""
        if basic and name != "MPS-Basic":
            over = f"{one['whole'] / fastest(basic[t1])['whole']:.2f} / {two['whole'] / fastest(basic[t2])['whole']:.2f}"
        elif not basic and name != "MPS-Basic":
            over = "not run"
        rss = max(t["rss"] for t in by_threads[t1] + by_threads[t2])
        summary = one["summary"]
        cells = [name, f"{one['particles']:,}", rate_cell(by_threads[t1]), rate_cell(by_threads[t2]),
                 f"{two['rate'] / one['rate']:.2f}", f"{one['whole']:.3g} / {two['whole']:.3g}", over,
                 f"{(rss - bases[name == 'MPS-Basic']) / one['particles']:.0f}",
                 f"{summary['solver_iterations']['mean']:.1f}" if summary else "(BiCGSTAB)"]
        print("| " + " | ".join(cells) + " |")
    if mps_basic_note:
        print(f"\n{mps_basic_note}")


def print_phase_table(results, threads, triad):
    triad_text = f"{triad:.1f} GB/s" if triad else "not measured (no stream_probe)"
    print(f"\nTime by phase on {threads} thread(s), the fastest run; STREAM triad on {threads} thread(s): {triad_text}. "
          "Bytes by the model of PHASE_MODEL (mps_basic_benchmark.py), not measured; this case's arrays "
          "(about 1 kB a particle) may fit in the last-level cache, where a phase can exceed the triad's DRAM rate.\n")
    header = ["run", "phase", "s", "ns/particle-step", "model bytes/particle-step", "GB/s", "of triad"]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for name, by_threads in results.items():
        summary = fastest(by_threads[threads])["summary"]
        if summary is None:
            continue
        particle_steps = summary["particles"]["total"] * summary["steps"]
        model = modelled_bytes(summary)
        for phase in PHASES:
            seconds = summary["phases_s"].get(phase, 0.0)
            gbs = model[phase] * particle_steps / seconds / 1e9 if seconds > 0 else math.nan
            share = f"{gbs / triad:.2f}" if triad and seconds > 0 else ""
            print(f"| {name} | {phase} | {seconds:.2f} | {1e9 * seconds / particle_steps:.0f} | {model[phase]:.0f} | "
                  f"{gbs:.1f} | {share} |")


def main():
    thread_counts = [int(t) for t in args.threads.split(",")]
    folder = args.out or tempfile.mkdtemp(prefix="mps-basic-benchmark-")
    os.makedirs(folder, exist_ok=True)
    case_path = os.path.join(folder, "case.json")
    with open(case_path, "w") as f:
        json.dump(dam_break_case(args.end), f, indent=2)

    names = list(RUNS) + (["MPS-Basic"] if args.mps_basic else [])
    results = {name: {t: [] for t in thread_counts} for name in names}
    triads = {t: [] for t in thread_counts}
    with open("/proc/loadavg") as f:
        load = " ".join(f.read().split()[:3])
    for _ in range(args.repeat):
        for threads in thread_counts:  # the thread counts and runs take turns: each round sees one machine
            triads[threads].append(stream_triad(threads))
            for name in names:
                run = run_mps_basic(threads, folder) if name == "MPS-Basic" else run_ours(case_path, name, threads, folder)
                results[name][threads].append(run)

    _, _, ours_base = timed_run([args.mps, "list"], dict(os.environ))
    bases = {False: ours_base, True: mps_basic_baseline_rss(folder) if args.mps_basic else 0}
    print(f"mps: {args.mps}; MPS-Basic: {args.mps_basic or '(not run)'}; end {args.end} s, dt {DT} s, l0 {L0} m; "
          f"load average before: {load}; bytes/particle = (peak RSS - that of the program doing nothing: "
          f"`mps list` {ours_base / 2**20:.0f} MiB" + (f", MPS-Basic without a setting file {bases[True] / 2**20:.0f} MiB"
                                                       if args.mps_basic else "") + ") / particles\n")
    triad_text = ", ".join(f"{t} thread(s) {max(filter(None, v), default=0):.1f} GB/s" for t, v in triads.items())
    print(f"STREAM triad (stream_probe, best of the rounds): {triad_text}\n")
    note = "" if args.mps_basic else "MPS-Basic's side is not run (--mps-basic PATH: tests/benchmarks/README.md)."
    if args.mps_basic:
        note = ("MPS-Basic: particle-steps/s = particles x steps / wall seconds of the whole process; ours in the "
                "particle-steps/s columns count the step phases only (summary.json), the whole-process columns "
                "as MPS-Basic's. MPS-Basic's own lattice has 51 x 101 fluid particles to our 50 x 100.")
    print_run_table(results, thread_counts, bases, note)
    for threads in thread_counts[:1]:
        print_phase_table(results, threads, max(filter(None, triads[threads]), default=None))
    with open("/proc/loadavg") as f:
        print(f"\nload average after: {' '.join(f.read().split()[:3])}; run folders: "
              f"{folder if args.out else '(removed; --out keeps them)'}")
    if not args.out:
        shutil.rmtree(folder, ignore_errors=True)


main()
