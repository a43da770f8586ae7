#!/usr/bin/env python3
"""verify_test.py models|faults|cli TOOL [...]: the Promela model and SPIN.

models TOOL MODELS COUNT: `spin -a` accepts the model of every example's
    setplays and of COUNT generated playbooks; the Fig. 10 model matches
    tests/verify/fig10-simpleCorner.pml (--update rewrites it) and is the
    same on a second run.
faults TOOL: each playbook here is verified under its loss and gives the
    outcome per property written below (with the reason); the trail of every
    violation (--trail-dir) replays in the engine (`simulate --replay`) with
    the same failure.
abstractions TOOL: the interval clock and the saturating clock are sound:
    on every playbook of FAULTS (Fig. 10 with a perfect channel included;
    its search under drop is left to verify/faults) they never prove a
    property the exact model violates, never report as violated one it
    proves (a violation they find is replayed in the engine, else "not
    confirmed"), and every violation they report replays. They search every
    property (--structure off), so where the exact run proves termination
    or bounded_leaving from the model's structure, their search must prove
    it too (the two arguments cross-check), and every search must finish.
cli TOOL: usage errors, the report formats, and a verify killed by a signal
    leaves no temporary directory.
Exits 77 (skipped) when spin or cc is missing.
"""
import json
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
EXAMPLES = ROOT / "examples"
PROPERTIES = ["termination", "bounded_leaving", "no_split", "directive_safety", "liveness"]

# playbook: (loss, {property: status}); every property not listed is proved.
FAULTS = {
    # the receiver never hears `0 1`: both wait for ever in step 0, which has
    # no abortTime, with no progress (bounded_leaving; termination is the other
    # way not to end, a run with progress for ever, and it holds). No step has
    # an abortTime, so nobody aborts and the team cannot split.
    "handover_unheard.setplay": ("drop", {"bounded_leaving": "violated"}),
    # a perfect channel: the cycle alone keeps the play running.
    "cycle_no_abort_time.setplay": ("none", {"termination": "violated"}),
    # the finish is lost on its way to the support robot, which aborts.
    "finish_only_lead.setplay": ("drop", {"no_split": "violated"}),
    # the receiver keeps intercepting after the passer aborted (or moved on).
    # The no_split warning is the channel's, not the playbook's: under drop it
    # cannot be avoided here (docs/verification.md, "An example that violates each").
    "abortcond_non_lead.setplay": ("drop", {"directive_safety": "violated", "no_split": "violated"}),
    # the paper's Fig. 10 (examples/): sound with a perfect channel; under
    # loss a lost end message splits the team, and a robot that misses the
    # stepChange keeps its directive beyond the repetition window.
    "fig10-simpleCorner.setplay": ("none", {}),
}
FIG10_DROP = {"no_split": "violated", "directive_safety": "violated"}


def need_spin():
    if shutil.which("spin") is None or shutil.which("cc") is None:
        print("spin or cc is missing: skipped")
        sys.exit(77)


def run(args, **kw):
    return subprocess.run([str(a) for a in args], capture_output=True, text=True, **kw)


def setplay_names(tool, path):
    r = run([tool, "convert", "--to", "promela", path])
    if r.returncode == 0:
        return [None]
    m = re.search(r"--setplay NAME:(.*)", r.stderr)
    if not m:
        raise SystemExit(f"{path}: convert --to promela failed:\n{r.stderr}")
    return re.findall(r"`([^`]+)`", m.group(1))


def spin_accepts(model_path, work):
    for loss in ("0", "1", "2", "3"):
        r = run(["spin", f"-DLOSS={loss}", "-a", model_path.resolve()], cwd=work)
        if r.returncode != 0 or not (pathlib.Path(work) / "pan.c").exists():
            return f"LOSS={loss}: {r.stdout}{r.stderr}"
        (pathlib.Path(work) / "pan.c").unlink()
    return None


