#!/usr/bin/python3
"""Think-time report: per-cycle thread CPU time of each player (the <team>-<unum>-think.csv
files that `start.sh --think-log` writes), as mean, p99 and max per player and over all, and
the slowest cycle with the part of it spent deciding (the rest is parsing and world update).

    scripts/think_report.py DIR_OR_CSV...
"""
import csv
import glob
import os
import sys


def load(path):
    """(cycle, think_ms, decide_ms or None) rows; decide_ms is absent in older logs."""
    with open(path, newline="") as f:
        rows = []
        for row in csv.DictReader(f):
            decide = row.get("decide_ms")
            rows.append((int(row["cycle"]), float(row["think_ms"]),
                         float(decide) if decide not in (None, "") else None))
        return rows


def summary(values):
    s = sorted(values)
    if not s:
        return 0.0, 0.0, 0.0
    return sum(s) / len(s), s[int(0.99 * (len(s) - 1))], s[-1]


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) >= 2 else 2
    files = []
    for a in argv[1:]:
        files += sorted(glob.glob(os.path.join(a, "**", "*-think.csv"), recursive=True)) if os.path.isdir(a) else [a]
    if not files:
        print("think_report: no *-think.csv files", file=sys.stderr)
        return 1
    everything = []
    slowest = None  # (think_ms, decide_ms, cycle, file)
    print(f"{'player':32s} {'cycles':>7s} {'mean_ms':>8s} {'p99_ms':>8s} {'max_ms':>8s}")
    for f in files:
        rows = load(f)
        v = [r[1] for r in rows]
        everything += v
        for cycle, ms, decide in rows:
            if slowest is None or ms > slowest[0]:
                slowest = (ms, decide, cycle, f)
        m, p, x = summary(v)
        print(f"{os.path.basename(f):32s} {len(v):7d} {m:8.3f} {p:8.3f} {x:8.3f}")
    if slowest:
        ms, decide, cycle, f = slowest
        split = "" if decide is None else f" (deciding {decide:.3f} ms, world {ms - decide:.3f} ms)"
        print(f"slowest: {f} cycle {cycle}: {ms:.3f} ms{split}")
    m, p, x = summary(everything)
    print(f"think_cycles={len(everything)} think_mean_ms={m:.4f} think_p99_ms={p:.4f} think_max_ms={x:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
