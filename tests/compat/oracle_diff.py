#!/usr/bin/env python3
"""Differential test of setplaytool against the original library's parser.

    oracle_diff.py --tool T --oracle-src DIR --oracle-out DIR [--irgen BIN --generated N]
                   [--first-seed S] [--rules RULES_MD] [--checks 123] [--keep DIR] INPUT...

The oracle (../shared/tools/libsetplay-oracle, docs/compat.md) is built from
its own folder into --oracle-out with its build.sh; it is never copied into
the project. When --oracle-src does not exist the test is skipped (exit 77).

The files checked are every *.setplay below each INPUT (a file or folder),
every ```setplay block of --rules, and N playbooks of tests/support's
generator (setplay_irgen_dump, seeds S..S+N-1). For each file:

  1. the oracle loads it  =>  `lint` reports no error (SP10xx, errors of
     meaning that the library does not check, aside);
  2. `lint --compat libsetplay` reports no error and no SP13xx  =>  the oracle loads it;
  3. the oracle loads it  =>  `fmt --dialect libsetplay` succeeds, and its output
     loads in the oracle with the same WRITE lines (the library's write());
     whenever `fmt --dialect libsetplay` succeeds on a file `lint` accepts
     (fmt needs only a readable file), its output loads. Where the library
     misreads the input (SP1308, SP1310, SP1317), see check 3 below.

With --rules, every SP13xx section's failing example must fail in the oracle
and its passing example must load there (kind R). A section that says
`Oracle reads: `TEXT`` is a silent misreading: its failing example loads, and
the library's write() of it must contain TEXT.

Every disagreement is printed with the file's origin; the last line is the
figures (`files N, oracle loads L, compat-clean C, disagreements D`); the
exit code is 1 on any disagreement.
"""
import argparse
import concurrent.futures
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import rules_test  # noqa: E402  (its parser of docs/rules.md)

TIMEOUT = 120
LINT_BATCH = 200