def models(tool, generator, count, update):
    failures = []
    golden = HERE / "fig10-simpleCorner.pml"
    text = run([tool, "convert", "--to", "promela", EXAMPLES / "fig10-simpleCorner.setplay"]).stdout
    if update:
        golden.write_text(text)
    elif text != golden.read_text():
        failures.append("fig10: the model differs from tests/verify/fig10-simpleCorner.pml (--update)")
    if run([tool, "convert", "--to", "promela", EXAMPLES / "fig10-simpleCorner.setplay"]).stdout != text:
        failures.append("fig10: two runs give different models")
    with tempfile.TemporaryDirectory() as work:
        work = pathlib.Path(work)
        checked = 0
        for example in sorted(EXAMPLES.glob("*.setplay")):
            for name in setplay_names(tool, example):
                out = work / "example.pml"
                args = [tool, "convert", "--to", "promela", example, "-o", out]
                if name:
                    args[4:4] = ["--setplay", name]
                r = run(args)
                if r.returncode != 0:
                    failures.append(f"{example.name} {name}: {r.stderr}")
                    continue
                if error := spin_accepts(out, work):
                    failures.append(f"{example.name} {name}: spin -a refuses the model: {error}")
                checked += 1
        gen = work / "gen"
        gen.mkdir()
        r = run([generator, gen, 1, count])
        if r.returncode != 0:
            failures.append(f"generator: {r.stderr}")
        for model in sorted(gen.glob("*.pml")):
            r = run(["spin", "-a", model.resolve()], cwd=work)
            if r.returncode != 0 or not (work / "pan.c").exists():
                failures.append(f"{model.name}: spin -a refuses it:\n{r.stdout}{r.stderr}")
            checked += 1
    print(f"spin -a accepted {checked} models")
    return failures


def verify(tool, path, loss, trails):
    # The verdicts are what is checked, not the speed: the largest search
    # here (Fig. 10's liveness under drop) is below a second, so the default
    # limit of 60 s per pan run holds even on a loaded machine.
    r = run([tool, "verify", "--loss", loss, "--format", "json", "--trail-dir", trails, path])
    if r.returncode not in (0, 1):
        raise SystemExit(f"{path}: verify exited {r.returncode}:\n{r.stderr}{r.stdout}")
    report = json.loads(r.stdout)
    (setplay,) = report["setplays"]
    return {p["name"]: p for p in setplay["properties"]}, r.returncode


def faults(tool):
    failures = []
    with tempfile.TemporaryDirectory() as work:
        for path, loss, expected in fault_cases():
            failures += fault(tool, path, loss, expected, pathlib.Path(work) / path.stem)
        failures += replay_refuses_other_versions(tool, pathlib.Path(work))
    return failures


def fault(tool, path, loss, expected, trails):
    failures = []
    got, code = verify(tool, path, loss, trails)
    for prop in PROPERTIES:
        want = expected.get(prop, "proved")
        if got[prop]["status"] != want:
            failures.append(f"{path.name} --loss {loss}: {prop} is {got[prop]['status']}, expected {want}")
        if want == "violated" and not got[prop]["trail"]:
            failures.append(f"{path.name}: {prop} is violated without a trail")
    # no_split alone is a warning: the exit code says whether anything else failed
    errors = [p for p in expected if p != "no_split"]
    if code != (1 if errors else 0):
        failures.append(f"{path.name}: exit code {code}")
    severity = got["no_split"]["severity"]
    if expected.get("no_split") and severity != "warning":
        failures.append(f"{path.name}: no_split is reported as {severity}, not a warning")
    # termination and bounded_leaving are proved from the structure where it
    # decides them (docs/verification.md), searched where it does not
    for prop, method in STRUCTURE.get(path.name, {}).items():
        if got[prop].get("method") != method:
            failures.append(f"{path.name} --loss {loss}: {prop} by {got[prop].get('method')}, expected {method}")
    failures += replay(tool, path, got)
    return failures


# How each playbook's termination and bounded_leaving are decided: a cycle of
# steps or a step without abortTime (that can be waited in) needs the search.
STRUCTURE = {
    "handover_unheard.setplay": {"termination": "structure", "bounded_leaving": "search"},
    "cycle_no_abort_time.setplay": {"termination": "search", "bounded_leaving": "search"},
    "finish_only_lead.setplay": {"termination": "structure", "bounded_leaving": "structure"},
    "fig10-simpleCorner.setplay": {"termination": "structure", "bounded_leaving": "structure"},
}


