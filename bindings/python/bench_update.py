#!/usr/bin/env python3
"""Strands per second of a full update through Python, beside the C bench.

Runs build/hair-bench update --threads 1 --quick --json before and after the
Python timings and reads its "update" line, keeping the faster of the two C
runs so that machine noise does not flatter Python, and compares with its warm
figures (update after update, as timed here). From Python it times the same
work on the same example model (the paper's Table 1 load: 10,000 strands x
40 segments, 1,080 leaves): hair_strands_invalidate, then hair_update_prepare
+ hair_update_range + hair_update_finish timed, after one warm-up run, median
of --runs runs, pinned to CPU 0 as the C bench pins itself. Prints one JSON
object per line, with the paper's Table 1 figure (5,000 strands/s) beside:

  python_update        the three calls through the raw ctypes functions
  python_model_update  Model.invalidate() + Model.update(), the Pythonic API

    python3 bench_update.py [--runs N] [--c-bench PATH]
"""

import argparse
import ctypes
import json
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
try:
    import libhair
except ImportError:  # from the source tree
    sys.path.insert(0, HERE)
    import libhair
from libhair import _ffi


def c_bench_update(path):
    """The "update" line of hair-bench update --threads 1 --quick --json, as a dict."""
    out = subprocess.run([path, "update", "--threads", "1", "--quick", "--json"], capture_output=True, text=True, check=True).stdout
    for line in out.splitlines():
        rec = json.loads(line)
        if rec.get("bench") == "update" and rec.get("threads") == 1:
            return rec
    raise SystemExit(f"bench_update: no update line in the output of {path}")


def find_c_bench(arg):
    if arg:
        if not os.path.isfile(arg):
            raise SystemExit(f"bench_update: {arg} is not a file; `make build/hair-bench` builds it")
        return arg
    for d in (os.path.dirname(libhair.library_path()), os.path.join(HERE, "..", "..", "build")):
        p = os.path.join(d, "hair-bench")
        if os.path.isfile(p):
            return os.path.normpath(p)
    raise SystemExit("bench_update: hair-bench not found; `make build/hair-bench` or pass --c-bench")


def time_raw(model, runs):
    """The C bench's full_update(), through the raw ctypes functions."""
    lib, ctx = _ffi.lib, model._ctx
    invalidate, prepare = lib.hair_strands_invalidate, lib.hair_update_prepare
    update_range, finish = lib.hair_update_range, lib.hair_update_finish
    n = ctypes.c_uint32()
    pn = ctypes.byref(n)
    clock = time.perf_counter
    times = []
    for i in range(runs + 1):  # run 0 warms the caches, as the C bench does
        invalidate(ctx)
        t0 = clock()
        if prepare(ctx, pn) or update_range(ctx, 0, n.value) or finish(ctx):
            raise SystemExit("bench_update: update failed: " + model.message)
        t1 = clock()
        if i:
            times.append(t1 - t0)
    return times


def time_model(model, runs):
    clock = time.perf_counter
    times = []
    for i in range(runs + 1):
        model.invalidate()
        t0 = clock()
        model.update()
        t1 = clock()
        if i:
            times.append(t1 - t0)
    return times


def main():
    ap = argparse.ArgumentParser(description="Python vs C full-update throughput")
    ap.add_argument("--runs", type=int, default=31, help="timed runs per measurement (>= 15)")
    ap.add_argument("--c-bench", help="path of hair-bench (default: beside the loaded libhair.so)")
    args = ap.parse_args()
    runs = max(args.runs, 15)

    bench = find_c_bench(args.c_bench)
    c_before = c_bench_update(bench)
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {0})
    model = libhair.Model.example(seed=1)
    strands = model.strand_count
    measured = [(name, timer(model, runs)) for name, timer in (("python_update", time_raw), ("python_model_update", time_model))]
    # the Python timings run update after update, as the C bench's warm
    # figures do (the output still in cache): compare with those
    c = max(c_before, c_bench_update(bench), key=lambda r: r["warm_strands_per_s"])
    for name, times in measured:
        med = statistics.median(times)
        rec = {
            "bench": name,
            "strands": strands,
            "segments": model.stats.segments,
            "runs": runs,
            "median_ms": round(1e3 * med, 3),
            "min_ms": round(1e3 * min(times), 3),
            "strands_per_s": round(strands / med),
            "c_strands_per_s": c["warm_strands_per_s"],
            "c_median_ms": c["warm_median_ms"],
            "ratio_to_c": round(strands / med / c["warm_strands_per_s"], 3),
            "paper_strands_per_s": 5000,
            "ratio_to_paper": round(strands / med / 5000),
        }
        print(json.dumps(rec, separators=(",", ":")), flush=True)


if __name__ == "__main__":
    main()
