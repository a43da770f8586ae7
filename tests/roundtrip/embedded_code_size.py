#!/usr/bin/env python3
"""Builds the embedded reader as robot firmware would (-Os -fno-exceptions
-fno-rtti, C++17) and reports, for x86-64 and for an ARM Cortex-M4
(Thumb-2, Debian's arm-none-eabi-g++, freestanding): the reader's code (every
function of setplay::, as instantiated by tests/roundtrip/embedded_firmware.cpp),
its read-only data, and its worst-case stack depth, from GCC's
-fcallgraph-info=su call graph with each function's static frame. The reader
has no recursion (its skipper keeps an explicit stack), so the deepest path
through the call graph is a bound.

The goal is 4 KiB of code on each target, met on both: a target fails above
it.

usage: embedded_code_size.py CXX INCLUDE_DIR FIRMWARE_CPP"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

GOAL = 4096
ARM_CXX = "arm-none-eabi-g++"
FLAGS = ["-std=c++17", "-Os", "-fno-exceptions", "-fno-rtti", "-ffunction-sections", "-fdata-sections",
         "-Wall", "-Wextra", "-Werror"]


def symbols(obj):
    nm = subprocess.run(["nm", "-C", "--size-sort", "-S", obj], stdout=subprocess.PIPE, check=True, text=True).stdout
    code, data = [], 0
    for line in nm.splitlines():
        parts = line.split(maxsplit=3)
        if len(parts) != 4 or not parts[3].startswith("setplay::"):
            continue
        size = int(parts[1], 16)
        if parts[2] in "tTwW":
            code.append((size, parts[3]))
        elif parts[2] in "rRuV":
            data += size
    return code, data


def worst_stack(ci_path):
    """The deepest path through the call graph, in bytes of static frames."""
    text = open(ci_path).read()
    frame, calls = {}, {}
    for title, label in re.findall(r'node: \{ title: "([^"]+)" label: "([^"]*)"', text):
        m = re.search(r"(\d+) bytes \((static|dynamic|bounded)", label)
        frame[title] = int(m.group(1)) if m else 0
        if m and m.group(2) == "dynamic":
            raise SystemExit(f"{title}: a dynamic frame has no static bound")
    for src, dst in re.findall(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"', text):
        calls.setdefault(src, set()).add(dst)
    depth, visiting = {}, set()

    def deepest(f):
        if f in depth:
            return depth[f]
        if f in visiting:
            raise SystemExit(f"recursion through {f}: the stack has no static bound")
        visiting.add(f)
        depth[f] = frame.get(f, 0) + max((deepest(g) for g in calls.get(f, ())), default=0)
        visiting.discard(f)
        return depth[f]

    root = next(t for t in frame if t.split(":")[-1] == "firmware_walk")
    return deepest(root)


def measure(target, cxx, extra, include, source, tmp):
    obj = os.path.join(tmp, f"{target}.o")
    subprocess.run(cxx + extra + FLAGS + ["-fcallgraph-info=su", "-I", include, "-c", source, "-o", obj],
                   check=True, cwd=tmp)
    code, data = symbols(obj)
    total = sum(size for size, _ in code)
    stack = worst_stack(os.path.join(tmp, f"{target}.ci"))
    print(f"--- {target}")
    for size, name in sorted(code, reverse=True):
        print(f"{size:6d}  {name}")
    verdict = "met" if total <= GOAL else "NOT met"
    print(f"{target}: embedded reader code {total} bytes (goal {GOAL}: {verdict}), "
          f"read-only data {data} bytes, worst-case stack {stack} bytes")
    return 0 < total <= GOAL


def main():
    cxx, include, source = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
    ok = True
    with tempfile.TemporaryDirectory() as tmp:
        ok &= measure("x86-64", [cxx], [], include, source, tmp)
        if shutil.which(ARM_CXX):
            ok &= measure("cortex-m4", [ARM_CXX], ["-mcpu=cortex-m4", "-mthumb", "-ffreestanding"], include, source, tmp)
        else:
            print(f"cortex-m4: not measured ({ARM_CXX} is missing; scripts/install-deps.sh installs it)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
