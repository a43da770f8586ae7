#!/usr/bin/env python3
"""A/B timing of `lint` processes: several setplaytool builds on one input, interleaved.

    bench/ab_lint.py RUNS FILE LABEL=SETPLAYTOOL [LABEL=SETPLAYTOOL ...]

Runs `SETPLAYTOOL lint FILE` RUNS times per build, one build after the other in
each round, so that a changing machine load falls on all of them alike; stdout
and stderr go to /dev/null. Prints per build the median and best wall time and
CPU time (user + system, from wait4) and the CPU time against the first build.
On a loaded machine compare the CPU times; docs/performance.md, "The
s-expression reader's speed".
"""
import os
import statistics
import sys
import time


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    runs, path = int(sys.argv[1]), sys.argv[2]
    builds = [arg.split("=", 1) for arg in sys.argv[3:]]
    wall = {label: [] for label, _ in builds}
    cpu = {label: [] for label, _ in builds}
    for _ in range(runs):
        for label, tool in builds:
            start = time.monotonic()
            pid = os.fork()
            if pid == 0:
                null = os.open(os.devnull, os.O_WRONLY)
                os.dup2(null, 1)
                os.dup2(null, 2)
                os.execv(tool, [tool, "lint", path])
            _, _, usage = os.wait4(pid, 0)
            wall[label].append(time.monotonic() - start)
            cpu[label].append(usage.ru_utime + usage.ru_stime)
    mib = os.path.getsize(path) / 2**20
    first = statistics.median(cpu[builds[0][0]])
    for label, _ in builds:
        w, c = statistics.median(wall[label]), statistics.median(cpu[label])
        print(f"{label:10s} {os.path.basename(path)}: wall median {w:.3f} s (best {min(wall[label]):.3f}), "
              f"CPU median {c:.3f} s (best {min(cpu[label]):.3f}) = {mib / c:.1f} MiB/s; "
              f"CPU vs {builds[0][0]} {100 * (c / first - 1):+.1f}%")


if __name__ == "__main__":
    main()
