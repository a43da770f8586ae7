#!/usr/bin/env python3
"""The benchmark suite: setplaytool as a user runs it, next to XML peers.

    bench/run_bench.sh [BUILD_DIR] [--quick] [--runs N] [--workdir DIR]

BUILD_DIR (default build/release) must already hold the built tools: this
script builds nothing. It generates the inputs (setplay-gen, fixed seed: the
same bytes on every run), times every command as a fresh process (wall time
from start to exit, peak RSS from wait4), and prints one Markdown report on
stdout: the machine, the tables, the targets. Progress goes to stderr.
docs/performance.md explains every number. --quick: 1 MiB only, one run each.
Exit status: 0 when every command ran and succeeded; 1 otherwise (the report
is still printed, failed rows say FAILED). Targets never change the status.
"""

import argparse
import contextlib
import hashlib
import io
import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SEED = 20100601  # the seed bench_read.cpp uses too
MIB = 1 << 20
SOURCE_DIR = Path(__file__).resolve().parent.parent

# Targets of issue 7; reported, never asserted.
TARGET_LINT_VS_TINYXML2 = 2.0   # lint MiB/s at least this times tinyxml2's
TARGET_RSS_PER_BYTE = 2.5       # peak RSS bytes per input byte, at most
TARGET_SCALING = 11.0           # time(10x input) / time(input), at most
TARGET_EXAMPLES_VS_XMLLINT = 1.5  # lint examples/ wall / xmllint wall, at most
TARGET_STARTUP_VS_FLOOR = 1.5   # issue 18: lint of one 2 KB setplay / /bin/true, wall, at most
STARTUP_EXAMPLE = "fig11-playOnCambadaLeft.setplay"  # 2,132 bytes, one setplay


def log(message):
    print(f"run_bench: {message}", file=sys.stderr, flush=True)


class Failure(Exception):
    pass


# --- measuring --------------------------------------------------------------------


class Measurement:
    """N runs of one command: wall seconds and peak RSS (KiB) of each."""

    def __init__(self, label, form, input_bytes, walls, rss_kib, error=None, skipped=False):
        self.label, self.form, self.input_bytes = label, form, input_bytes
        self.walls, self.rss_kib, self.error = walls, rss_kib, error
        self.skipped = skipped  # not a failure: over the time limit, here or on a smaller input
        self.stderr_tail = ""  # the last line the last run wrote to stderr

    @property
    def ok(self):
        return self.error is None and bool(self.walls)

    @property
    def wall(self):  # the median: what a user typically waits
        return statistics.median(self.walls)

    @property
    def peak_rss(self):  # bytes; the largest of the runs
        return max(self.rss_kib) * 1024

    @property
    def mibps(self):
        return self.input_bytes / MIB / self.wall

    @property
    def rss_per_byte(self):
        return self.peak_rss / self.input_bytes


def run_once(launcher, argv, stdout_path, stderr_path, timeout):
    """One fresh process, started by setplay-measure (see measure.cpp for why);
    returns (wall seconds, ru_maxrss KiB, exit status, timed out)."""
    cmd = [str(launcher), "--timeout", str(timeout), "--stdout", str(stdout_path), "--", *argv]
    with open(stderr_path, "wb") as err:
        r = subprocess.run(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=err, text=True)
    fields = dict(f.split("=", 1) for f in r.stdout.split())
    if r.returncode != 0 or "status" not in fields:
        raise Failure(f"setplay-measure failed ({r.returncode}) on {' '.join(argv)}")
    return (float(fields["wall_s"]), int(fields["maxrss_kib"]), int(fields["status"]), fields["timed_out"] == "1")


