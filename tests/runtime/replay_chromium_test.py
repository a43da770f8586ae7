#!/usr/bin/env python3
"""`simulate -o OUT.html` (the animated replay) in headless Chromium.

    replay_chromium_test.py SETPLAYTOOL EXAMPLES_DIR [--screenshot PNG]

For a finishing play (Fig. 10) and an aborting one, writes the replay and
the JSON trace of the same run, then loads the page in Debian's
`chromium --headless` with a test script appended to a copy of the page: it
presses the controls (step on, scrub to the end) and writes what the DOM
shows at each frame into the page, which `--dump-dom` returns. Checks that
the timeline has one frame per cycle of the run, that robots, ball and the
message log change with the frames as the trace says, and that the last
frame shows the trace's outcome and every robot's. The page itself, unmodified,
is loaded too (#play runs it to its end) and must log no console message or
script error. `--screenshot` saves a PNG of Fig. 10's page (the README
picture). Exit 77 (skipped) when Chromium is not installed.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "drawing"))
from chromium_test import chromium, problems  # noqa: E402  (the render test's log check)

# Appended to a copy of the page: steps through it with the page's own
# controls and leaves what the DOM showed in <pre id="probe">.
PROBE = """
<script>
(function () {
  function state() {
    var robots = {};
    document.querySelectorAll("g.robot").forEach(function (g) {
      robots[g.id.slice(6)] = {at: g.getAttribute("data-at"), phase: g.getAttribute("data-phase"),
                               step: g.getAttribute("data-step"),
                               lead: g.querySelector(".lead-ring").style.display !== "none"};
    });
    return {robots: robots, ball: document.getElementById("ball").getAttribute("data-at"),
            scrub: parseInt(document.getElementById("scrub").value, 10),
            history: Array.prototype.map.call(document.querySelectorAll("#history li"), function (li) { return li.textContent; }),
            cycle: Array.prototype.map.call(document.querySelectorAll("#cycle-log li"), function (li) { return li.textContent; }),
            status: document.getElementById("status").textContent,
            clock: document.getElementById("clock").textContent};
  }
  var out = {max: parseInt(document.getElementById("scrub").max, 10), frames: [state()]};
  var forward = document.getElementById("forward");
  for (var i = 0; i < out.max; ++i) { forward.click(); out.frames.push(state()); }
  forward.click();  // past the end: stays on the last frame
  out.after_end = state();
  var scrub = document.getElementById("scrub");
  scrub.value = 0;
  scrub.dispatchEvent(new Event("input"));
  out.scrubbed_to_start = state();
  document.getElementById("last").click();
  out.last = state();
  var pre = document.createElement("pre");
  pre.id = "probe";
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
})();
</script>
"""


def load(browser, url, extra, size="1280,900"):
    profile = tempfile.mkdtemp(prefix="chromium-profile-")
    try:
        args = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                "--no-first-run", "--user-data-dir=" + profile, "--enable-logging=stderr", "--v=0",
                "--window-size=" + size] + extra + [url]
        return subprocess.run(args, capture_output=True, timeout=120)
    finally:
        shutil.rmtree(profile, ignore_errors=True)


def check(tool, browser, playbook, scenario, tmp, failures, screenshot=None, autoplay=False):
    name = os.path.basename(scenario)
    page = os.path.join(tmp, name + ".html")
    r = subprocess.run([tool, "simulate", playbook, "--scenario", scenario, "--trace", "json", "-o", page],
                       capture_output=True, text=True, timeout=120)
    if r.returncode != 0 or not os.path.exists(page):
        failures.append(f"{name}: simulate -o failed, exit {r.returncode}: {r.stderr}")
        return
    trace = json.loads(r.stdout)
    with open(page, encoding="utf-8") as f:
        html = f.read()
    if re.search(r"""(src|href)\s*=\s*["'](https?:)?//""", html) or "<link" in html:
        failures.append(f"{name}: the page refers to an outside resource")
    probe_page = os.path.join(tmp, name + ".probe.html")
    with open(probe_page, "w", encoding="utf-8") as f:
        f.write(html.replace("</body>", PROBE + "</body>"))
    r = load(browser, "file://" + probe_page, ["--dump-dom"])
    failures += [f"{name}: page problem: {l}" for l in problems(r)]
    m = re.search(r'<pre id="probe">(.*?)</pre>', r.stdout.decode("utf-8", "replace"), re.S)
    if not m:
        failures.append(f"{name}: the probe did not run")
        return
    out = json.loads(m.group(1).replace("&quot;", '"').replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&"))
    frames = out["frames"]
    cycles = round((trace["end_time"] - trace["start_time"]) / (1 if trace["time_unit"] == "cycle" else 0.1)) + 1
    if len(frames) != cycles or out["max"] + 1 != cycles:
        failures.append(f"{name}: {len(frames)} frames (scrub max {out['max']}), the run has {cycles} cycles")
    if [f["scrub"] for f in frames] != list(range(len(frames))):
        failures.append(f"{name}: the step button does not move the scrubber one frame at a time")
    if len({json.dumps(f["robots"], sort_keys=True) for f in frames}) < 3:
        failures.append(f"{name}: the robots hardly change over {len(frames)} frames")
    if len({f["ball"] for f in frames}) < 2:
        failures.append(f"{name}: the ball never moves")
    # The message log: what the channel carried, in order, grows with the frames.
    said = [re.search("\u201c(.*)\u201d", line).group(1) for line in frames[-1]["history"] if "not carried" not in line]
    if said != trace["sent"]:
        failures.append(f"{name}: the log at the end shows {said}, the trace sent {trace['sent']}")
    sizes = [len(f["history"]) for f in frames]
    if sizes != sorted(sizes) or sizes[0] >= sizes[-1]:
        failures.append(f"{name}: the message log does not grow with the frames: {sizes}")
    if not any(f["cycle"] for f in frames[1:]):
        failures.append(f"{name}: no cycle shows its messages")
    # The first message: in its cycle's log, and in the history from that frame on.
    says = f"says \u201c{trace['sent'][0]}\u201d"
    at = next((i for i, f in enumerate(frames) if any(says in l for l in f["cycle"])), None)
    if at is None or not frames[at]["history"] or (at > 0 and frames[at - 1]["history"]):
        failures.append(f"{name}: the first message {trace['sent'][0]!r} is not shown in its cycle")
    # The end: the trace's outcome, and every robot's.
    for label, state in (("last", out["last"]), ("after the end", out["after_end"])):
        if f"outcome: {trace['outcome']}" not in state["status"]:
            failures.append(f"{name}: the {label} frame says {state['status']!r}, the trace {trace['outcome']}")
    if "outcome" in out["scrubbed_to_start"]["status"] or out["scrubbed_to_start"]["scrub"] != 0:
        failures.append(f"{name}: scrubbing to the start does not show the start")
    for robot in trace["robots"]:
        shown = out["last"]["robots"][str(robot["jersey"])]["phase"]
        expected = "idle" if robot["outcome"] == "absent" else robot["outcome"]
        if shown != expected:
            failures.append(f"{name}: robot #{robot['jersey']} ends {shown} on the page, {robot['outcome']} in the trace")
    # The page as written: no console message, no script error, also when it plays to the end.
    extra = ["--dump-dom"] if not screenshot else ["--screenshot=" + screenshot]
    # The README picture: the pass to the shooter is in flight.
    url = "file://" + page + ("#frame=30" if screenshot else "#play" if autoplay else "#frame=last")
    r = load(browser, url, extra + ["--virtual-time-budget=30000"], size="1280,760")
    failures += [f"{name}: page problem: {l}" for l in problems(r)]
    if not screenshot:
        dom = r.stdout.decode("utf-8", "replace")
        if f"outcome: {trace['outcome']}" not in dom:
            failures.append(f"{name}: {'playing' if autoplay else '#frame=last'} does not reach the outcome")
    print(f"{name}: {len(frames)} frames, {len(trace['sent'])} messages, {trace['outcome']}")


def main():
    tool, examples = sys.argv[1], sys.argv[2]
    screenshot = sys.argv[4] if len(sys.argv) > 4 and sys.argv[3] == "--screenshot" else None
    browser = chromium()
    if not browser:
        print("skipped: chromium is not installed (apt-get install chromium)")
        return 77
    tmp = tempfile.mkdtemp(prefix="replay-test-")
    failures = []
    scen = os.path.join(examples, "scenarios")
    check(tool, browser, os.path.join(examples, "fig10-simpleCorner.setplay"), os.path.join(scen, "fig10-simpleCorner.toml"),
          tmp, failures, autoplay=True)
    check(tool, browser, os.path.join(examples, "playon-corner-hold.setplay"), os.path.join(scen, "playon-corner-hold.toml"),
          tmp, failures)
    if screenshot:
        check(tool, browser, os.path.join(examples, "fig10-simpleCorner.setplay"),
              os.path.join(scen, "fig10-simpleCorner.toml"), tmp, failures, screenshot=screenshot)
    for f in failures:
        print("FAIL:", f)
    if not failures:
        shutil.rmtree(tmp)
    else:
        print("pages kept in", tmp)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
