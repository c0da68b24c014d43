"""Issue 12's whole-process ratio, measured the way the README quotes it: interleaved pairs of
scipy's stepping (benches/scipy_reference.py, median of its 5 runs) and whole `simulate`
processes of the same workload (examples/scenarios/thin_cfrp_table5.toml), each binary's median
of RUNS spawns, the binaries interleaved run by run, each writing (and so replacing) its own
output file in a temporary folder.

    cargo build --release
    cargo run --release --example export_table5_system -- target/table5
    python3 benches/whole_process_pairs.py [--pairs 20] [--runs 100] [--cpu 0] [BINARY ...]

BINARY defaults to target/release/undex-daa (give the static build's path as a second one to
compare them). --cpu N runs scipy and the spawning loop on core N only (`taskset`-like, via
os.sched_setaffinity; spawned runs inherit it), which keeps this VM's cross-core wake-up out of
both timings. Prints one line per pair: scipy's time, each binary's fastest and median, and
scipy's time over each median.
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

parser = argparse.ArgumentParser()
parser.add_argument("--pairs", type=int, default=20)
parser.add_argument("--runs", type=int, default=100)
parser.add_argument("--cpu", type=int, default=None)
parser.add_argument("--system", default="target/table5")
parser.add_argument("binaries", nargs="*", default=["target/release/undex-daa"])
args = parser.parse_args()
if args.cpu is not None:
    os.sched_setaffinity(0, {args.cpu})
scenario = "examples/scenarios/thin_cfrp_table5.toml"
devnull = os.open(os.devnull, os.O_WRONLY)


def scipy_seconds():
    out = subprocess.run([sys.executable, "benches/scipy_reference.py", args.system],
                         capture_output=True, text=True, check=True).stdout
    return float(re.search(r"median ([0-9.]+) s", out).group(1))


def spawn_seconds(argv):
    t = time.perf_counter()
    pid = os.posix_spawn(argv[0], argv, os.environ,
                         file_actions=[(os.POSIX_SPAWN_DUP2, devnull, 1),
                                       (os.POSIX_SPAWN_DUP2, devnull, 2)])
    _, status = os.waitpid(pid, 0)
    elapsed = time.perf_counter() - t
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"{' '.join(argv)} failed")
    return elapsed


with tempfile.TemporaryDirectory() as folder:
    argvs = [[b, "simulate", scenario, "--out", os.path.join(folder, f"out{i}.csv")]
             for i, b in enumerate(args.binaries)]
    for _ in range(args.pairs):
        scipy = scipy_seconds()
        times = [[] for _ in argvs]
        for _ in range(args.runs):
            for t, argv in zip(times, argvs):
                t.append(spawn_seconds(argv))
        line = [f"scipy {scipy:.3f} s"]
        for b, t in zip(args.binaries, times):
            median = statistics.median(t)
            line.append(f"{b}: fastest {min(t) * 1e3:.2f} ms, median {median * 1e3:.2f} ms, "
                        f"ratio {scipy / median:.0f}")
        print(" | ".join(line), flush=True)