class Runner:
    def __init__(self, launcher, work, timeout):
        self.launcher, self.work, self.timeout = launcher, work, timeout
        self.timed_out = {}  # (label, form) -> the input size that hit the timeout: larger ones are skipped

    def measure(self, label, form, input_bytes, argv, runs, stdout_name=None):
        """Runs argv `runs` times; stdout goes to work/stdout_name (a real file, as
        `> file` would) or /dev/null. A run that fails makes the row FAILED; one
        that exceeds the timeout ends the row (and skips it for larger inputs)."""
        key = (label, form)
        if key in self.timed_out and input_bytes >= self.timed_out[key]:
            return Measurement(label, form, input_bytes, [], [], error=f"skipped: over {self.timeout} s on a smaller input",
                               skipped=True)
        out = self.work / stdout_name if stdout_name else Path("/dev/null")
        err = self.work / "stderr.txt"
        walls, rss = [], []
        for _ in range(runs):
            wall, maxrss, code, timed_out = run_once(self.launcher, [str(a) for a in argv], out, err, self.timeout)
            if timed_out:
                self.timed_out[key] = input_bytes
                log(f"{label} [{form}, {input_bytes} B]: over {self.timeout} s, stopped")
                return Measurement(label, form, input_bytes, [], [], error=f"over {self.timeout} s (stopped)",
                                   skipped=True)
            if code != 0:
                text = err.read_text(errors="replace").strip().splitlines()
                detail = text[-1] if text else ""
                log(f"FAILED ({code}): {' '.join(map(str, argv))}: {detail}")
                return Measurement(label, form, input_bytes, walls, rss, error=f"exit {code}: {detail}")
            walls.append(wall)
            rss.append(maxrss)
        m = Measurement(label, form, input_bytes, walls, rss)
        lines = err.read_text(errors="replace").strip().splitlines()
        m.stderr_tail = lines[-1] if lines else ""
        log(f"{label} [{form}, {input_bytes} B]: median {m.wall * 1e3:.1f} ms, peak RSS {m.peak_rss / MIB:.1f} MiB")
        return m


# --- the machine --------------------------------------------------------------------


