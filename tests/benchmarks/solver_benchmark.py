"""Solver benchmark (issue 7): the 2D dam break (cases/dam_break_2d, presets paper-divergence and
paper-original) at l0 = 0.012, 0.006, 0.003 m and a 3D dam break (cases/dam_break_3d) of about
300,000 particles, each on 1 and 2 threads (OMP_NUM_THREADS). Issue 28's 3D at scale: --l0-3d
0.0235,0.0145,0.009 gives about 0.1, 0.3 and 1 million particles (--case-3d, --preset-3d for another
3D case or preset). Prints a Markdown table: particles,
particle-steps per second, time by phase (summary.json phases_s), linear-solver iterations, peak
memory per particle, the speedup of 2 threads over 1 and the cost per particle-step relative to the
coarsest run of the same preset and thread count. Not a test: it asserts nothing, and its numbers
are only as quiet as the machine (the load average is printed with them). With --repeat N each
configuration runs N times, the thread counts taking turns so that they see the same machine, and
the table gives the fastest run of each (the one least slowed by other jobs: other work can only
slow a run down) with the range of all N. With --independent-pair each round also runs two one-thread
copies at once: their summed rate over the fastest one-thread run is the 2-thread speedup that work
sharing nothing but the machine gets, the ceiling to read the solver's speedup against. Before each
round the time for a cache line to go from one core to the other and back is measured
(build/bin/core_round_trip, beside the mps given): on this virtual machine it is about 100 ns or
about 400 ns depending on where the host puts the two virtual CPUs, and a small case's 2-thread
speedup follows it (docs/performance.md, "The 2D dam break: speed and scaling").

usage: /usr/bin/python3 tests/benchmarks/solver_benchmark.py [--mps build/bin/mps] [--end 0.2]
       [--l0 0.012,0.006,0.003] [--presets paper-divergence,paper-original] [--threads 1,2]
       [--steps-3d 5] [--l0-3d 0.0145[,...]] [--case-3d cases/dam_break_3d/case.json] [--preset-3d NAME] [--no-3d] [--no-2d] [--wait-policy passive] [--repeat 1] [--independent-pair] [--huge-pages]
       [--set solver.linear_solver.preconditioner=two_level_aggregation ...]
"""
import argparse
import json
import os
import subprocess
import tempfile

parser = argparse.ArgumentParser()
parser.add_argument("--mps", default="build/bin/mps")
parser.add_argument("--end", type=float, default=0.2, help="simulated seconds of each 2D run")
parser.add_argument("--l0", default="0.012,0.006,0.003", help="2D spacings [m]")
parser.add_argument("--presets", default="paper-divergence,paper-original")
parser.add_argument("--threads", default="1,2")
parser.add_argument("--l0-3d", default="0.0145", help="3D spacings [m]: 0.0145 m gives about 300,000 particles")
parser.add_argument("--case-3d", default="cases/dam_break_3d/case.json")
parser.add_argument("--preset-3d", default="", help="the 3D runs' preset (default: the case's own settings)")
parser.add_argument("--steps-3d", type=int, default=5, help="steps of the 3D run")
parser.add_argument("--no-3d", action="store_true")
parser.add_argument("--no-2d", action="store_true")
parser.add_argument("--repeat", type=int, default=1, help="runs of each configuration; the table gives the fastest")
parser.add_argument("--huge-pages", action="store_true",
                    help="run with GLIBC_TUNABLES=glibc.malloc.hugetlb=1 (malloc's memory in transparent huge pages)")
parser.add_argument("--independent-pair", action="store_true",
                    help="also run two one-thread copies at once (in turn with the others) and print their summed "
                    "rate over one alone: the machine's own ceiling for a 2-thread speedup")
parser.add_argument("--wait-policy", default="", help="OMP_WAIT_POLICY of the runs (passive: threads sleep at "
                    "barriers; on a machine shared with other jobs, spinning threads wait for a time slice)")
parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="an override passed on to every run (mps run --set), e.g. the linear solver")
args = parser.parse_args()

# The review's dt of these presets (0.0014 s) belongs to l0 = 0.012 m; dt scales with l0 so that the Courant number stays.
DT_PER_L0 = 0.0014 / 0.012
PHASES = ["neighbours", "explicit_terms", "pressure_assembly", "pressure_solve", "correction", "collision"]


def peak_rss_bytes(command, env):
    """Runs command and returns (exit code, its own peak resident memory): os.wait4 gives the rusage
    of that one child, not the maximum over all children as RUSAGE_CHILDREN would."""
    child = subprocess.Popen(command, env=env, stdout=subprocess.DEVNULL)
    _, status, usage = os.wait4(child.pid, 0)
    child.returncode = os.waitstatus_to_exitcode(status)
    return child.returncode, usage.ru_maxrss * 1024  # Linux reports kilobytes


def command_of(case, preset, l0, dt, end, out):
    command = [args.mps, "run", case, "--out", out, "--quiet", "--set", f"l0={l0}", "--set", f"time.dt={dt}",
               "--set", f"time.end={end}", "--set", f"time.output_interval={end}"]
    if preset:
        command += ["--preset", preset]
    for override in args.set:
        command += ["--set", override]
    return command


def environment(threads):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    if args.wait_policy:
        env["OMP_WAIT_POLICY"] = args.wait_policy
    if args.huge_pages:
        env["GLIBC_TUNABLES"] = ":".join(filter(None, [env.get("GLIBC_TUNABLES"), "glibc.malloc.hugetlb=1"]))
    return env


def summary_of(out):
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def run(case, preset, l0, dt, end, threads):
    with tempfile.TemporaryDirectory() as out:
        code, rss = peak_rss_bytes(command_of(case, preset, l0, dt, end, out), environment(threads))
        summary = summary_of(out)
    if code != 0:
        print(f"<!-- {case} {preset} l0={l0}: exit {code}, {summary['status']} -->")
    return summary, rss


def run_independent_pair(case, preset, l0, dt, end):
    """Two one-thread runs of the case at the same time: their summed particle-steps per second. Against
    one run alone it is what this machine's two cores give work that shares nothing but the hardware
    (caches, memory bandwidth, and on a virtual machine whatever else the host runs): the ceiling of a
    2-thread speedup."""
    with tempfile.TemporaryDirectory() as first, tempfile.TemporaryDirectory() as second:
        children = [subprocess.Popen(command_of(case, preset, l0, dt, end, out), env=environment(1),
                                     stdout=subprocess.DEVNULL) for out in (first, second)]
        for child in children:
            child.wait()
        return sum(summary_of(out)["particle_steps_per_second"] for out in (first, second))


def core_round_trip_ns():
    """The core-to-core round trip of a cache line (core_round_trip.cpp), or None without the tool."""
    tool = os.path.join(os.path.dirname(args.mps), "core_round_trip")
    if not os.access(tool, os.X_OK):
        return None
    result = subprocess.run([tool], capture_output=True, text=True)
    return float(result.stdout) if result.returncode == 0 else None


def baseline_rss():
    """Peak memory of the program doing nothing (its libraries): subtracted to give memory per particle."""
    _, rss = peak_rss_bytes([args.mps, "list"], dict(os.environ))
    return rss


def pairs_per_particle(summary):
    """The last step's pairs and Verlet pairs per particle (summary.json neighbour_searches)."""
    searches = summary.get("neighbour_searches", {})
    return f"{searches.get('pairs_per_particle', 0.0):.0f} / {searches.get('verlet_pairs_per_particle', 0.0):.0f}"


def span(values):
    """min-max of the measured values ("" where none was measured)."""
    known = [v for v in values if v is not None]
    if not known:
        return ""
    return f"{min(known):.0f}" if min(known) == max(known) else f"{min(known):.0f}-{max(known):.0f}"


