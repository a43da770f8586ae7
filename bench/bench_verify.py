#!/usr/bin/env python3
"""bench_verify.py TOOL [--loss drop] [--only STEPSxROLES,...]: states and seconds of `setplaytool verify`
as a setplay grows: a chain of 5, 10, 20, 40 steps (2 roles, the lead alternating),
and 2, 4, 8 roles (a 3-step chain). Prints a Markdown table (docs/performance.md).
"""
import json
import subprocess
import sys
import tempfile
import time
import pathlib


def chain(steps, roles):
    names = [f"r{i}" for i in range(roles)]
    players = " ".join(f"(playerRole :roleName {n})" for n in names)
    parts = " ".join(f"(at {n} (pt :x {i * 5} :y 0))" for i, n in enumerate(names))
    out = []
    for s in range(steps):
        lead = names[s % roles]
        nxt = names[(s + 1) % roles]
        if s + 1 < steps:
            tr = (f"(nextStep :id {s + 1} :condition (canPassPl :from {lead} :to {nxt})"
                  f" :directives (do :players {nxt} :actions (intercept)))")
        else:
            tr = f"(finish :condition (canShoot :players {lead}))"
        out.append(f"(step :id {s} :waitTime 5 :abortTime 30 :participants (list {parts})"
                   f" :leadPlayer {lead} :transitions {tr})")
    return f"(setplay :name chain{steps}x{roles} :players (list {players}) :steps (seq {' '.join(out)}))\n"


def measure(tool, text, loss):
    with tempfile.TemporaryDirectory() as d:
        path = pathlib.Path(d) / "p.setplay"
        path.write_text(text)
        start = time.monotonic()
        r = subprocess.run([tool, "verify", "--loss", loss, "--format", "json", "--time-limit", "60", str(path)],
                           capture_output=True, text=True)
        wall = time.monotonic() - start
        try:
            props = json.loads(r.stdout)["setplays"][0]["properties"]
        except (json.JSONDecodeError, KeyError, IndexError):
            return None, f"verify exited {r.returncode}: {r.stderr.strip()[:80]}"
        if any(p["status"] == "failed" for p in props):
            reason = next(p.get("reason", "") for p in props if p["status"] == "failed")
            return None, f"{wall:.0f} s, {reason.strip().splitlines()[0][:80] if reason.strip() else 'failed'}"
        return props, wall


def main():
    tool = sys.argv[1]
    loss = sys.argv[sys.argv.index("--loss") + 1] if "--loss" in sys.argv else "drop"
    print(f"| setplay | loss | termination states | most states | pan seconds (all) | wall seconds | statuses |")
    print("|---|---|---|---|---|---|---|")
    rows = [(5, 2), (10, 2), (20, 2), (40, 2), (3, 2), (3, 4), (3, 8)]
    if "--only" in sys.argv:
        only = sys.argv[sys.argv.index("--only") + 1].split(",")
        rows = [(s, r) for s, r in rows if f"{s}x{r}" in only]
    for steps, roles in rows:
        props, wall = measure(tool, chain(steps, roles), loss)
        if props is None:
            print(f"| {steps} steps, {roles} roles | {loss} | ({wall}) | | | | failed |")
            continue
        term = next(p for p in props if p["name"] == "termination")
        most = max(p["states"] for p in props)
        pan = sum(p["milliseconds"] for p in props) / 1000
        statuses = ", ".join(f"{p['name']} {p['status']}" for p in props if p["status"] != "proved") or "all proved"
        # a termination proved from the model's structure ran no search
        term_cell = "structure" if term.get("method") == "structure" else f"{term['states']:,}"
        print(f"| {steps} steps, {roles} roles | {loss} | {term_cell} | {most:,} | {pan:.2f} | {wall:.1f} | {statuses} |")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
