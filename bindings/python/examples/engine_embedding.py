#!/usr/bin/env python3
"""A minimal "engine embedding": libhair feeding a vertex buffer frame by frame.

An engine owns its vertex buffer (here a ctypes float array standing in for a
mapped GPU buffer). Each frame the script

  1. sways the tips of a few leaf clusters (Cluster.set_gc: only those leaves
     become dirty),
  2. regenerates their strands (Model.update; threads=2 spreads the work the
     way an engine's job system would, with hair_update_range),
  3. uploads: Model.strands is a read-only view of libhair's own strand
     buffer, so the one copy made is the upload itself (np.copyto into the
     engine's buffer); the raw pointer and byte count are what a
     glBufferSubData call would take.

    python3 engine_embedding.py [--frames N]
"""

import argparse
import ctypes
import math
import os
import sys
import time

import numpy as np

try:
    import libhair
except ImportError:  # run from the source tree: the package is one folder up
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    import libhair


def main():
    ap = argparse.ArgumentParser(description="libhair strands into an engine's vertex buffer")
    ap.add_argument("--frames", type=int, default=30)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()

    model = libhair.Model.example(seed=1)  # the paper's Table 1 load, already updated
    cap = model.config.max_strands * (model.config.max_segments + 1) * 3
    engine_buffer = (ctypes.c_float * cap)()  # the engine's memory, sized for the worst case
    vertices = np.frombuffer(engine_buffer, dtype=np.float32)

    swaying = model.leaves()[::40]  # 27 leaves blow in the wind
    rest = {c: c.gc for c in swaying}
    print(f"{model}\nswaying {len(swaying)} leaves, {args.threads} update threads")

    update_s = upload_s = 0.0
    for frame in range(args.frames):
        wind = 1.5 * math.sin(frame * 0.3)  # cm at the tip
        for c in swaying:
            gc = rest[c].copy()
            K = gc.control_points
            gc.points[:, 0] += wind * (np.arange(K, dtype=np.float32) / (K - 1)) ** 2
            c.set_gc(gc)

        t0 = time.perf_counter()
        n = model.update(threads=args.threads)
        t1 = time.perf_counter()
        strands = model.strands  # (n, vertices, 3) view: no copy
        count = strands.size
        np.copyto(vertices[:count], strands.reshape(-1))  # the upload
        t2 = time.perf_counter()
        update_s += t1 - t0
        upload_s += t2 - t1
        # what a GL engine would hand the driver: pointer and size of the source
        ptr, nbytes = strands.ctypes.data, strands.nbytes

    print(f"{args.frames} frames: update {1e3 * update_s / args.frames:.3f} ms, "
          f"upload {1e3 * upload_s / args.frames:.3f} ms per frame "
          f"({n} strands, {nbytes} bytes from {ptr:#x})")
    print(f"engine buffer checksum {float(vertices[:count].astype(np.float64).sum()):.3f}")


if __name__ == "__main__":
    main()
