"""Where the second thread's time goes (issue 7): runs the 2D dam break on one and on two OpenMP
threads under `perf record` (linux-perf, the cpu-clock event: no hardware counters needed) and
prints, from the samples:
- each function's CPU samples on one thread against both threads' together: a ratio near 1 means
  the function's work costs the same split in two (no memory-bandwidth or cache contention);
- the share of each thread's samples in libgomp or mps::TeamBarrier (a thread waiting at a barrier
  or for the next parallel region);
- what the busy thread was running while the other waited (the serial parts and the imbalance of
  the parallel loops), the two threads' samples paired by time.
When the work splits without loss (ratios near 1), the waits are what stands between the two-thread
speedup and 2. A thread that waits long enough sleeps (libgomp's spin count), and a sleeping thread
is not sampled: the waits are a lower bound. Not a test: it asserts nothing; the samples include the
run's start and output (the last line gives the solver's own particle-steps per second).

usage: /usr/bin/python3 tests/benchmarks/thread_waits.py [--mps build/bin/mps] [--l0 0.006] [--end 0.1]
       [--preset paper-divergence] [--frequency 2000] [--top 20]
"""
import argparse
import bisect
import collections
import json
import os
import shutil
import subprocess
import sys
import tempfile

parser = argparse.ArgumentParser()
parser.add_argument("--mps", default="build/bin/mps")
parser.add_argument("--l0", type=float, default=0.006)
parser.add_argument("--end", type=float, default=0.1, help="simulated seconds")
parser.add_argument("--preset", default="paper-divergence")
parser.add_argument("--frequency", type=int, default=2000, help="perf samples a second per thread")
parser.add_argument("--top", type=int, default=20, help="functions listed in each table")
args = parser.parse_args()

if shutil.which("perf") is None:
    print("thread_waits: perf: not found; it needs linux-perf (apt-get install linux-perf)", file=sys.stderr)
    sys.exit(2)
if not os.access(args.mps, os.X_OK):
    print(f"thread_waits: --mps: {args.mps} is not an executable (build first: scripts/build.sh)", file=sys.stderr)
    sys.exit(2)

DT_PER_L0 = 0.0014 / 0.012  # the review's dt of the Poisson presets at l0 0.012 m, scaled with l0 (solver_benchmark.py)
CASE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases", "dam_break_2d", "case.json")


def record(threads, work):
    """Runs the case under perf; returns (samples [(time, thread, symbol, library)], summary)."""
    out, data = os.path.join(work, f"out{threads}"), os.path.join(work, f"perf{threads}.data")
    dt = DT_PER_L0 * args.l0
    command = ["perf", "record", "-q", "-e", "cpu-clock", "-F", str(args.frequency), "-o", data, "--", args.mps,
               "run", CASE, "--out", out, "--quiet", "--preset", args.preset,
               "--set", f"l0={args.l0}", "--set", f"time.dt={dt}", "--set", f"time.end={args.end}",
               "--set", f"time.output_interval={args.end}"]
    run = subprocess.run(command, env=dict(os.environ, OMP_NUM_THREADS=str(threads)), stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)
    if run.returncode != 0:
        last = (run.stderr.strip().splitlines() or ["no message"])[-1]
        print(f"thread_waits: perf record of the {threads}-thread run failed (exit {run.returncode}): {last}",
              file=sys.stderr)
        sys.exit(2)
    script = subprocess.run(["perf", "script", "-i", data, "--comm", "mps", "-F", "tid,time,ip,sym,dso"],
                            capture_output=True, text=True, check=True).stdout
    samples = []
    for line in script.splitlines():
        # "  7724   599.964502:      7efea2abb709 mps::Simulation::step (/path/libmps_core.so)"
        head, _, rest = line.partition(": ")
        fields = head.split()
        if len(fields) != 2 or " " not in rest.strip():
            continue
        symbol, _, library = rest.strip().partition(" ")[2].rpartition(" (")
        samples.append((float(fields[1]), int(fields[0]), symbol.strip() or "[unknown]", library.rstrip(")")))
    with open(os.path.join(out, "summary.json")) as f:
        return samples, json.load(f)