def fault_cases():
    cases = [(HERE / name if (HERE / name).exists() else EXAMPLES / name, loss, expected)
             for name, (loss, expected) in FAULTS.items()]
    cases.append((EXAMPLES / "fig10-simpleCorner.setplay", "drop", FIG10_DROP))
    return cases


def replay(tool, path, properties):
    """Every violation's trail replays in the engine with the same failure."""
    failures = []
    for prop in properties.values():
        if prop["status"] != "violated":
            continue
        trail = prop.get("trail_file")
        if not trail or not pathlib.Path(trail).exists():
            failures.append(f"{path.name}: {prop['name']} has no trail file")
            continue
        doc = json.loads(pathlib.Path(trail).read_text())
        if doc["format"] != "setplaytool-trail" or doc["version"] != 1 or doc["property"] != prop["name"]:
            failures.append(f"{path.name}: {prop['name']}: a trail file of another kind")
        r = run([tool, "simulate", path, "--replay", trail])
        print(f"{path.name} {prop['name']}: replayed, exit {r.returncode}")
        if r.returncode != 0 or "the engine agrees" not in r.stdout:
            failures.append(f"{path.name}: {prop['name']}: the engine does not agree (exit {r.returncode}):\n"
                            f"{r.stdout[-3000:]}{r.stderr}")
    return failures


def replay_refuses_other_versions(tool, work):
    bad = work / "bad.json"
    bad.write_text('{"format": "setplaytool-trail", "version": 99}')
    r = run([tool, "simulate", EXAMPLES / "fig10-simpleCorner.setplay", "--replay", bad])
    if r.returncode != 2 or "version 99" not in r.stderr:
        return [f"replay of a trail of another version: exit {r.returncode}, {r.stderr!r}"]
    return []


# The abstractions at their coarsest useful settings, so they differ from the exact model.
ABSTRACTIONS = [["--interval", "3", "--interval-above", "2"], ["--saturate", "1"]]


def abstractions(tool):
    failures = []
    with tempfile.TemporaryDirectory() as work:
        for path, loss, expected in fault_cases()[:len(FAULTS)]:
            for clock in ABSTRACTIONS:
                trails = pathlib.Path(work) / f"{path.stem}{clock[0]}"
                r = run([tool, "verify", "--loss", loss, *clock, "--structure", "off", "--format", "json",
                         "--trail-dir", trails, path])
                if r.returncode not in (0, 1):
                    failures.append(f"{path.name} {' '.join(clock)}: verify exited {r.returncode}:\n{r.stderr}")
                    continue
                (setplay,) = json.loads(r.stdout)["setplays"]
                if setplay["interval"] == 1 and clock[0] == "--interval":
                    failures.append(f"{path.name}: --interval 3 gave the exact clock")
                if clock[0] == "--saturate" and (setplay["saturate"], setplay["interval"]) != (1, 1):
                    failures.append(f"{path.name}: --saturate 1 reported as saturate {setplay['saturate']}, "
                                    f"interval {setplay['interval']}")
                got = {p["name"]: p for p in setplay["properties"]}
                for prop in PROPERTIES:
                    exact = expected.get(prop, "proved")
                    status = got[prop]["status"]
                    # a proof is expected where the abstraction exists for it (the
                    # properties that need the whole state space); elsewhere a run of
                    # the abstraction only may stop it ("not confirmed"), never a
                    # search that does not finish: these models are small
                    if exact == "violated":
                        allowed = {"violated", "not_confirmed"}
                    elif prop in ("termination", "bounded_leaving"):
                        allowed = {"proved"}
                    else:
                        allowed = {"proved", "not_confirmed"}
                    print(f"{path.name} {' '.join(clock)}: {prop} {status} (exact: {exact})")
                    if status not in allowed:
                        failures.append(f"{path.name} {' '.join(clock)}: {prop} is {status}, but the exact model says {exact}")
                failures += replay(tool, path, got)
    return failures


