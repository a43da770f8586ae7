#!/usr/bin/env python3
"""docs/language.md documents the whole language the reader knows: every form
head of the reader's catalogue (the language table,
ir/include/setplay/syntax/forms.def, plus the attention objects), every keyword
of its key tables (the same rows), every
play mode (ir/src/play_mode.cpp) and every named region
(geometry/src/regions.cpp). And the other way round: every `(head` written in
a code span or block of the page is a form the reader knows. Every example
block of the page lints without errors: a whole setplay as it is, a fragment
(a step, or a `:key value` of a setplay, step or directive) placed in a
minimal setplay, where only the errors the placement causes (roles it does
not declare, a step 0 or a target step it lacks) are allowed.

usage: language_catalogue_test.py ROOT SETPLAYTOOL"""
import os
import re
import subprocess
import sys

# Written in the page but not heads of a catalogue: lists, the attention
# objects, and the placeholder of the grammar in section 2.
NOT_IN_CATALOGUE = {"list", "ball", "oppGoal", "ownGoal", "head"}


def read(root, path):
    with open(os.path.join(root, path), encoding="utf-8") as f:
        return f.read()


def strings_of_array(source, name):
    """The string literals of `name = ... { ... };` in a C++ source."""
    m = re.search(re.escape(name) + r"\b[^{]*\{(.*?)\}\)?;", source, re.S)
    if not m:
        raise SystemExit(f"cannot find {name}: the test needs updating with the source")
    return re.findall(r'"([^"]*)"', m.group(1))


# Where a fragment goes, by how it starts; `1` is a fixed player, so that the
# frame needs no roles.
STEP = "(step :id 0 :participants 1 :leadPlayer 1 :transitions (list) {})"
FRAMES = {
    "(setplay": "{}",
    "(step": "(setplay :name doc :players 1 :steps (seq {}))",
    ":comment": "(setplay :name doc {} :players 1 :steps (seq " + STEP.format("") + "))",
    ":players": "(setplay :name doc {} :steps (seq " + STEP.format("") + "))",
    ":condition": "(setplay :name doc :players 1 :steps (seq " + STEP + "))",
    ":participants": "(setplay :name doc :players 1 :steps (seq (step :id 0 {} :leadPlayer 1 :transitions (list))))",
    ":actions": "(setplay :name doc :players 1 :steps (seq (step :id 0 :participants 1 :leadPlayer 1"
                " :transitions (finish :directives (do :players 1 {})))))",
}
# Errors a fragment's frame may cause: undeclared roles, no step 0, a missing target step.
FRAME_ERRORS = {"SP1004", "SP1002", "SP1003"}


def lint_examples(page, tool):
    """The problems of the page's ```setplay blocks, and how many there are."""
    problems = []
    examples = re.findall(r"```setplay\n(.*?)```", page, re.S)
    for example in examples:
        text = example.strip()
        opener = next((o for o in FRAMES if text.startswith(o)), None)
        if opener is None:
            problems.append(f"an example starts in a way the test cannot place:\n{text}")
            continue
        source = FRAMES[opener].format(text)
        lint = subprocess.run([tool, "lint", "-"], input=source, capture_output=True, text=True)
        errors = set(re.findall(r": error: .*\[(SP\d{4})\]$", lint.stderr, re.M))
        allowed = set() if opener == "(setplay" else FRAME_ERRORS
        if lint.returncode not in (0, 1) or errors - allowed:
            problems.append(f"an example does not lint:\n{text}\n{lint.stderr}")
    return problems, len(examples)


def catalogue(root):
    # The language table: a row's third field is its s-expression head ("" for
    # XML-only rows); KEY(...) are its keywords, XML_KEY(...) XML's alone.
    table = read(root, "ir/include/setplay/syntax/forms.def")
    heads = {h for h in re.findall(r'^SETPLAY_FORM\(\w+, \w+, "([^"]*)"', table, re.M) if h}
    geometry = read(root, "frontend/sexpr/read_geometry.cpp")
    heads |= set(re.findall(r'head == "(\w+)"', geometry))  # attention objects
    keys = set(re.findall(r'(?<![A-Z_])KEY\("(\w+)"', table))
    modes = strings_of_array(read(root, "ir/src/play_mode.cpp"), "kNames")
    regions = strings_of_array(read(root, "geometry/src/regions.cpp"), "kNames")
    return heads, keys, modes, regions


def main():
    root = sys.argv[1]
    heads, keys, modes, regions = catalogue(root)
    if len(heads) < 40 or len(keys) < 30 or len(modes) != 32 or len(regions) != 37:
        raise SystemExit(f"catalogue looks wrong: {len(heads)} heads, {len(keys)} keys, "
                         f"{len(modes)} modes, {len(regions)} regions")
    page = read(root, "docs/language.md")
    words = set(re.findall(r"[A-Za-z_][A-Za-z0-9_-]*", page))
    missing = [f"form `({h}`" for h in sorted(heads) if f"({h}" not in page]
    missing += [f"keyword `:{k}`" for k in sorted(keys) if f":{k}" not in page]
    missing += [f"play mode `{m}`" for m in modes if m not in words]
    missing += [f"named region `{r}`" for r in regions if r not in words]
    # `sl_1 … sl_9` spells the slices as a range; every one of them is meant.
    missing = [m for m in missing if not re.fullmatch(r"named region `s[lr]_[2-8]`", m)]

    fenced = re.compile(r"```[^\n]*\n(.*?)```", re.S)
    code = "\n".join(fenced.findall(page) + re.findall(r"`([^`]+)`", fenced.sub("", page)))
    code = re.sub(r":comment \(.*", "", code)  # free text is not forms
    unknown = sorted({h for h in re.findall(r"\((\w+|\+)", code)
                      if h not in heads and h not in NOT_IN_CATALOGUE and not h[0].isupper()})
    failed, example_count = lint_examples(page, sys.argv[2])
    for f in failed:
        print(f"docs/language.md: {f}")
    for m in missing:
        print(f"docs/language.md does not mention {m}")
    for h in unknown:
        print(f"docs/language.md writes `({h}`, which the reader does not know")
    print(f"{len(heads)} forms, {len(keys)} keywords, {len(modes)} play modes, {len(regions)} named regions, "
          f"{example_count} examples checked")
    return 1 if missing or unknown or failed or example_count == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
