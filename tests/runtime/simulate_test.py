#!/usr/bin/env python3
"""`setplaytool simulate` end to end: every shipped scenario meets its
expectations (exit 0), and bad input gets a clear error and exit 1."""
import json
import pathlib
import subprocess
import sys

tool, examples = sys.argv[1], pathlib.Path(sys.argv[2])
here = pathlib.Path(__file__).parent
failures = []


def run(*args):
    return subprocess.run([tool, "simulate", *map(str, args)], capture_output=True, text=True, timeout=120)


def playbook_of(scenario):
    stem = scenario.stem
    for candidate in (stem, stem.rsplit("-", 1)[0]):
        path = examples / f"{candidate}.setplay"
        if path.exists():
            return path
    raise SystemExit(f"no playbook for {scenario}")


scenarios = sorted((examples / "scenarios").glob("*.toml"))
playbooks = {p.stem for p in examples.glob("*.setplay")}
covered = {playbook_of(s).stem for s in scenarios}
if covered != playbooks:
    failures.append(f"examples without a scenario: {sorted(playbooks - covered)}")
for scenario in scenarios:
    r = run(playbook_of(scenario), "--scenario", scenario, "--trace", "json")
    if r.returncode != 0:
        failures.append(f"{scenario.name}: exit {r.returncode}: {r.stderr.strip()}")
        continue
    trace = json.loads(r.stdout)
    if trace["failed_expectations"] or trace["outcome"] in ("timeout", "not_started"):
        failures.append(f"{scenario.name}: {trace['outcome']} {trace['failed_expectations']}")

fig10 = examples / "fig10-simpleCorner.setplay"
cases = [
    ((fig10, "--setplay", "nope"), 1, "setplaytool simulate: error: no setplay named `nope`; there are: `simpleCorner`\n"),
    ((fig10, "--scenario", here / "bad/jersey-twice.toml"), 1,
     f"{here / 'bad/jersey-twice.toml'}:6:14: error: jersey 10 is named twice in `team`\n"),
    ((fig10, "--scenario", here / "bad/off-field.toml"), 1,
     f"{here / 'bad/off-field.toml'}:6:23: error: robot #11 at (80, 4) is off the 2d field (105 x 68 m, 5 m beyond the lines)\n"),
    ((fig10, "--scenario", here / "bad/unknown-key.toml"), 1,
     f"{here / 'bad/unknown-key.toml'}:3:9: error: unknown key `teams` in the scenario (expected one of: setplay, league, "
     "play_mode, goalie, max_time, ball, team, opponents, parameters, expect, start_time, score)\n"),
    ((fig10, "--loss", "2"), 2, "setplaytool simulate: error: --loss must be between 0 and 1\n"),
]
for args, code, stderr in cases:
    r = run(*args)
    if r.returncode != code or r.stderr != stderr:
        failures.append(f"{args}: exit {r.returncode}, stderr {r.stderr!r}; expected {code}, {stderr!r}")
# A TOML syntax error: located, exit 1.
r = run(fig10, "--scenario", here / "bad/syntax.toml")
if r.returncode != 1 or not r.stderr.startswith(f"{here / 'bad/syntax.toml'}:") or ": error: " not in r.stderr:
    failures.append(f"syntax error: exit {r.returncode}, {r.stderr!r}")
# A setplay with lint errors: lint's diagnostics are shown, exit 1.
r = run(here / "bad/lint-errors.setplay")
if r.returncode != 1 or "lint-errors.setplay:3:" not in r.stderr or "[SP" not in r.stderr:
    failures.append(f"lint errors: exit {r.returncode}, {r.stderr!r}")
# --runs prints the robustness table.
r = run(fig10, "--scenario", examples / "scenarios/fig10-simpleCorner.toml", "--runs", "20", "--loss", "0.2")
if r.returncode != 0 or "finished  aborted  split" not in r.stdout:
    failures.append(f"--runs: exit {r.returncode}, {r.stdout!r}")
# The text trace ends with the outcome and a per-robot summary.
r = run(fig10, "--scenario", examples / "scenarios/fig10-simpleCorner.toml")
if r.returncode != 0 or "outcome: finished at cycle" not in r.stdout or "robot  recruited  outcome" not in r.stdout:
    failures.append(f"text trace: exit {r.returncode}")

# -o OUT.html: the replay of one run; bad uses are usage errors (exit 2) that leave files alone.
import tempfile
fig10_scenario = examples / "scenarios/fig10-simpleCorner.toml"
with tempfile.TemporaryDirectory() as tmp:
    tmp = pathlib.Path(tmp)
    page = tmp / "replay.html"
    r = run(fig10, "--scenario", fig10_scenario, "-o", page)
    html = page.read_text(encoding="utf-8") if page.exists() else ""
    if r.returncode != 0 or "outcome: finished" not in r.stdout or 'id="replay-data"' not in html:
        failures.append(f"-o: exit {r.returncode}, {r.stderr!r}, page of {len(html)} characters")
    kept = tmp / "kept.html"
    kept.write_text("keep me")
    missing_dir = tmp / "no-such-dir" / "replay.html"
    usage_cases = [
        ((fig10, "--scenario", fig10_scenario, "--runs", "5", "-o", kept),
         "setplaytool simulate: error: -o replays one run: it cannot be used with --runs\n"),
        ((fig10, "-o", "-"), "setplaytool simulate: error: -o needs a file name: the trace goes to standard output\n"),
        ((fig10, "--scenario", fig10_scenario, "-o", fig10_scenario),
         f"setplaytool simulate: error: -o `{fig10_scenario}` is the scenario file\n"),
        ((fig10, "--replay", kept, "-o", kept),
         "setplaytool simulate: error: --replay takes its world from the trail: it cannot be used with -o, --runs "
         "or --scenario\n"),
        ((fig10, "--replay", kept, "--scenario", fig10_scenario),
         "setplaytool simulate: error: --replay takes its world from the trail: it cannot be used with -o, --runs "
         "or --scenario\n"),
    ]
    for args, stderr in usage_cases:
        r = run(*args)
        if r.returncode != 2 or r.stderr != stderr or r.stdout:
            failures.append(f"{args}: exit {r.returncode}, stderr {r.stderr!r}; expected 2, {stderr!r}")
    r = run(fig10, "-o", fig10)
    if r.returncode != 2 or "error:" not in r.stderr or "input" not in r.stderr:
        failures.append(f"-o over the playbook: exit {r.returncode}, {r.stderr!r}")
    r = run(fig10, "--scenario", fig10_scenario, "-o", missing_dir)
    if r.returncode != 2 or not r.stderr.startswith(f"setplaytool simulate: error: cannot write `{missing_dir}`"):
        failures.append(f"-o into a missing folder: exit {r.returncode}, {r.stderr!r}")
    # A bad scenario writes no page.
    r = run(fig10, "--scenario", here / "bad/off-field.toml", "-o", kept)
    if r.returncode != 1 or kept.read_text() != "keep me":
        failures.append(f"-o with a bad scenario: exit {r.returncode}, the file {'kept' if kept.read_text() == 'keep me' else 'changed'}")
    if fig10.read_text().find("simpleCorner") < 0:
        failures.append("the playbook was overwritten")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