def no_false_proved(tool):
    """cornerNearPost with a perfect channel splits only when the engine is
    called every cycle: the second copy of `1 2` delays the old lead's `-1 -1`
    by one cycle. A model with a coarser tick misses that run, so it must not
    say "proved" (it once did, at --tick 3); the exact model finds the split
    and the engine replays it."""
    failures = []
    corner = EXAMPLES / "corner-near-post.setplay"
    with tempfile.TemporaryDirectory() as trails:
        for tick, want in (("3", "holds_at_tick"), ("1", "violated")):
            r = run([tool, "verify", "--loss", "none", "--tick", tick, "--format", "json", "--trail-dir", trails, corner])
            # a coarse "holds" is not a proof, so it cannot pass (exit 1)
            if r.returncode not in ((1,) if tick != "1" else (0, 1)):
                failures.append(f"cornerNearPost --tick {tick}: exit {r.returncode}\n{r.stderr}")
                continue
            (setplay,) = json.loads(r.stdout)["setplays"]
            got = {p["name"]: p for p in setplay["properties"]}
            if got["no_split"]["status"] != want:
                failures.append(f"cornerNearPost --tick {tick}: no_split is {got['no_split']['status']}, expected {want}")
            proved = [p["name"] for p in setplay["properties"] if p["status"] == "proved"]
            if tick != "1" and proved:
                failures.append(f"cornerNearPost --tick {tick}: {proved} reported proved by a coarse model")
            if tick == "1":
                failures += replay(tool, corner, {"no_split": got["no_split"]})
    return failures


# Two steps, three roles: r2 leads no step and no directive names it.
LISTENER_PLAY = """(setplay :name withListener :players (list (playerRole :roleName r0) (playerRole :roleName r1)
  (playerRole :roleName r2))
 :steps (seq
  (step :id 0 :waitTime 5 :abortTime 30 :participants (list (at r0 (pt :x 0 :y 0)) (at r1 (pt :x 5 :y 0)))
   :leadPlayer r0 :transitions (nextStep :id 1 :condition (canPassPl :from r0 :to r1)
    :directives (do :players r1 :actions (intercept))))
  (step :id 1 :abortTime 30 :participants (list (at r1 (pt :x 5 :y 0)))
   :leadPlayer r1 :transitions (finish :condition (canShoot :players r1)))))
"""


def listeners_left_out(tool):
    """directive_safety is searched without the robot that only listens, and
    the whole model's search (--structure off) gives the same verdict."""
    failures = []
    with tempfile.TemporaryDirectory() as work:
        path = pathlib.Path(work) / "listener.setplay"
        path.write_text(LISTENER_PLAY)
        got = {}
        for structure in ("on", "off"):
            r = run([tool, "verify", "--loss", "drop", "--structure", structure, "--format", "json", path])
            if r.returncode not in (0, 1):
                return [f"listener playbook --structure {structure}: exit {r.returncode}\n{r.stderr}"]
            (setplay,) = json.loads(r.stdout)["setplays"]
            got[structure] = {p["name"]: p for p in setplay["properties"]}["directive_safety"]
        if "without the 1 robot" not in got["on"].get("reason", ""):
            failures.append(f"listener playbook: directive_safety not searched without the listener: {got['on']}")
        if got["on"]["status"] != "proved" or got["off"]["status"] != "proved":
            failures.append(f"listener playbook: directive_safety {got['on']['status']} without the listener, "
                            f"{got['off']['status']} with it; both must be proved")
        if not got["on"]["states"] < got["off"]["states"]:
            failures.append(f"listener playbook: {got['on']['states']} states without the listener, "
                            f"{got['off']['states']} with it")
    return failures