runs = []
for preset in [] if args.no_2d else args.presets.split(","):
    for l0 in (float(x) for x in args.l0.split(",")):
        runs.append(("cases/dam_break_2d/case.json", preset, l0, DT_PER_L0 * l0, args.end))
if not args.no_3d:
    for l0 in (float(x) for x in args.l0_3d.split(",")):
        runs.append((args.case_3d, args.preset_3d, l0, DT_PER_L0 * l0, args.steps_3d * DT_PER_L0 * l0))

base = baseline_rss()
with open("/proc/loadavg") as f:
    load = " ".join(f.read().split()[:3])
print(f"mps: {args.mps}; overrides: {' '.join(args.set) or '(none)'}; huge pages: {'yes' if args.huge_pages else 'no'}; OMP_WAIT_POLICY={args.wait_policy or os.environ.get('OMP_WAIT_POLICY', '(unset)')}; "
      f"load average before: {load}; memory per particle = (peak RSS - {base / 2**20:.0f} MiB "
      f"of `mps list`) / particles\n")
header = ["case", "preset", "l0 [m]", "threads", "particles", "steps", "particle-steps/s", "range of runs",
          "cost vs coarsest", "speedup 2/1", "two 1-thread runs at once / one", "solver its mean / max", "solve [ms/step]", "bytes/particle", "pairs / Verlet pairs per particle",
          "core round trip [ns]"] + \
         [f"{p} [s]" for p in PHASES]
print("| " + " | ".join(header) + " |")
print("|" + "---|" * len(header))
cost_of_coarsest = {}
rate_one_thread = {}
thread_counts = [int(t) for t in args.threads.split(",")]
for case, preset, l0, dt, end in runs:
    tries = {threads: [] for threads in thread_counts}
    pair_rates = []
    round_trips = []
    for _ in range(args.repeat):
        round_trips.append(core_round_trip_ns())
        for threads in thread_counts:
            tries[threads].append(run(case, preset, l0, dt, end, threads))
        if args.independent_pair:
            pair_rates.append(run_independent_pair(case, preset, l0, dt, end))
    for threads in thread_counts:
        s, _ = max(tries[threads], key=lambda t: t[0]["particle_steps_per_second"])
        rss = max(r for _, r in tries[threads])
        rates = [t[0]["particle_steps_per_second"] for t in tries[threads]]
        n = s["particles"]["total"]
        rate = s["particle_steps_per_second"]
        cost = 1.0 / rate if rate > 0 else float("nan")
        key = (case, preset, threads)
        cost_of_coarsest.setdefault(key, cost)
        if threads == 1:
            rate_one_thread[(case, preset, l0)] = rate
        one = rate_one_thread.get((case, preset, l0))
        speedup = f"{rate / one:.2f}" if one and threads != 1 else ""
        ceiling = f"{max(pair_rates) / one:.2f}" if pair_rates and one and threads != 1 else ""
        its = s["solver_iterations"]
        name = os.path.basename(os.path.dirname(case))
        cells = [name, preset or "(case)", f"{l0:g}", str(threads), str(n), str(s["steps"]), f"{rate:.3g}",
                 f"{min(rates):.3g}-{max(rates):.3g}", f"{cost / cost_of_coarsest[key]:.2f}", speedup, ceiling,
                 f"{its['mean']:.1f} / {its['max']}",
                 f"{1e3 * s['phases_s'].get('pressure_solve', 0.0) / max(s['steps'], 1):.2f}",
                 f"{(rss - base) / n:.0f}", pairs_per_particle(s), span(round_trips)] + [f"{s['phases_s'].get(p, 0.0):.2f}" for p in PHASES]
        print("| " + " | ".join(cells) + " |", flush=True)
with open("/proc/loadavg") as f:
    print(f"\nload average after: {' '.join(f.read().split()[:3])}")
