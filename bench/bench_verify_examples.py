#!/usr/bin/env python3
"""bench_verify_examples.py TOOL [EXAMPLE.setplay...]: `verify` of every example under --loss none
and --loss drop; a Markdown table (docs/verification.md, "Results") of each
setplay's properties, states (the largest of its pan runs), pan seconds,
memory and the wall time of the whole verify run (which includes compiling
pan.c once, and with the interval clock the replay of each violation).
The clock column: exact (tick 1), or the interval clock with its G.
A property proved from the model's structure (no pan run) says so."""
import json
import pathlib
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent


def main():
    tool = sys.argv[1]
    print("| example | setplay | loss | clock | termination | bounded_leaving | no_split | directive_safety | liveness | states (max) | pan s (sum) | MB (max) | wall s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    chosen = sys.argv[2:]
    for example in sorted((ROOT / "examples").glob("*.setplay")):
        if chosen and example.name not in chosen:
            continue
        for loss in ("none", "drop"):
            start = time.monotonic()
            r = subprocess.run([tool, "verify", "--loss", loss, "--format", "json", str(example)],
                               capture_output=True, text=True)
            wall = time.monotonic() - start
            try:
                report = json.loads(r.stdout)
            except json.JSONDecodeError:
                print(f"| {example.name} | (verify exited {r.returncode}: {r.stderr.strip()[:80]}) |")
                continue
            n = len(report["setplays"])
            for sp in report["setplays"]:
                props = {p["name"]: p for p in sp["properties"]}
                # "proved (structure)": proved from the model's structure, without pan
                cells = [props[k]["status"].replace("_", " ") +
                         (" (structure)" if props[k].get("method") == "structure" else "") for k in
                         ("termination", "bounded_leaving", "no_split", "directive_safety", "liveness")]
                states = max(p["states"] for p in sp["properties"])
                secs = sum(p["milliseconds"] for p in sp["properties"]) / 1000
                mb = max(p["memory_mb"] for p in sp["properties"])
                clock = (f"tick {sp['tick']}" if sp["tick"] != 1 else
                         f"interval G={sp['interval']}" if sp.get("interval", 1) > 1 else "exact")
                print(f"| {example.name} | {sp['setplay']} | {loss} | {clock} | {' | '.join(cells)} | {states:,} | {secs:.2f} | {mb} | {wall / n:.1f} |")
                sys.stdout.flush()


if __name__ == "__main__":
    main()