def command_output(argv, stream="stdout"):
    try:
        r = subprocess.run(argv, capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return ""
    return (r.stdout if stream == "stdout" else r.stderr).strip()


def cache_value(build, key):
    try:
        for line in (build / "CMakeCache.txt").read_text().splitlines():
            if line.startswith(key + ":"):
                return line.split("=", 1)[1]
    except OSError:
        pass
    return ""


def package_version(pkgconfig_name, deb_name):
    v = command_output(["pkg-config", "--modversion", pkgconfig_name])
    if not v:
        v = command_output(["dpkg-query", "-W", "-f=${Version}", deb_name])
    return v or "not found"


def machine(build, tools):
    cpu = "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    ram = "unknown"
    try:
        kib = int(re.search(r"MemTotal:\s+(\d+)", Path("/proc/meminfo").read_text()).group(1))
        ram = f"{kib / (1 << 20):.1f} GiB"
    except (OSError, AttributeError):
        pass
    os_name = platform.system()
    try:
        os_name = re.search(r'PRETTY_NAME="([^"]*)"', Path("/etc/os-release").read_text()).group(1)
    except (OSError, AttributeError):
        pass
    cxx = cache_value(build, "CMAKE_CXX_COMPILER") or "c++"
    compiler = command_output([cxx, "--version"]).splitlines()
    libxml = re.search(r"using libxml version (\d+)", command_output(["xmllint", "--version"], "stderr"))
    libxml = libxml.group(1) if libxml else "not found"
    if libxml.isdigit() and len(libxml) >= 5:  # 20914 -> 2.9.14
        libxml = f"{int(libxml[:-4])}.{int(libxml[-4:-2])}.{int(libxml[-2:])}"
    commit = command_output(["git", "-C", str(SOURCE_DIR), "rev-parse", "--short", "HEAD"]) or "unknown"
    dirty = command_output(["git", "-C", str(SOURCE_DIR), "status", "--porcelain", "--untracked-files=no"])
    load = " / ".join(f"{x:.2f}" for x in os.getloadavg())
    return [
        ("CPU", f"{cpu}; {os.cpu_count()} logical CPUs ({len(os.sched_getaffinity(0))} usable)"),
        ("RAM", ram),
        ("OS", f"{os_name}, Linux {platform.release()}"),
        ("compiler", f"{compiler[0] if compiler else cxx}; CMAKE_BUILD_TYPE={cache_value(build, 'CMAKE_BUILD_TYPE') or '?'}"),
        ("setplaytool", f"{command_output([tools['setplaytool'], '--version'])}, commit {commit}{' (modified)' if dirty else ''}"),
        ("peers", f"tinyxml2 {package_version('tinyxml2', 'libtinyxml2-dev')}, "
                  f"pugixml {package_version('pugixml', 'libpugixml-dev')}, libxml2 {libxml} (xmllint), "
                  f"Google Benchmark {package_version('benchmark', 'libbenchmark-dev')}"),
        ("load average at start (1/5/15 min)", load),
    ]


# --- inputs -----------------------------------------------------------------------


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def checked(argv, what):
    r = subprocess.run([str(a) for a in argv], capture_output=True, text=True)
    if r.returncode != 0:
        raise Failure(f"{what}: exit {r.returncode}: {r.stderr.strip()[-500:]}")
    return r.stdout


def make_inputs(tools, sizes, work):
    """name -> {sexpr, xml, spb: Path}; the generated playbooks and the examples."""
    inputs = {}
    for mib in sizes:
        name = f"{mib} MiB"
        sexpr, xml = work / f"gen-{mib}.setplay", work / f"gen-{mib}.xml"
        log(f"generating {name} (seed {SEED})")
        checked([tools["gen"], "--seed", SEED, "--size", f"{mib}M", "-o", sexpr], "setplay-gen")
        # The generator's warning-heavy kind (the round-trip tests' shapes), for
        # one `lint` row: what rendering thousands of warnings costs.
        warnings = work / f"gen-{mib}-warnings.setplay"
        checked([tools["gen"], "--seed", SEED, "--size", f"{mib}M", "--warnings", "-o", warnings], "setplay-gen --warnings")
        # The XML form is setplaytool's XML syntax (docs/xml-format.md), which
        # `setplay-gen --xml` writes too (the library's XML writer).
        checked([tools["setplaytool"], "convert", "--to", "xml", "-o", xml, sexpr], "convert --to xml")
        inputs[name] = {"sexpr": sexpr, "xml": xml, "warnings": warnings}
    # The same seed gives the same bytes: checked on the smallest size.
    first = sizes[0]
    again = work / "gen-again.setplay"
    checked([tools["gen"], "--seed", SEED, "--size", f"{first}M", "-o", again], "setplay-gen")
    if sha256(again) != sha256(work / f"gen-{first}.setplay"):
        raise Failure("setplay-gen is not deterministic: two runs with one seed differ")
    again.unlink()

    # examples/: the directory as shipped, each file as XML (setplaytool's own
    # converter, not timed), and all files concatenated into one playbook for
    # the verbs that take one file.
    files = sorted((SOURCE_DIR / "examples").glob("*.setplay"))
    if not files:
        raise Failure(f"no examples in {SOURCE_DIR / 'examples'}")
    xml_dir = work / "examples-xml"
    xml_dir.mkdir()
    for f in files:
        checked([tools["setplaytool"], "convert", "--to", "xml", "-o", xml_dir / (f.stem + ".xml"), f], "convert examples")
    cat = work / "examples.setplay"
    with open(cat, "wb") as out:
        for f in files:
            out.write(f.read_bytes())
            out.write(b"\n")
    cat_xml = work / "examples.xml"
    checked([tools["setplaytool"], "convert", "--to", "xml", "-o", cat_xml, cat], "convert examples")
    inputs["examples"] = {"sexpr": cat, "xml": cat_xml, "dir": SOURCE_DIR / "examples",
                          "xml_files": sorted(xml_dir.glob("*.xml"))}

    # The binary form, for decode: what encode writes (untimed here).
    for name, paths in inputs.items():
        paths["spb"] = work / f"{name.replace(' ', '')}.spb"
        checked([tools["setplaytool"], "encode", "-o", paths["spb"], paths["sexpr"]], f"encode {name}")
    return inputs


def same_content_check(tools, inputs, work):
    """The XML form holds the same playbook as the s-expression one: both print
    the same canonical s-expressions. Checked where it is cheap (the smallest
    input and the examples)."""
    notes = []
    for name in [n for n in inputs if n != "examples"][:1] + ["examples"]:
        paths = inputs[name]
        a = checked([tools["setplaytool"], "fmt", paths["sexpr"]], "fmt")
        b = checked([tools["setplaytool"], "convert", "--to", "sexpr", paths["xml"]], "convert --to sexpr")
        notes.append(f"{name} {'yes' if a == b else 'NO'}")
        if a != b:
            raise Failure(f"{name}: the XML form does not hold the same playbook as the s-expression form")
    return notes


# --- the suite ----------------------------------------------------------------------


def run_suite(tools, inputs, runs_for, work, have_pugixml, timeout):
    """Every row: (input name, Measurement)."""
    rows = []
    tool = tools["setplaytool"]
    runner = Runner(tools["measure"], work, timeout)
    # The floor: what any process started this way reports.
    rows.append(("floor", runner.measure("/bin/true", "nothing", 1, ["/bin/true"], 5)))
    # Start-up: lint of one small setplay, where the process's fixed costs are
    # nearly all of it. More runs: the numbers are a millisecond or two.
    one = SOURCE_DIR / "examples" / STARTUP_EXAMPLE
    startup_runs = max(runs_for("examples"), 21)
    rows.append(("floor", runner.measure("/bin/true (start-up runs)", "nothing", 1, ["/bin/true"], startup_runs)))
    rows.append(("floor", runner.measure("setplaytool lint, one 2 KB setplay", "s-expr", one.stat().st_size,
                                         [tool, "lint", one], startup_runs)))
    # What loading libstdc++ and tinyxml2 as shared libraries costs by itself.
    rows.append(("floor", runner.measure("setplay-peer none", "nothing", 1, [tools["peer"], "none"], startup_runs)))
    for name, p in inputs.items():
        n = runs_for(name)
        sx, xml, spb = p["sexpr"], p["xml"], p["spb"]
        sx_bytes, xml_bytes, spb_bytes = sx.stat().st_size, xml.stat().st_size, spb.stat().st_size

        def add(label, form, size, argv, stdout_name=None):
            rows.append((name, runner.measure(label, form, size, argv, n, stdout_name)))

        add("setplaytool lint", "s-expr", sx_bytes, [tool, "lint", sx])
        if "warnings" in p:
            add("setplaytool lint, warning-heavy playbook", "s-expr", p["warnings"].stat().st_size,
                [tool, "lint", p["warnings"]])
        add("setplaytool lint", "XML", xml_bytes, [tool, "lint", xml])
        add("setplaytool fmt > file", "s-expr", sx_bytes, [tool, "fmt", sx], "fmt.out")
        add("setplaytool convert --to xml -o file", "s-expr", sx_bytes,
            [tool, "convert", "--to", "xml", "-o", work / "convert.xml", sx])
        add("setplaytool graph -o file", "s-expr", sx_bytes, [tool, "graph", "-o", work / "graph.dot", sx])
        add("setplaytool encode -o file", "s-expr", sx_bytes, [tool, "encode", "-o", work / "encode.spb", sx])
        add("setplaytool decode > file", "binary", spb_bytes, [tool, "decode", spb], "decode.out")
        add("tinyxml2 DOM (setplay-peer)", "XML", xml_bytes, [tools["peer"], "tinyxml2", xml])
        if have_pugixml:
            add("pugixml DOM (setplay-peer)", "XML", xml_bytes, [tools["peer"], "pugixml", xml])
        add("xmllint --noout", "XML", xml_bytes, ["xmllint", "--noout", xml])
        if name == "examples":
            files = p["xml_files"]
            dir_bytes = sum(f.stat().st_size for f in sorted(p["dir"].glob("*.setplay")))
            xml_files_bytes = sum(f.stat().st_size for f in files)
            add("setplaytool lint examples/", f"s-expr, {len(files)} files", dir_bytes, [tool, "lint", p["dir"]])
            add("setplaytool lint -j 1 examples/", f"s-expr, {len(files)} files", dir_bytes,
                [tool, "lint", "-j", "1", p["dir"]])
            add("xmllint --noout examples/*.xml", f"XML, {len(files)} files", xml_files_bytes,
                ["xmllint", "--noout", *files])
    return rows


def google_benchmark(tools, quick, work):
    """The in-memory view (setplay-bench): name -> (MiB/s, input bytes)."""
    if not tools.get("bench"):
        return None
    out = work / "bench.json"
    argv = [tools["bench"], f"--benchmark_out={out}", "--benchmark_out_format=json"]
    if quick:
        argv += ["--benchmark_filter=examples|/1MiB", "--benchmark_min_time=0.05"]
    log("setplay-bench (Google Benchmark, in memory)")
    r = subprocess.run([str(a) for a in argv], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0 or not out.exists():
        log(f"setplay-bench FAILED ({r.returncode}): {r.stderr.strip()[-300:]}")
        return {"error": f"exit {r.returncode}"}
    results = {}
    for b in json.loads(out.read_text())["benchmarks"]:
        if b.get("error_occurred"):
            results[b["name"]] = None
            continue
        results[b["name"].split("/iterations:")[0]] = (b["bytes_per_second"] / MIB, int(b["input_bytes"]))
    return results


# --- the report ---------------------------------------------------------------------


def fmt_bytes(n):
    return f"{n / MIB:.2f} MiB" if n >= MIB / 4 else f"{n / 1024:.1f} KiB"


def find(rows, name, label, form=None):
    for n, m in rows:
        if n == name and m.label == label and (form is None or m.form == form) and m.ok:
            return m
    return None


def ratio(a, b):
    return a / b if a is not None and b else None


def show(x, spec=".2f", suffix="×"):
    return "n/a" if x is None else f"{x:{spec}}{suffix}"


def report(args, info, inputs, notes, rows, gbench, have_pugixml, elapsed):
    p = print
    p("# setplaytool benchmark report")
    p()
    p(f"`bench/run_bench.sh {args.build}{' --quick' if args.quick else ''}` — "
      f"{'quick mode: 1 MiB only' if args.quick else 'full run'}; "
      f"{args.runs_note}; total time of the run {elapsed:.0f} s.")
    p()
    p("## Machine")
    p()
    for k, v in info:
        p(f"- **{k}**: {v}")
    p()
    p("## Inputs")
    p()
    p(f"The s-expression form generated by `setplay-gen --seed {SEED} --size NM` (one seed: the same bytes on "
      "every run; checked by generating the smallest input twice); `examples` is `examples/*.setplay` "
      "concatenated in name order. The XML form of each is `setplaytool convert --to xml` of it, the binary "
      "form what `setplaytool encode` writes (both made before the timing). Same content in both text forms "
      "(`fmt` of one = `convert --to sexpr` of the other): " + "; ".join(notes) + ".")
    p()
    p("| input | s-expr | XML | binary | sha256 (first 12 hex digits) of s-expr / XML |")
    p("|---|---:|---:|---:|---|")
    for name, paths in inputs.items():
        p(f"| {name} | {paths['sexpr'].stat().st_size:,} B | {paths['xml'].stat().st_size:,} B "
          f"| {paths['spb'].stat().st_size:,} B | `{sha256(paths['sexpr'])[:12]}` / `{sha256(paths['xml'])[:12]}` |")
    p()

    p("## Every command, as a process")
    p()
    p("Wall time from process start to exit, the median of the runs (min–max in brackets). MiB/s = bytes of "
      "the input form the command reads / 2^20 / median wall time. Peak RSS = the largest `ru_maxrss` of "
      "the runs (from `wait4`); RSS/B = peak RSS / input bytes. Output goes to a file in the work directory "
      "(`> file`: stdout redirected to it). Every process is started by `setplay-measure`.")
    floor = find(rows, "floor", "/bin/true")
    if floor:
        p()
        p(f"The floor, `/bin/true` started the same way: {floor.wall * 1e3:.1f} ms, peak RSS "
          f"{floor.peak_rss / MIB:.1f} MiB.")
    start = find(rows, "floor", "setplaytool lint, one 2 KB setplay")
    start_floor = find(rows, "floor", "/bin/true (start-up runs)")
    if start and start_floor:
        p()
        cxx = find(rows, "floor", "setplay-peer none")
        cxx_note = (f", `setplay-peer none` (a process that only loads libstdc++ and the XML libraries as "
                    f"shared libraries, as setplaytool loads libstdc++ and tinyxml2) {cxx.wall * 1e3:.2f} ms" if cxx else "")
        p(f"Start-up: `setplaytool lint examples/{STARTUP_EXAMPLE}` ({start.input_bytes:,} bytes, one setplay) "
          f"{start.wall * 1e3:.2f} ms, `/bin/true` {start_floor.wall * 1e3:.2f} ms{cxx_note} (medians of "
          f"{len(start.walls)} runs each).")
    lint_notes = [f"{n}: `{m.stderr_tail}`" for n, m in rows
                  if m.ok and m.label.startswith("setplaytool lint") and m.form == "s-expr" and m.stderr_tail
                  and n != "floor"]
    p()
    p("The generated playbooks lint clean (`setplay-gen`'s default); the row *lint, warning-heavy playbook* "
      "reads `setplay-gen --warnings` of the same seed and size, the round-trip tests' kind (unreachable "
      "steps, directives for non-participants, unused declarations...), whose warnings `lint` renders to "
      "stderr (a file here), which is part of its time."
      + (" What `lint` said last: " + "; ".join(lint_notes) + "." if lint_notes else ""))
    for name in inputs:
        p()
        p(f"### {name}")
        p()
        p("| command | reads | input | wall ms (min–max) | MiB/s | peak RSS | RSS/B |")
        p("|---|---|---:|---:|---:|---:|---:|")
        for n, m in rows:
            if n != name:
                continue
            if not m.ok:
                p(f"| {m.label} | {m.form} | {fmt_bytes(m.input_bytes)} | {'' if m.skipped else 'FAILED: '}{m.error} | | | |")
                continue
            spread = f"({min(m.walls) * 1e3:.1f}–{max(m.walls) * 1e3:.1f})" if len(m.walls) > 1 else ""
            p(f"| {m.label} | {m.form} | {fmt_bytes(m.input_bytes)} | {m.wall * 1e3:.1f} {spread} "
              f"| {m.mibps:.1f} | {m.peak_rss / MIB:.1f} MiB | {m.rss_per_byte:.2f} |")
        if not have_pugixml:
            p("| pugixml DOM (setplay-peer) | XML | | n/a: built without pugixml | | | |")

    generated = [n for n in inputs if n != "examples"]
    peers = ["tinyxml2 DOM (setplay-peer)", "pugixml DOM (setplay-peer)", "xmllint --noout"]
    p()
    p("## `lint` against the peers")
    p()
    p("Throughput ratio = `lint` MiB/s on the s-expression form / the peer's MiB/s on the XML form (each "
      "over its own bytes). Same-content ratio = the peer's wall time on the XML form / `lint`'s wall time on "
      "the s-expression form of the same playbook (above 1: `lint` is done sooner).")
    p()
    p("| input | peer | lint MiB/s | peer MiB/s | throughput ratio | same-content ratio |")
    p("|---|---|---:|---:|---:|---:|")
    for name in inputs:
        lint = find(rows, name, "setplaytool lint", "s-expr")
        for peer in peers:
            m = find(rows, name, peer)
            if m is None:
                continue
            p(f"| {name} | {peer.split(' (')[0]} | {show(lint and lint.mibps, '.1f', '')} | {m.mibps:.1f} "
              f"| {show(ratio(lint and lint.mibps, m.mibps))} | {show(ratio(m.wall, lint and lint.wall))} |")
    p()

    p("## Scaling")
    p()
    if len(generated) < 2:
        p("n/a: needs two sizes (the full run measures 1, 10 and 100 MiB).")
    else:
        pairs = list(zip(generated, generated[1:]))
        head = " | ".join(f"time({b}) / time({a})" for a, b in pairs)
        p("Median wall time of the larger input / that of the smaller one; the inputs grow by the factor in "
          "the first row (setplay-gen overshoots its target by at most one setplay). Process start-up is "
          "included, which flatters the smallest step a little.")
        p()
        p(f"| command | reads | {head} |")
        p("|---|---|" + "---:|" * len(pairs))
        first = find(rows, generated[0], "setplaytool lint", "s-expr")
        byte_cells = []
        for a, b in pairs:
            ma, mb = find(rows, a, "setplaytool lint", "s-expr"), find(rows, b, "setplaytool lint", "s-expr")
            byte_cells.append(show(ratio(mb and mb.input_bytes, ma and ma.input_bytes)))
        if first:
            p(f"| (input bytes) | s-expr | {' | '.join(byte_cells)} |")
        seen = []
        for n, m in rows:
            key = (m.label, m.form)
            if key in seen or n == "floor" or m.label.endswith("examples/") or "examples/*" in m.label:
                continue
            seen.append(key)
            cells = []
            for a, b in pairs:
                ma, mb = find(rows, a, *key), find(rows, b, *key)
                cells.append(show(ratio(mb and mb.wall, ma and ma.wall)))
            p(f"| {m.label} | {m.form} | {' | '.join(cells)} |")
    p()

    if gbench is not None:
        p("## In memory (Google Benchmark, `setplay-bench`)")
        p()
        if "error" in gbench:
            p(f"FAILED: {gbench['error']}")
        else:
            p("A second view without process start-up or file I/O: `read/setplay` is `setplay::read_buffer` "
              "(the reader only, no semantic checks) on the s-expression form; `read/tinyxml2` and "
              "`read/pugixml` parse into a DOM the XML that `setplay-gen --xml` writes (the same playbook in the "
              "XML syntax, as `convert --to xml` writes it). MiB/s per CPU time, as Google Benchmark "
              "reports it.")
            p()
            p("| benchmark | input | MiB/s |")
            p("|---|---:|---:|")
            for bname, v in gbench.items():
                p(f"| {bname} | " + ("skipped | |" if v is None else f"{fmt_bytes(v[1])} | {v[0]:.1f} |"))
        p()

    p("## Targets")
    p()
    p("Reported, never asserted. Evaluated on the largest generated input unless said otherwise.")
    p()
    p("| target | measured | |")
    p("|---|---|---|")
    big = generated[-1]

    def verdict(ok):
        return "n/a" if ok is None else ("**met**" if ok else "**missed**")

    lint = find(rows, big, "setplaytool lint", "s-expr")
    tiny = find(rows, big, "tinyxml2 DOM (setplay-peer)")
    pugi = find(rows, big, "pugixml DOM (setplay-peer)")
    r = ratio(lint and lint.mibps, tiny and tiny.mibps)
    same = ratio(tiny and tiny.wall, lint and lint.wall)
    pugi_note = (f"; pugixml {pugi.mibps:.1f} MiB/s, lint at {lint.mibps / pugi.mibps:.2f}× of it"
                 if pugi and lint else "; pugixml n/a")
    p(f"| `lint` (parse + check) ≥ {TARGET_LINT_VS_TINYXML2:g}× tinyxml2 MiB/s ({big}), aiming at pugixml "
      f"| {show(r)} ({show(lint and lint.mibps, '.1f', '')} vs {show(tiny and tiny.mibps, '.1f', '')} MiB/s; "
      f"same content {show(same)}{pugi_note}) | {verdict(None if r is None else r >= TARGET_LINT_VS_TINYXML2)} |")
    rss = lint.rss_per_byte if lint else None
    worst = max((m for n, m in rows if n == big and m.ok and m.label.startswith("setplaytool")),
                key=lambda m: m.rss_per_byte, default=None)
    worst_note = (f"; the most of any command: {worst.label} {worst.rss_per_byte:.2f} (per byte of its "
                  f"{worst.form} input)" if worst else "")
    p(f"| peak RSS ≤ {TARGET_RSS_PER_BYTE:g} B per input byte (`lint`, {big}) | {show(rss, '.2f', ' B/B')}"
      f"{worst_note} | {verdict(None if rss is None else rss <= TARGET_RSS_PER_BYTE)} |")
    if len(generated) < 2:
        p(f"| 10× the input ⇒ ≤ {TARGET_SCALING:g}× the time (`lint`) | n/a in --quick mode | n/a |")
    else:
        steps = []
        for a, b in zip(generated, generated[1:]):
            ma, mb = find(rows, a, "setplaytool lint", "s-expr"), find(rows, b, "setplaytool lint", "s-expr")
            steps.append((f"{b}/{a}", ratio(mb and mb.wall, ma and ma.wall)))
        ok = None if any(v is None for _, v in steps) else all(v <= TARGET_SCALING for _, v in steps)
        p(f"| 10× the input ⇒ ≤ {TARGET_SCALING:g}× the time (`lint`) | "
          + ", ".join(f"{k}: {show(v)}" for k, v in steps) + f" | {verdict(ok)} |")
    ex = find(rows, "examples", "setplaytool lint examples/")
    xl = find(rows, "examples", "xmllint --noout examples/*.xml")
    r = ratio(ex and ex.wall, xl and xl.wall)
    p(f"| `lint examples/` ≤ {TARGET_EXAMPLES_VS_XMLLINT:g}× the time of `xmllint --noout` on the same files as XML "
      f"| {show(r)} ({show(ex and ex.wall * 1e3, '.1f', ' ms')} vs {show(xl and xl.wall * 1e3, '.1f', ' ms')}) "
      f"| {verdict(None if r is None else r <= TARGET_EXAMPLES_VS_XMLLINT)} |")
    start = find(rows, "floor", "setplaytool lint, one 2 KB setplay")
    start_floor = find(rows, "floor", "/bin/true (start-up runs)")
    r = ratio(start and start.wall, start_floor and start_floor.wall)
    p(f"| start-up: `lint` of one 2 KB setplay ≤ {TARGET_STARTUP_VS_FLOOR:g}× `/bin/true` started the same way "
      f"| {show(r)} ({show(start and start.wall * 1e3, '.2f', ' ms')} vs "
      f"{show(start_floor and start_floor.wall * 1e3, '.2f', ' ms')}) "
      f"| {verdict(None if r is None else r <= TARGET_STARTUP_VS_FLOOR)} |")


BEGIN, END = "<!-- run_bench:begin -->", "<!-- run_bench:end -->"


def update_doc(path, text):
    """Replaces what stands between the markers in `path` by the report, without
    its title and with its headings one level down, under the document's own."""
    doc = path.read_text()
    if doc.count(BEGIN) != 1 or doc.count(END) != 1 or doc.index(BEGIN) > doc.index(END):
        raise Failure(f"{path}: needs exactly one {BEGIN} ... {END} pair")
    text = re.sub(r"\A# [^\n]*\n", "", text)
    body = re.sub(r"^(#+) ", lambda m: "#" * min(len(m.group(1)) + 1, 6) + " ", text, flags=re.M)
    head, rest = doc.split(BEGIN)
    tail = rest.split(END)[1]
    path.write_text(f"{head}{BEGIN}\n{body.strip()}\n{END}{tail}")
    log(f"report written into {path}")


# --- main ---------------------------------------------------------------------------


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("build", nargs="?", default="build/release", help="the build directory (default build/release)")
    parser.add_argument("--quick", action="store_true", help="1 MiB only, one run per command")
    parser.add_argument("--runs", type=int, help="runs per command (default: 7, 5, 3 for 1, 10, 100 MiB; 11 for examples)")
    parser.add_argument("--sizes", help="comma-separated MiB sizes (default 1,10,100; --quick: 1)")
    parser.add_argument("--workdir", help="where inputs and outputs go (default: a fresh temporary directory, removed)")
    parser.add_argument("--timeout", type=int, default=90,
                        help="seconds one run may take (default 90); a command over it is skipped for larger inputs")
    parser.add_argument("--no-gbench", action="store_true", help="skip the Google Benchmark view")
    parser.add_argument("--update-doc", metavar="FILE",
                        help="also put the report into FILE (docs/performance.md) between its report markers")
    args = parser.parse_args()

    build = Path(args.build).resolve()
    args.build = args.build
    tools = {"setplaytool": build / "cli" / "setplaytool", "gen": build / "bench" / "setplay-gen",
             "peer": build / "bench" / "setplay-peer", "bench": build / "bench" / "setplay-bench",
             "measure": build / "bench" / "setplay-measure"}
    for key in ("setplaytool", "gen", "peer", "measure"):
        if not os.access(tools[key], os.X_OK):
            sys.exit(f"run_bench: {tools[key]} missing: build with the bench on first "
                     "(`cmake --preset release && cmake --build --preset release`)")
    if args.no_gbench or not os.access(tools["bench"], os.X_OK):
        if not args.no_gbench:
            log("setplay-bench not built (Google Benchmark missing?): the in-memory view is skipped")
        tools["bench"] = None
    if shutil.which("xmllint") is None:
        sys.exit("run_bench: xmllint missing (Debian: libxml2-utils)")
    have_pugixml = subprocess.run([str(tools["peer"]), "pugixml", "/dev/null"], capture_output=True).returncode != 77
    if not have_pugixml:
        log("setplay-peer was built without pugixml: its rows are n/a")

    sizes = [int(s) for s in (args.sizes or ("1" if args.quick else "1,10,100")).split(",")]
    default_runs = {1: 7, 10: 5, 100: 3}

    def runs_for(name):
        if args.runs:
            return args.runs
        if args.quick:
            return 1
        if name == "examples":
            return 11
        return default_runs.get(int(name.split()[0]), 3)

    args.runs_note = (f"{args.runs} runs per command" if args.runs else "1 run per command" if args.quick
                      else "runs per command: 7 (1 MiB), 5 (10 MiB), 3 (100 MiB), 11 (examples)")

    start = time.perf_counter()
    info = machine(build, tools)
    made = Path(args.workdir) if args.workdir else Path(tempfile.mkdtemp(prefix="setplay-bench-"))
    made.mkdir(parents=True, exist_ok=True)
    failed = False
    try:
        inputs = make_inputs(tools, sizes, made)
        notes = same_content_check(tools, inputs, made)
        rows = run_suite(tools, inputs, runs_for, made, have_pugixml, args.timeout)
        gbench = google_benchmark(tools, args.quick, made)
        failed = any(not m.ok and not m.skipped for _, m in rows) or (gbench is not None and "error" in gbench)
        text = io.StringIO()
        with contextlib.redirect_stdout(text):
            report(args, info, inputs, notes, rows, gbench, have_pugixml, time.perf_counter() - start)
        sys.stdout.write(text.getvalue())
        if args.update_doc:
            update_doc(Path(args.update_doc), text.getvalue())
    except Failure as e:
        log(f"error: {e}")
        return 1
    finally:
        if not args.workdir:
            shutil.rmtree(made, ignore_errors=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