def waiting(sample):
    """In libgomp, or at the conjugate gradient's own barrier (core/parallel/team_barrier.hpp)."""
    return "libgomp" in sample[3] or sample[2].startswith("mps::TeamBarrier::")


def short(symbol):
    """The symbol without its parameter lists and nested template arguments: Eigen's and the pair
    loops' names run to hundreds of characters."""
    kept, angle, paren = [], 0, 0
    for ch in symbol:
        if ch == "(":
            paren += 1
            if paren == 1:
                kept.append(ch)
            continue
        if ch == ")":
            paren -= 1
        if paren > 0:
            continue
        if ch == "<":
            angle += 1
        if angle <= 1 or (ch in "<>" and angle == 2):  # nested arguments shown as <>
            kept.append(ch)
        if ch == ">":
            angle -= 1
    name = "".join(kept)
    return name if len(name) <= 110 else name[:107] + "..."


def table(title, rows):
    print(f"\n{title}")
    for row in rows:
        print("  " + row)


with tempfile.TemporaryDirectory() as work:
    one, summary1 = record(1, work)
    two, summary2 = record(2, work)

# Thread ids in order: the lowest is the process's first thread, OpenMP's thread 0.
threads = sorted({s[1] for s in two})
by_thread = {t: [s for s in two if s[1] == t] for t in threads}
work1 = collections.Counter(s[2] for s in one if not waiting(s))
work2 = collections.Counter(s[2] for s in two if not waiting(s))
table(f"CPU samples by function: one thread | two threads together | ratio (l0 {args.l0} m, {args.preset})",
      [f"{work1[f]:7d} | {work2[f]:7d} | {work2[f] / work1[f]:5.2f}  {short(f)}" for f, _ in work1.most_common(args.top)])
total_work1, total_work2 = sum(work1.values()), sum(work2.values())
waits = sum(1 for s in two if waiting(s))
print(f"  all: {total_work1} | {total_work2} | {total_work2 / total_work1:.2f} (samples outside libgomp and TeamBarrier)")
table("Samples waiting (libgomp, TeamBarrier), by thread",
      [f"thread {i}: {sum(1 for s in by_thread[t] if waiting(s)) / len(by_thread[t]):5.1%} of its {len(by_thread[t])}"
       for i, t in enumerate(threads)])

# Pair each sample with the other thread's nearest one in time (within one sampling period).
period = 1.0 / args.frequency
busy_while_other_waits = collections.Counter()
if len(threads) == 2:
    for me, other in ((threads[0], threads[1]), (threads[1], threads[0])):
        times = [s[0] for s in by_thread[other]]
        for sample in by_thread[me]:
            if waiting(sample):
                continue
            k = bisect.bisect_left(times, sample[0])
            near = [j for j in (k - 1, k) if 0 <= j < len(times) and abs(times[j] - sample[0]) <= period]
            if near and waiting(by_thread[other][min(near, key=lambda j: abs(times[j] - sample[0]))]):
                busy_while_other_waits[(threads.index(me), sample[2])] += 1
paired = sum(busy_while_other_waits.values())
table(f"While one thread waits, the other runs ({paired} samples; share of them, the busy thread)",
      [f"{n / paired:6.1%}  thread {t}  {short(f)}" for (t, f), n in busy_while_other_waits.most_common(args.top)]
      if paired else [])
print(f"\nwaits / work on two threads: {waits} / {total_work2} = {waits / total_work2:.3f}")
rate1, rate2 = summary1["particle_steps_per_second"], summary2["particle_steps_per_second"]
print(f"solver's particle-steps/s: {rate1:.4g} on one thread, {rate2:.4g} on two ({rate2 / rate1:.2f}x)")