def perfect_channel_first(tool):
    """cornerNearPost under drop gets the interval clock, whose no_split
    violations are often runs of the abstraction only; the split it has with a
    perfect channel is a run under drop too, and is reported from the exact
    model, with a trail that replays. With --structure off only the interval
    model's own search counts."""
    failures = []
    corner = EXAMPLES / "corner-near-post.setplay"
    with tempfile.TemporaryDirectory() as trails:
        r = run([tool, "verify", "--loss", "drop", "--format", "json", "--trail-dir", trails, corner])
        (setplay,) = json.loads(r.stdout)["setplays"]
        got = {p["name"]: p for p in setplay["properties"]}
        split = got["no_split"]
        if setplay["interval"] == 1:
            failures.append("cornerNearPost --loss drop: not the interval clock, the test cannot tell")
        if split["status"] != "violated" or "perfect channel" not in split.get("reason", ""):
            failures.append(f"cornerNearPost --loss drop: no_split {split['status']}, {split.get('reason')!r}")
        elif json.loads(pathlib.Path(split["trail_file"]).read_text())["loss"] != "none":
            failures.append("cornerNearPost --loss drop: the perfect channel's trail does not say loss none")
        else:
            failures += replay(tool, corner, {"no_split": split})
    return failures


def killed_leaves_nothing(tool):
    """SIGTERM while pan.c compiles: the temporary directory goes with verify."""
    import os
    import signal
    import time
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, TMPDIR=tmp)
        p = subprocess.Popen([str(tool), "verify", EXAMPLES / "fig10-simpleCorner.setplay"], env=env,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.time() + 60
        while time.time() < deadline and not any(pathlib.Path(tmp).glob("setplaytool-verify-*/sp0/world/pan.c")):
            time.sleep(0.05)
        seen = any(pathlib.Path(tmp).glob("setplaytool-verify-*"))
        p.send_signal(signal.SIGTERM)
        p.wait(timeout=60)
        time.sleep(0.2)
        left = list(pathlib.Path(tmp).iterdir())
        if not seen:
            return ["killed verify: the temporary directory never appeared (the test cannot tell)"]
        if p.returncode != -signal.SIGTERM:
            return [f"killed verify: exit {p.returncode}, not killed by SIGTERM"]
        return [f"killed verify left {[str(x) for x in left]}"] if left else []


def cli(tool):
    failures = []
    fig10 = EXAMPLES / "fig10-simpleCorner.setplay"
    for args, message in [(["--loss", "lots"], "--loss must be"), (["--format", "xml"], "--format must be"),
                          (["--tick", "0"], "--tick must be"), (["--setplay", "nope"], "no setplay named"),
                          (["--interval-above", "-1"], "must not be negative"),
                          (["--saturate", "-2"], "must not be negative"),
                          (["--structure", "maybe"], "--structure must be on or off")]:
        r = run([tool, "verify", *args, fig10])
        if r.returncode not in (1, 2) or message not in r.stderr:
            failures.append(f"verify {' '.join(args)}: exit {r.returncode}, stderr {r.stderr!r}")
    r = run([tool, "verify", "--loss", "none", fig10])
    if r.returncode != 0 or "termination" not in r.stdout or "proved" not in r.stdout:
        failures.append(f"verify text: exit {r.returncode}\n{r.stdout}{r.stderr}")
    r = run([tool, "verify", "--loss", "drop", "--format", "sarif", fig10])
    sarif = json.loads(r.stdout)
    levels = sorted(res["level"] for res in sarif["runs"][0]["results"])
    if levels != ["error", "warning"]:
        failures.append(f"verify sarif: levels {levels}")
    r = run([tool, "verify", "--loss", "none", HERE / "missing.setplay"])
    if r.returncode != 2:
        failures.append(f"verify of a missing file: exit {r.returncode}")
    # Without spin on the PATH, verify says so and exits 2.
    r = run([tool, "verify", fig10], env={"PATH": "/nonexistent"})
    if r.returncode != 2 or "spin" not in r.stderr:
        failures.append(f"verify without spin: exit {r.returncode}, {r.stderr!r}")
    failures += listeners_left_out(tool)
    failures += perfect_channel_first(tool)
    failures += killed_leaves_nothing(tool)
    failures += no_false_proved(tool)
    return failures


def main():
    mode, tool = sys.argv[1], pathlib.Path(sys.argv[2])
    need_spin()
    if mode == "models":
        failures = models(tool, sys.argv[3], int(sys.argv[4]), "--update" in sys.argv)
    elif mode == "faults":
        failures = faults(tool)
    elif mode == "abstractions":
        failures = abstractions(tool)
    else:
        failures = cli(tool)
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
