#!/usr/bin/env python3
"""Plots of hair-bench --sweep --json (make bench-plot).

    plot_sweep.py SWEEP.json OUT_DIR

writes OUT_DIR/update_strands.png (strands a second against the strand
count, 40 segments) and OUT_DIR/update_segments.png (against the segment
count, 10,000 strands): one line per thread count, the scalar reference
update dashed and the store bound (memset of the same bytes, out of cache)
dotted beside each, all measured in the same runs.
"""

import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    with open(path) as f:
        return [r for r in (json.loads(line) for line in f if line.strip()) if r.get("bench") == "update"]


def plot(records, sweep, x_key, x_label, title, out, logx):
    rows = [r for r in records if r.get("sweep") == sweep]
    if not rows:
        raise SystemExit(f"plot_sweep: no '{sweep}' records")
    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=100)
    colors = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]
    for i, t in enumerate(sorted({r["threads"] for r in rows})):
        pts = sorted((r for r in rows if r["threads"] == t), key=lambda r: r[x_key])
        x = [r[x_key] for r in pts]
        c = colors[i % len(colors)]
        ax.plot(x, [r["strands_per_s"] / 1e6 for r in pts], "o-", color=c, label=f"libhair, {t} thread{'s' if t > 1 else ''}")
        ax.plot(x, [r["reference_strands_per_s"] / 1e6 for r in pts], "s--", color=c, alpha=0.6, markersize=3,
                label=f"scalar reference, {t} thread{'s' if t > 1 else ''}")
        store = [r["strands"] / (r["store_out_of_cache_ms"] * 1e-3) / 1e6 for r in pts]
        ax.plot(x, store, ":", color=c, alpha=0.8, label=f"store bound out of cache, {t} thread{'s' if t > 1 else ''}")
    if logx:
        ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(x_label)
    ax.set_ylabel("million strands per second")
    load_avg = max(r.get("load_average", -1) for r in rows)
    ax.set_title(f"{title} (load average up to {load_avg:.1f})", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)
    print(f"plot_sweep: wrote {out}")


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    records = load(sys.argv[1])
    os.makedirs(sys.argv[2], exist_ok=True)
    plot(records, "strands", "strands", "strands (40 segments each)", "Full update against strand count", os.path.join(sys.argv[2], "update_strands.png"),
         True)
    plot(records, "segments", "segments", "segments per strand (10,000 strands)", "Full update against segments",
         os.path.join(sys.argv[2], "update_segments.png"), False)


if __name__ == "__main__":
    main()
