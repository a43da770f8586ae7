#!/usr/bin/env python3
"""A/B of every writing verb's peak memory and wall time: several setplaytool builds, one input.

    bench/ab_verbs.py MEASURE RUNS FILE.setplay WORKDIR LABEL=SETPLAYTOOL [LABEL=SETPLAYTOOL ...]

MEASURE is bench/setplay-measure (it starts each process, so that the peak RSS
is the child's own: docs/performance.md, "What is measured"). The XML and
binary forms of FILE are made first by the first build (`convert --to xml`,
`encode`). Then, RUNS times, every command runs once per build, one build after
the other, so that a changing machine load falls on all of them alike. Prints
per command and build the median wall time and the largest peak RSS, in MiB and
per byte of the input the command reads, and whether each build's output and
stderr are byte-for-byte those of the first build.
"""
import filecmp
import os
import statistics
import subprocess
import sys


def measure(tool_measure, argv, stdout, stderr):
    with open(stderr, "wb") as err:
        line = subprocess.run([tool_measure, "--timeout", "600", "--stdout", stdout, "--", *argv], stderr=err,
                              stdout=subprocess.PIPE, check=True).stdout.decode()
    fields = dict(item.split("=") for item in line.split())
    return int(fields["status"]), float(fields["wall_s"]), int(fields["maxrss_kib"]) * 1024


def main():
    if len(sys.argv) < 6:
        sys.exit(__doc__)
    tool_measure, runs, source, work = sys.argv[1], int(sys.argv[2]), os.path.abspath(sys.argv[3]), sys.argv[4]
    builds = [arg.split("=", 1) for arg in sys.argv[5:]]
    os.makedirs(work, exist_ok=True)
    first = builds[0][1]
    xml, binary = os.path.join(work, "input.xml"), os.path.join(work, "input.spb")
    subprocess.run([first, "convert", "--to", "xml", "-o", xml, source], check=True, stderr=subprocess.DEVNULL)
    subprocess.run([first, "encode", "-o", binary, source], check=True, stderr=subprocess.DEVNULL)
    # (name, input, argv after the tool with OUT for the output file, output via stdout?)
    commands = [
        ("lint", source, ["lint", source], True),
        ("lint (XML)", xml, ["lint", xml], True),
        ("fmt > file", source, ["fmt", source], True),
        ("convert --to xml -o file", source, ["convert", "--to", "xml", "-o", "OUT", source], False),
        ("graph -o file", source, ["graph", "-o", "OUT", source], False),
        ("encode -o file", source, ["encode", "-o", "OUT", source], False),
        ("decode > file", binary, ["decode", binary], True),
        # The verbs again from the XML form, through the same XML reader as lint.
        ("fmt (XML) > file", xml, ["fmt", xml], True),
        ("convert --to sexpr (XML) -o file", xml, ["convert", "--to", "sexpr", "-o", "OUT", xml], False),
        ("graph (XML) -o file", xml, ["graph", "-o", "OUT", xml], False),
        ("encode (XML) -o file", xml, ["encode", "-o", "OUT", xml], False),
    ]
    wall = {(c[0], b[0]): [] for c in commands for b in builds}
    rss = {(c[0], b[0]): 0 for c in commands for b in builds}
    same = {(c[0], b[0]): True for c in commands for b in builds}
    for _ in range(runs):
        for name, _, argv, to_stdout in commands:
            for index, (label, tool) in enumerate(builds):
                out = os.path.join(work, f"out.{index}")
                err = os.path.join(work, f"err.{index}")
                args = [out if a == "OUT" else a for a in argv]
                status, seconds, peak = measure(tool_measure, [tool, *args], out if to_stdout else os.devnull, err)
                if status != 0:
                    sys.exit(f"{label}: {name}: exit {status}")
                wall[(name, label)].append(seconds)
                rss[(name, label)] = max(rss[(name, label)], peak)
                if index > 0:
                    same[(name, label)] &= filecmp.cmp(out, os.path.join(work, "out.0"), shallow=False) and \
                        filecmp.cmp(err, os.path.join(work, "err.0"), shallow=False)
    print("| command | reads | build | wall s (median) | peak RSS | RSS/B | output and stderr as the first build |")
    print("|---|---:|---|---:|---:|---:|---|")
    for name, path, _, _ in commands:
        size = os.path.getsize(path)
        for index, (label, _) in enumerate(builds):
            peak = rss[(name, label)]
            verdict = "-" if index == 0 else ("identical" if same[(name, label)] else "**differ**")
            print(f"| {name} | {size / 2**20:.2f} MiB | {label} | {statistics.median(wall[(name, label)]):.2f} | "
                  f"{peak / 2**20:.1f} MiB | {peak / size:.2f} | {verdict} |")


if __name__ == "__main__":
    main()
