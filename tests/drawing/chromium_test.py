#!/usr/bin/env python3
"""The `render` HTML page of an example in headless Chromium.

    chromium_test.py SETPLAYTOOL EXAMPLE.setplay

Renders the page, loads it with Debian's `chromium --headless`, takes a
screenshot (a PNG of sensible size) and dumps the DOM (every step's panel is
there; the playbook index has a card per setplay, each linking to a section
of the page; no two labels of a panel overlap as Chromium measures them),
and fails on any console message, script error or failed resource
load in Chromium's log. To show that the log check can fail, a page with a
broken script and a missing image must be caught. Exit 77 (skipped) when
Chromium is not installed.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

# Lines of Chromium's stderr log that mean the page had a problem. The rest
# of the log (dbus, GPU, sandbox chatter in a container) is not about the page.
PROBLEMS = re.compile(r"CONSOLE|Uncaught|Failed to load resource|net::ERR_|ERR_FILE_NOT_FOUND|Not allowed to load")


def chromium():
    for name in ("chromium", "chromium-browser"):
        if shutil.which(name):
            return shutil.which(name)
    return None


def load(browser, page, extra):
    profile = tempfile.mkdtemp(prefix="chromium-profile-")
    try:
        args = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                "--no-first-run", "--user-data-dir=" + profile, "--enable-logging=stderr", "--v=0",
                "--window-size=1200,2400"] + extra + ["file://" + page]
        return subprocess.run(args, capture_output=True, timeout=120)
    finally:
        shutil.rmtree(profile, ignore_errors=True)


def problems(result):
    return [l for l in result.stderr.decode("utf-8", "replace").splitlines() if PROBLEMS.search(l)]


MEASURE = """<pre id="measured"></pre><script>
const found = [];
let count = 0;
for (const panel of document.querySelectorAll('svg[id^="spf-sp"]')) {
  const boxes = [...panel.querySelectorAll('text.label')].map(t => [t.textContent, t.getBBox()]);
  count += boxes.length;
  for (let i = 0; i < boxes.length; i++)
    for (let j = i + 1; j < boxes.length; j++) {
      const a = boxes[i][1], b = boxes[j][1];
      if (a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height)
        found.push(panel.id + ': ' + boxes[i][0] + ' / ' + boxes[j][0]);
    }
}
document.getElementById('measured').textContent = 'labels ' + count + '\\n' + found.join('\\n');
</script>"""


def measured_overlaps(browser, page, tmp):
    with open(page, encoding="utf-8") as f:
        html = f.read()
    probe = os.path.join(tmp, "measure.html")
    with open(probe, "w", encoding="utf-8") as f:
        f.write(html.replace("</body>", MEASURE + "</body>"))
    dom = load(browser, probe, ["--dump-dom", "--virtual-time-budget=5000"]).stdout.decode("utf-8", "replace")
    m = re.search(r'<pre id="measured">labels (\d+)\n?(.*?)</pre>', dom, re.S)
    if not m:
        return ["the label measurement did not run"]
    if int(m.group(1)) == 0:
        return ["the page has no labels to measure"]
    return ["labels overlap as Chromium draws them: " + l for l in m.group(2).splitlines() if l.strip()]


def main():
    tool, example = sys.argv[1], sys.argv[2]
    browser = chromium()
    if not browser:
        print("skipped: chromium is not installed (apt-get install chromium)")
        return 77
    tmp = tempfile.mkdtemp(prefix="chromium-test-")
    page = os.path.join(tmp, "page.html")
    r = subprocess.run([tool, "render", example, "-o", page], capture_output=True, timeout=120)
    if r.returncode != 0:
        print("render failed:", r.stderr.decode())
        return 1
    failures = []

    shot = os.path.join(tmp, "shot.png")
    r = load(browser, page, ["--screenshot=" + shot])
    if r.returncode != 0:
        failures.append(f"chromium exited {r.returncode}")
    if not os.path.exists(shot):
        failures.append("no screenshot")
    else:
        with open(shot, "rb") as f:
            head = f.read(24)
        width, height = int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
        if head[:8] != b"\x89PNG\r\n\x1a\n" or (width, height) != (1200, 2400) or os.path.getsize(shot) < 20000:
            failures.append(f"screenshot is not a full page PNG ({width}x{height}, {os.path.getsize(shot)} bytes)")
    failures += ["page problem: " + l for l in problems(r)]

    r = load(browser, page, ["--dump-dom"])
    dom = r.stdout.decode("utf-8", "replace")
    with open(example, encoding="utf-8") as f:
        steps = len(re.findall(r"\(\s*step\s+:id", re.sub(r";[^\n]*", "", f.read())))
    panels = len(re.findall(r'<svg id="spf-sp\d+-s\d+"', dom))
    if panels != steps:
        failures.append(f"the DOM has {panels} step panels, the example {steps} steps")
    # The index: a card per setplay, each linking to a section the page has.
    with open(example, encoding="utf-8") as f:
        setplays = len(re.findall(r"\(\s*setplay\s+:name", re.sub(r";[^\n]*", "", f.read())))
    links = re.findall(r'<a class="card" href="#([^"]+)"', dom)
    ids = set(re.findall(r'<section class="setplay" id="([^"]+)"', dom))
    if len(links) != setplays:
        failures.append(f"the index has {len(links)} cards, the example {setplays} setplays")
    for target in links:
        if target not in ids:
            failures.append(f"the index links to #{target}, which no section has")
    if len(set(links)) != len(links):
        failures.append("two cards of the index link to the same section")
    if shutil.which("dot") and 'class="graph"' not in dom:
        failures.append("the state diagram is missing although dot is installed")
    failures += ["page problem: " + l for l in problems(r)]

    # Labels measured by the browser itself: in a copy of the page, a script
    # takes every label's bounding box (getBBox, in the panel's coordinates)
    # and writes the overlaps it finds into the DOM.
    failures += measured_overlaps(browser, page, tmp)

    # The check must be able to fail: a page with a script error and a missing image.
    broken = os.path.join(tmp, "broken.html")
    with open(broken, "w") as f:
        f.write('<!DOCTYPE html><html><body><img src="missing.png"><script>undefined_function();</script></body></html>')
    if not problems(load(browser, broken, ["--dump-dom"])):
        failures.append("the log check did not catch a broken page")
    overlapping = os.path.join(tmp, "overlapping.html")
    with open(overlapping, "w") as f:
        f.write('<!DOCTYPE html><html><body><svg id="spf-sp0-s0" width="300" height="200">'
                '<text class="label" x="50" y="50" font-size="12">cornerP</text>'
                '<text class="label" x="60" y="55" font-size="11">nearPost</text></svg></body></html>')
    if len(measured_overlaps(browser, overlapping, tmp)) != 1:
        failures.append("the label measurement did not catch two overlapping labels")

    for f in failures:
        print("FAIL:", f)
    print(f"{steps} steps, screenshot {shot if not failures else '(kept in ' + tmp + ')'}, {len(failures)} failures")
    if not failures:
        shutil.rmtree(tmp)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
