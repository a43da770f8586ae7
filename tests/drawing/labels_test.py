#!/usr/bin/env python3
"""No two labels of a field drawing overlap, and none covers a player marker.

    labels_test.py SETPLAYTOOL EXAMPLES_DIR

Renders every example (zoomed, the default, and with --full-field), and in
every step's panel measures each `<text class="label">` from the SVG: its x,
baseline, font size, weight and text give its box under the font metrics the
drawings assume (the widest usual sans, DejaVu Sans: 0.62 em a character,
0.7 em in bold; 0.93 em above the baseline, 0.24 em below, its ascent and descent). Fails when two
boxes intersect or a box meets a player's or an opponent's disc. A drawing
made to overlap must be caught, so that the check can fail.
"""
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

SVG = "{http://www.w3.org/2000/svg}"


def label_box(text):
    size = float(text.get("font-size"))
    bold = text.get("font-weight") == "bold"
    x, y = float(text.get("x")), float(text.get("y"))
    width = len(text.text or "") * size * (0.7 if bold else 0.62)
    anchor = text.get("text-anchor", "start")
    if anchor == "middle":
        x -= width / 2
    elif anchor == "end":
        x -= width
    return (x, y - 0.93 * size, x + width, y + 0.24 * size)


def boxes_meet(a, b):
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def box_meets_disc(box, cx, cy, r):
    nx, ny = min(max(cx, box[0]), box[2]), min(max(cy, box[1]), box[3])
    return (nx - cx) ** 2 + (ny - cy) ** 2 < r * r


def panel_problems(panel):
    labels = [(t.text, label_box(t)) for t in panel.iter(SVG + "text") if t.get("class") == "label"]
    discs = [(c.get("class"), float(c.get("cx")), float(c.get("cy")), float(c.get("r")))
             for c in panel.iter(SVG + "circle") if c.get("class") in ("player", "opponent")]
    found = []
    for i, (ta, a) in enumerate(labels):
        for tb, b in labels[i + 1:]:
            if boxes_meet(a, b):
                found.append(f"labels `{ta}` and `{tb}` overlap")
        for cls, cx, cy, r in discs:
            if box_meets_disc(a, cx, cy, r):
                found.append(f"label `{ta}` covers a {cls} at ({cx}, {cy})")
    return len(labels), found


def problems(svg_text):
    root = ET.fromstring(svg_text)
    count, found = 0, []
    for panel in root.iter(SVG + "svg"):
        if not (panel.get("id") or "").startswith("spf-"):
            continue
        n, f = panel_problems(panel)
        count += n
        found += [panel.get("id") + ": " + p for p in f]
    return count, found


BROKEN = """<svg xmlns="http://www.w3.org/2000/svg"><svg id="spf-sp0-s0">
<circle class="player" cx="100" cy="100" r="8"/>
<text class="label" x="50" y="50" font-size="12">cornerP</text>
<text class="label" x="60" y="55" font-size="11">nearPost</text>
<text class="label" x="95" y="104" font-size="10">to 1</text>
</svg></svg>"""


def main():
    tool, examples = sys.argv[1], sys.argv[2]
    failures = []
    n, found = problems(BROKEN)
    if len(found) != 2:
        failures.append(f"the check missed overlaps in a broken drawing: {found}")
    files = sorted(f for f in os.listdir(examples) if f.endswith(".setplay"))
    labels = panels = 0
    for name in files:
        for extra in ([], ["--full-field"]):
            r = subprocess.run([tool, "render", os.path.join(examples, name), "-o", "-"] + extra, capture_output=True,
                               timeout=120)
            if r.returncode != 0:
                failures.append(f"{name} {extra}: render exits {r.returncode}: {r.stderr.decode()}")
                continue
            text = r.stdout.decode()
            panels += text.count('<svg id="spf-')
            n, found = problems(text)
            labels += n
            failures += [f"{name} {' '.join(extra)}: {p}" for p in found]
    for f in failures:
        print("FAIL:", f)
    print(f"{len(files)} examples, {panels} panels, {labels} labels measured")
    print(f"{1 if not failures else 0} passed, {1 if failures else 0} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