def build_oracle(src, out):
    binary = os.path.join(out, "libsetplay-oracle")
    sources = [os.path.join(src, "src", f) for f in os.listdir(os.path.join(src, "src"))]
    if os.path.exists(binary) and all(os.path.getmtime(s) <= os.path.getmtime(binary) for s in sources):
        return binary
    os.makedirs(out, exist_ok=True)
    p = subprocess.run(["sh", os.path.join(src, "build.sh"), out], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    if p.returncode != 0 or not os.path.exists(binary):
        sys.exit(f"cannot build the oracle:\n{p.stdout.decode('utf-8', 'replace')}")
    return binary


class Oracle:
    def __init__(self, binary):
        self.binary = binary

    def run(self, path):
        """(loads, WRITE lines, first failure line)."""
        try:
            p = subprocess.run([self.binary, path], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, timeout=TIMEOUT)
        except subprocess.TimeoutExpired:
            return False, [], "oracle timed out"
        lines = p.stdout.decode("utf-8", "replace").splitlines()
        writes = [line for line in lines if line.startswith("WRITE ")]
        failure = next((line for line in lines if line.split(" ", 1)[0] in ("ERR", "DUP", "REMAINDER", "CRASH")), "")
        loaded = p.returncode == 0  # a file without setplays loads too: nothing in it
        return loaded, writes, failure[:200]


def collect(inputs, rules_md, irgen, first_seed, generated, work):
    """[(path in work, origin)]: every file copied under a unique name."""
    cases = []

    def add(text_or_path, origin, is_text=False):
        path = os.path.join(work, f"case{len(cases):05d}.setplay")
        if is_text:
            with open(path, "w", encoding="utf-8") as f:
                f.write(text_or_path)
        else:
            shutil.copyfile(text_or_path, path)
        cases.append((path, origin))

    for root in inputs:
        if os.path.isfile(root):
            add(root, root)
            continue
        for folder, dirs, files in os.walk(root):
            dirs.sort()
            for name in sorted(files):
                if name.endswith(".setplay"):
                    add(os.path.join(folder, name), os.path.join(folder, name))
    if rules_md:
        for s in rules_test.parse_rules(rules_md):
            for which in ("failing", "passing"):
                text = getattr(s, which)
                if text is not None:
                    add(text, f"{rules_md}: {s.code} {which} example", is_text=True)
    if generated:
        gen_dir = os.path.join(work, "generated")
        os.makedirs(gen_dir)
        subprocess.run([irgen, gen_dir, str(first_seed), str(generated)], check=True)
        for seed in range(first_seed, first_seed + generated):
            add(os.path.join(gen_dir, f"gen-{seed}.setplay"), f"generated playbook, seed {seed}")
    return cases


def misreadings(rules_md):
    """{code: TEXT} of the `Oracle reads: `TEXT`` lines of docs/rules.md."""
    found, code = {}, None
    with open(rules_md, encoding="utf-8") as f:
        for line in f:
            m = re.match(r"^## (SP\d{4}) ", line)
            if m:
                code = m.group(1)
            m = re.match(r"^Oracle reads: `([^`]*)`", line.strip())
            if m and code:
                found[code] = m.group(1)
    return found


def lint_batch(tool, options, paths):
    """{path: [diagnostic]} for a batch of files (one tool run per LINT_BATCH files)."""
    found = {p: [] for p in paths}
    for i in range(0, len(paths), LINT_BATCH):
        batch = paths[i:i + LINT_BATCH]
        p = subprocess.run([tool, "lint", "--format", "json", "--no-config"] + options + batch,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=TIMEOUT * 10)
        try:
            report = json.loads(p.stdout)
        except ValueError:
            sys.exit(f"lint gave no JSON (exit {p.returncode}):\n{p.stderr.decode('utf-8', 'replace')[:2000]}")
        for d in report.get("diagnostics", []):
            f = d.get("file")
            if f in found:
                found[f].append(d)
            else:  # a path lint spells differently: match by name
                for q in batch:
                    if f and os.path.basename(q) == os.path.basename(f):
                        found[q].append(d)
    # A name or id used in two files is a clash of the batch, not of a file:
    # lint those files again alone.
    for p in paths:
        if any(d.get("code") in ("SP1011", "SP1012") for d in found[p]):
            found.update(lint_batch(tool, options, [p]) if len(paths) > 1 else {})
    return found


def fmt_dialect(tool, path, out_path):
    """(ok, stderr): `fmt --dialect libsetplay PATH > OUT`."""
    p = subprocess.run([tool, "fmt", "--dialect", "libsetplay", path],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=TIMEOUT)
    with open(out_path, "wb") as f:
        f.write(p.stdout)
    return p.returncode == 0, p.stderr.decode("utf-8", "replace")


def same_writes(a, b):
    """The library prints a negative zero as `-0`; setplaytool reads `-0` as 0."""
    def norm(lines):
        return [re.sub(r" -0(?=[ )]|$)", " 0", w) for w in lines]
    return a == b or norm(a) == norm(b)


def describe(diags):
    return ", ".join(f"{d.get('code')} {d.get('line', '?')}:{d.get('column', '?')} {d.get('message', '')}"
                     for d in diags)[:400]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    ap.add_argument("--oracle-src", required=True)
    ap.add_argument("--oracle-out", required=True)
    ap.add_argument("--irgen")
    ap.add_argument("--generated", type=int, default=0)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--rules")
    ap.add_argument("--checks", default="123")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--keep", help="keep the files checked in this folder")
    ap.add_argument("inputs", nargs="*")
    args = ap.parse_args()
    if not os.path.isdir(args.oracle_src):
        print(f"skipped: no oracle at {args.oracle_src}")
        return 77
    oracle = Oracle(build_oracle(args.oracle_src, args.oracle_out))
    tool = os.path.abspath(args.tool)

    work = args.keep or tempfile.mkdtemp(prefix="oracle-diff-")
    os.makedirs(work, exist_ok=True)
    try:
        cases = collect(args.inputs, args.rules, args.irgen, args.first_seed, args.generated, work)
        paths = [p for p, _ in cases]
        origin = dict(cases)
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            verdicts = dict(zip(paths, pool.map(oracle.run, paths)))
        # `lint` is `lint --compat libsetplay` without its SP13xx: the option only
        # adds the spelling notes after reading and the compat pass
        # (driver/src/lint.cpp), so one run gives both.
        compat = lint_batch(tool, ["--compat", "libsetplay"], paths)
        plain = {p: [d for d in ds if not str(d.get("code", "")).startswith("SP13")] for p, ds in compat.items()}

        disagreements = []

        def disagree(kind, path, why):
            disagreements.append(kind)
            print(f"DISAGREE {kind}: {origin[path]} ({os.path.basename(path)}): {why}")

        # The SP13xx pages of docs/rules.md, judged by the oracle.
        misread = misreadings(args.rules) if args.rules else {}
        for p in paths:
            where = origin[p]
            if not where.startswith(f"{args.rules}: SP13"):
                continue
            code = where[len(f"{args.rules}: "):].split()[0]
            if where.endswith("failing example") and code in misread:
                if not verdicts[p][0] or not any(misread[code] in w for w in verdicts[p][1]):
                    disagree("R", p, f"the oracle does not load it as `{misread[code]}`: {verdicts[p][2]}")
            elif where.endswith("failing example") and verdicts[p][0]:
                disagree("R", p, "the failing example loads in the oracle")
            if where.endswith("passing example") and not verdicts[p][0]:
                disagree("R", p, f"the passing example does not load in the oracle: {verdicts[p][2]}")

        loads = [p for p in paths if verdicts[p][0]]
        clean = []
        for p in paths:
            # SP10xx are errors of meaning (a step id twice, a nextStep to nowhere):
            # the library does not check meaning, so it loads such files.
            errors = [d for d in plain[p] if d.get("severity") == "error" and not str(d.get("code", "")).startswith("SP10")]
            if "1" in args.checks and verdicts[p][0] and errors:
                disagree(1, p, f"the oracle loads it, lint reports {describe(errors)}")
            flagged = [d for d in compat[p] if d.get("severity") == "error" or str(d.get("code", "")).startswith("SP13")]
            if not flagged:
                clean.append(p)
                if "2" in args.checks and not verdicts[p][0]:
                    disagree(2, p, f"lint --compat libsetplay is clean, the oracle: {verdicts[p][2]}")

        if "3" in args.checks:
            # Where the library silently misreads the input, its write() is not
            # setplaytool's meaning, so the output is held to what the dialect
            # promises instead: a role that prefixes another (SP1308) and a step
            # id above 65535 (SP1317) it refuses with that code; tokens the
            # library would join across a line break (SP1310) it writes apart,
            # so that the output loads and has no join left.
            def codes(p):
                return {d.get("code") for d in compat[p]}

            def one(p):
                out = p[:-len(".setplay")] + ".libsetplay"
                ok, err = fmt_dialect(tool, p, out)
                return p, out, ok, err
            joined = []
            with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
                for p, out, ok, err in pool.map(one, paths):
                    refused = codes(p) & {"SP1308", "SP1317"}
                    if refused:
                        if ok:
                            disagree(3, p, f"fmt --dialect libsetplay writes a file the library misreads ({refused})")
                        elif not all(f"[{c}]" in err for c in refused):
                            disagree(3, p, f"fmt --dialect libsetplay refuses it without {refused}: {err[:300]}")
                        continue
                    if not ok:
                        # `(ptVar)` in :parameters loads in the oracle but crashes the
                        # library at run time (its README): refused on purpose.
                        if verdicts[p][0] and "[SP1313]" not in err:
                            disagree(3, p, f"the oracle loads it, fmt --dialect libsetplay fails: {err[:300]}")
                        continue
                    loaded, writes, failure = oracle.run(out)
                    lint_errors = any(d.get("severity") == "error" for d in plain[p])
                    joins = "SP1310" in codes(p)
                    # With a join the library's reading is not setplaytool's: the output
                    # must load where setplaytool's reading has no error.
                    if not loaded and ((verdicts[p][0] and not joins) or not lint_errors):
                        disagree(3, p, f"fmt --dialect libsetplay output does not load: {failure}")
                    elif joins:
                        joined.append((p, out))
                    elif verdicts[p][0] and not same_writes(writes, verdicts[p][1]):
                        disagree(3, p, "the library's write() of fmt --dialect libsetplay output differs from "
                                       "its write() of the input")
            if joined:
                again = lint_batch(tool, ["--compat", "libsetplay"], [out for _, out in joined])
                for p, out in joined:
                    if any(d.get("code") == "SP1310" for d in again[out]):
                        disagree(3, p, "fmt --dialect libsetplay output still has tokens the library joins (SP1310)")
        print(f"files {len(paths)}, oracle loads {len(loads)}, compat-clean {len(clean)}, "
              f"disagreements {len(disagreements)} (kind 1: {disagreements.count(1)}, kind 2: "
              f"{disagreements.count(2)}, kind 3: {disagreements.count(3)}, rules pages: {disagreements.count('R')})")
        return 1 if disagreements else 0
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
