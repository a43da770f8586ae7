#!/usr/bin/env python3
"""`graph --render svg` on the state-diagram shapes that made `dot` slow (issue 19).

    bench/bench_dot.py --after TOOL [--before TOOL] [--shapes PATH] [--sizes 30,50,100,1000]
                       [--limit SECONDS] [--runs N]

For each shape (chain, jumps, playbook: bench/graph_shapes.cpp) and size, the
input is made by setplay-graph-shapes (default: next to TOOL, in
BUILD/bench/), then `TOOL graph --render svg -o FILE INPUT` is timed as a
fresh process, once per tool: wall time, and CPU time of the tool and its
`dot` (user + system). A run still going after --limit seconds (default 120)
is stopped with its process group and reported as "> LIMIT" (its CPU time as
"stopped"). `dot` alone on a plain chain of as many nodes is the floor. The
median of --runs runs (default 3; one when a run reaches the limit) is
printed as a Markdown table on stdout, with the goals of issue 19 (100 steps
in 0.2 s, 1,000 in 2 s), met or not in wall and in CPU time; progress goes to
stderr. docs/performance.md, "State diagrams", explains the numbers. Goals
are reported, never enforced: the exit status is 1 only when a command
failed.
"""

import argparse
import os
import platform
import resource
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SHAPES = ("chain", "jumps", "playbook")
GOALS = {100: 0.2, 1000: 2.0}  # steps -> seconds of wall time, issue 19


def log(message):
    print(f"bench_dot: {message}", file=sys.stderr, flush=True)


def timed(args, limit, cwd):
    """(wall seconds, CPU seconds, exit code) of one run; code None when the
    limit stopped it. The run is a session of its own, so that `dot` is
    stopped with it."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    p = subprocess.Popen(args, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)
    try:
        _, err = p.communicate(timeout=limit)
        code = p.returncode
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        _, err = p.communicate()
        code = None
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if code not in (0, None):
        log(f"{' '.join(map(str, args))} failed ({code}): {err.decode(errors='replace')[-500:]}")
    return wall, cpu, code


class Row:
    def __init__(self):
        self.wall = self.cpu = None
        self.over = False
        self.failed = False

    def cell(self, limit, value, cpu=False):
        if self.failed:
            return "FAILED"
        if self.over:
            return "stopped" if cpu else f"> {limit:g} s"
        return f"{value:.2f} s"


def measure(args, runs, limit, cwd):
    row = Row()
    walls, cpus = [], []
    for _ in range(runs):
        wall, cpu, code = timed(args, limit, cwd)
        if code is None:
            row.over = True
            break
        if code != 0:
            row.failed = True
            break
        walls.append(wall)
        cpus.append(cpu)
    if walls and not row.over and not row.failed:
        row.wall, row.cpu = statistics.median(walls), statistics.median(cpus)
    return row


def plain_chain(path, nodes):
    with open(path, "w") as f:
        f.write("digraph {\n" + "".join(f"  n{i} -> n{i + 1};\n" for i in range(nodes - 1)) + "}\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--after", required=True, help="the setplaytool to measure")
    ap.add_argument("--before", help="another setplaytool to compare with (e.g. main's)")
    ap.add_argument("--shapes", help="setplay-graph-shapes (default: BUILD/bench/ of --after)")
    ap.add_argument("--sizes", default="30,50,100,1000")
    ap.add_argument("--limit", type=float, default=120)
    ap.add_argument("--runs", type=int, default=3)
    o = ap.parse_args()
    after = Path(o.after).resolve()
    shapes_tool = Path(o.shapes).resolve() if o.shapes else after.parent.parent / "bench" / "setplay-graph-shapes"
    dot = shutil.which("dot")
    if not dot or not shapes_tool.exists():
        log(f"needs Graphviz dot and {shapes_tool}")
        return 1
    tools = ([("before", Path(o.before).resolve())] if o.before else []) + [("after", after)]
    sizes = [int(s) for s in o.sizes.split(",")]
    version = subprocess.run([dot, "-V"], capture_output=True).stderr.decode().strip()
    work = tempfile.mkdtemp(prefix="bench-dot-")
    failed = False
    results = {}  # (shape, size) -> (steps, {tool: Row}, floor Row)
    for shape in SHAPES:
        for size in sizes:
            src = Path(work) / f"{shape}{size}.setplay"
            with open(src, "wb") as f:
                gen = subprocess.run([shapes_tool, shape, str(size)], stdout=f, stderr=subprocess.PIPE, check=True)
            steps = int(gen.stderr.split()[0])
            rows = {}
            for name, tool in tools:
                args = [tool, "graph", "--render", "svg", "-o", "out.svg", src.name]
                if "--dot-timeout" in subprocess.run([tool, "graph", "--help"], capture_output=True).stdout.decode():
                    args[2:2] = ["--dot-timeout", "0"]  # the limit here is --limit
                log(f"{shape} {size}: {name}")
                rows[name] = measure(args, o.runs, o.limit, work)
                failed |= rows[name].failed
            plain = Path(work) / f"plain{steps}.dot"
            plain_chain(plain, steps)
            floor = measure([dot, "-Tsvg", "-o", "plain.svg", plain.name], o.runs, o.limit, work)
            results[(shape, size)] = (steps, rows, floor)
    shutil.rmtree(work)

    print(f"Machine: {platform.machine()}, {os.cpu_count()} cores, load average "
          f"{', '.join(f'{x:.1f}' for x in os.getloadavg())} at the end; {version}.")
    print(f"Median of {o.runs} runs; a run over {o.limit:g} s is stopped. CPU: `setplaytool` and its `dot`, "
          "user + system.\n")
    head = "| shape | steps |" + "".join(f" {n} wall | {n} CPU |" for n, _ in tools) + " plain chain, `dot` alone | goal |"
    print(head)
    print("|" + "---|" * (head.count("|") - 1))
    for (shape, size), (steps, rows, floor) in results.items():
        goal = GOALS.get(size)
        a = rows["after"]
        # On a loaded machine the wall time is the CPU time stretched: both are told.
        verdict = "" if goal is None or a.wall is None else (
            f"≤ {goal:g} s: wall {'met' if a.wall <= goal else 'missed'}, CPU {'met' if a.cpu <= goal else 'missed'}")
        cells = "".join(f" {r.cell(o.limit, r.wall)} | {r.cell(o.limit, r.cpu, cpu=True)} |"
                        for r in (rows[n] for n, _ in tools))
        label = f"{size:,}" if steps == size else f"{size:,} ({steps:,})"
        print(f"| {shape} | {label} |{cells} {floor.cell(o.limit, floor.wall)} | {verdict} |")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
