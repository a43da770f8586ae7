#!/usr/bin/env python3
"""Hostile inputs and "nothing lost" (issue 7, parts 3 and 4), through the CLI.

    hostile_test.py --tool PATH [--sanitized] [--build-type T] CASE...   run cases
    hostile_test.py --list                                 print every case name

Each case generates its input in a fresh temporary directory (nothing large is
committed), runs `setplaytool` under a wall-clock timeout and, unless the build
is sanitized (ASan reserves terabytes of address space), an address-space limit,
and checks the exit code, the diagnostic code, the `file:line:col` location and
that the process neither died of a signal nor printed a sanitizer report. The
measured wall time and peak RSS of every run are printed, for docs/hardening.md.

Exit status: 0 passed, 1 failed, 77 skipped (a case that needs mount(2) or
another privilege this machine does not grant).
"""
import argparse
import os
import re
import resource
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import threading
import time

TIMEOUT = 120                # seconds per run: generous for Debug+ASan on a loaded 2-core machine
MEMORY_LIMIT = 2 << 30       # RLIMIT_AS in non-sanitized builds
SKIP = 77

TOOL = None
SANITIZED = False
FULL = False  # the full sizes; see main()
SHIM = None   # the LD_PRELOAD fault-injection library, when given


class Skip(Exception):
    pass


class Failure(Exception):
    pass


def check(ok, what):
    if not ok:
        raise Failure(what)


# --- running the tool ---------------------------------------------------------

class Result:
    def __init__(self, code, sig, stdout, stderr, seconds, rss_kib):
        self.code, self.signal, self.stdout, self.stderr = code, sig, stdout, stderr
        self.seconds, self.rss_kib = seconds, rss_kib


def _limits(memory=MEMORY_LIMIT):
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    if not SANITIZED:
        resource.setrlimit(resource.RLIMIT_AS, (memory, memory))


def run(args, cwd, stdin=None, label=None, timeout=TIMEOUT, memory=MEMORY_LIMIT):
    """Runs the tool; returns a Result. Fails the case on a timeout, a signal
    or a sanitizer report. stdout and stderr go to files (no pipe can fill)."""
    out_path, err_path = os.path.join(cwd, ".stdout"), os.path.join(cwd, ".stderr")
    with open(out_path, "wb") as out, open(err_path, "wb") as err:
        stdin_file = open(stdin, "rb") if stdin else subprocess.DEVNULL
        start = time.monotonic()
        p = subprocess.Popen([TOOL, *args], cwd=cwd, stdin=stdin_file, stdout=out, stderr=err,
                             preexec_fn=lambda: _limits(memory))
        timed_out = []

        def kill():
            timed_out.append(True)
            p.kill()

        timer = threading.Timer(timeout, kill)
        timer.start()
        _, status, usage = os.wait4(p.pid, 0)
        timer.cancel()
        p.returncode = 0  # reaped here; keep Popen from waiting again
        seconds = time.monotonic() - start
        if stdin:
            stdin_file.close()
    with open(out_path, "rb") as f:
        stdout = f.read()
    with open(err_path, "rb") as f:
        stderr = f.read(64 << 20).decode("utf-8", "replace")
    os.unlink(out_path)
    os.unlink(err_path)
    code = os.WEXITSTATUS(status) if os.WIFEXITED(status) else None
    sig = os.WTERMSIG(status) if os.WIFSIGNALED(status) else None
    r = Result(code, sig, stdout, stderr, seconds, usage.ru_maxrss)
    print(f"  {label or ' '.join(args)[:70]}: exit {code if sig is None else 'signal ' + str(sig)}, "
          f"{seconds:.2f} s, peak RSS {usage.ru_maxrss / 1024:.1f} MiB")
    check(not timed_out, f"no answer within {timeout} s")
    check(sig is None, f"killed by signal {sig}; stderr:\n{stderr[-3000:]}")
    check("Sanitizer" not in stderr and "runtime error:" not in stderr, f"sanitizer report:\n{stderr[-3000:]}")
    check("terminate called" not in stderr, f"uncaught exception:\n{stderr[-3000:]}")
    return r


def expect(r, code, diag=None, location=None, max_stderr=64 << 10):
    """Exit code; a diagnostic with code `diag` at `location` (a regex for the
    `file:line:col` prefix); stderr of bounded size (no 100 MB echo)."""
    check(r.code == code, f"exit {r.code}, expected {code}; stderr:\n{r.stderr[:3000]}")
    if diag:
        check(f"[{diag}]" in r.stderr, f"no [{diag}] in stderr:\n{r.stderr[:3000]}")
    if location:
        pattern = rf"^{location}: (error|warning|note): .*\[{diag}\]$" if diag else rf"^{location}: "
        check(re.search(pattern, r.stderr, re.M), f"no diagnostic at `{location}`:\n{r.stderr[:3000]}")
    check(len(r.stderr) <= max_stderr, f"{len(r.stderr)} bytes of stderr (limit {max_stderr})")


def write(path, data):
    with open(path, "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)


def read(path):
    with open(path, "rb") as f:
        return f.read()


def listing(directory):
    return sorted(os.listdir(directory))


# --- inputs -----------------------------------------------------------------

def setplay(name="corner", sp_id=1, wait="10", x="52"):
    return (f"(setplay :name {name} :id {sp_id}\n"
            "  :players (list (playerRole :roleName kicker) (playerRole :roleName receiver))\n"
            "  :steps (seq\n"
            f"    (step :id 0 :waitTime {wait} :abortTime 50\n"
            f"      :participants (list (at kicker (pt :x {x} :y 34)) (at receiver (pt :x 40 :y 25)))\n"
            "      :condition (playm ck_our)\n"
            "      :leadPlayer kicker\n"
            "      :transitions (list\n"
            "        (nextStep :id 1\n"
            "          :condition (canPassPl :from kicker :to receiver)\n"
            "          :directives (do :players kicker :actions (bto :players receiver)))))\n"
            "    (step :id 1 :abortTime 30\n"
            "      :participants (list kicker receiver)\n"
            "      :condition (bowner :players receiver)\n"
            "      :leadPlayer receiver\n"
            "      :transitions (list (finish :directives (do :players receiver :actions (shoot)))))))\n")


def small_setplay(i, role="k"):
    """The smallest clean setplay, one line: a million of them is ~110 MB."""
    return (f"(setplay :name s{i} :id {i} :players (list (playerRole :roleName k)) :steps (seq (step :id 0 "
            f":participants (list (at k (pt :x 0 :y 0))) :leadPlayer {role} :transitions (list (finish)))))\n")


def chain(steps):
    """One setplay whose steps 0 -> 1 -> ... -> steps-1 -> finish."""
    parts = ["(setplay :name long :id 1 :players (list (playerRole :roleName k)) :steps (seq\n"]
    for i in range(steps):
        nxt = f"(nextStep :id {i + 1})" if i + 1 < steps else "(finish)"
        parts.append(f"(step :id {i} :participants (list (at k (pt :x 0 :y 0))) :leadPlayer k "
                     f":transitions (list {nxt}))\n")
    parts.append("))\n")
    return "".join(parts)


XML_HEAD = '<?xml version="1.0" encoding="UTF-8"?>\n'

# --- cases: hostile inputs -----------------------------------------------------

CASES = {}


def case(fn):
    CASES[fn.__name__] = fn
    return fn


@case
def sexpr_deep_nesting(tmp):
    n = 1_000_000
    # Conditions are read by recursion: `(and (and ...` a million deep.
    text = setplay().replace("(playm ck_our)", "(and " * n + "(playm ck_our)" + ")" * n, 1)
    write(f"{tmp}/deep.setplay", text)
    expect(run(["lint", "deep.setplay"], tmp), 1, "SP0103", r"deep\.setplay:6:\d+")
    # Bare parentheses where a value is expected are skipped (iteratively).
    write(f"{tmp}/bare.setplay", "(setplay :name x :steps " + "(" * n + ")" * n + ")\n")
    expect(run(["lint", "bare.setplay"], tmp), 1, "SP0110", r"bare\.setplay:1:25")
    # Never closed either: the reader must not recurse to report the open forms.
    write(f"{tmp}/open.setplay", "(" * n)
    expect(run(["lint", "open.setplay"], tmp), 1, "SP0101", r"open\.setplay:1:1")


@case
def xml_deep_nesting(tmp):
    n = 1_000_000
    write(f"{tmp}/deep.xml", XML_HEAD + "<playbook>" + "<a>" * n + "</a>" * n + "</playbook>\n")
    expect(run(["lint", "deep.xml"], tmp), 1, "SP0103", r"deep\.xml:2:\d+")
    write(f"{tmp}/open.xml", XML_HEAD + "<playbook>" + "<a>" * n)
    expect(run(["lint", "open.xml"], tmp), 1, "SP0103", r"open\.xml:2:\d+")


@case
def long_line(tmp):
    size = (30 if SANITIZED else 100) << 20  # under ASan, each 100 MB run takes ~20 s
    # 100 MB of blanks on one line, then an error: the source line is windowed.
    text = setplay().replace("\n", " ")
    head = "(setplay :name corner :id 1 "
    write(f"{tmp}/wide.setplay", head + " " * size + ":bogus 1 " + text[len(head):])
    col = len(head) + size + 1
    r = run(["lint", "wide.setplay"], tmp)
    expect(r, 1, "SP0105", rf"wide\.setplay:1:{col}", max_stderr=4096)
    check("..." in r.stderr or "…" in r.stderr, f"the long line is not windowed:\n{r.stderr}")
    # One long token (100 MB in optimised builds; 30 MB is enough to show the
    # quadratic "did you mean" this once hit, and the Debug lexer is slow):
    # the message must not quote all of it.
    size = size if FULL else 30 << 20
    write(f"{tmp}/token.setplay", head + ":" + "a" * size + " 1 " + text[len(head):])
    r = run(["lint", "token.setplay"], tmp)
    expect(r, 1, "SP0105", rf"token\.setplay:1:{len(head) + 1}", max_stderr=4096)
    # Long free text on one line is valid: `fmt` reads and writes it.
    write(f"{tmp}/comment.setplay", setplay().replace(":id 1", ":id 1 :comment (" + "x " * (size // 2) + ")", 1))
    r = run(["fmt", "--check", "comment.setplay"], tmp)
    check(r.code in (0, 1) and r.stderr == "", f"fmt --check: exit {r.code}\n{r.stderr[:2000]}")


@case
def errors_on_one_long_line(tmp):
    # 20,000 bad setplays on one 2 MB line, every error shown: rendering each
    # must not rescan the line (that was 20,000 x 2 MB; 39 s against 16 s
    # on a loaded machine).
    n = 5_000 if SANITIZED else 20_000
    write(f"{tmp}/line.setplay", "".join(small_setplay(i, role="x").rstrip("\n") + " " for i in range(1, n + 1)))
    r = run(["lint", "--max-errors", "0", "line.setplay"], tmp, label=f"lint: {n} errors on one line")
    expect(r, 1, "SP1004", r"line\.setplay:1:\d+", max_stderr=1 << 30)
    check(r.stderr.count("[SP1004]") == n and r.stderr.endswith(f"\n{n} errors generated\n"),
          f"{r.stderr.count('[SP1004]')} errors reported; the end of stderr:\n{r.stderr[-500:]}")


@case
def huge_number(tmp):
    digits = "9" * 10_000
    write(f"{tmp}/wait.setplay", setplay(wait=digits))
    r = run(["lint", "wait.setplay"], tmp)
    expect(r, 1, "SP0201", r"wait\.setplay:4:27", max_stderr=4096)
    write(f"{tmp}/point.setplay", setplay(x=digits))
    r = run(["lint", "point.setplay"], tmp)
    expect(r, 1, "SP0201", r"point\.setplay:5:\d+", max_stderr=4096)
    # 10,000 digits after the point are a number in range: accepted.
    write(f"{tmp}/fraction.setplay", setplay(x="1." + "1" * 10_000))
    expect(run(["lint", "fraction.setplay"], tmp), 0)
    # The same in XML, in an attribute.
    r = run(["convert", "--to", "xml", "wait.setplay"], tmp)
    check(r.code == 1, "convert of an out-of-range number")
    write(f"{tmp}/ok.setplay", setplay())
    xml = run(["convert", "--to", "xml", "ok.setplay"], tmp).stdout.decode()
    check('"52"' in xml, "the XML has the x coordinate as an attribute")
    write(f"{tmp}/point.xml", xml.replace('"52"', '"' + digits + '"', 1))
    r = run(["lint", "point.xml"], tmp)
    expect(r, 1, "SP0201", r"point\.xml:\d+:\d+", max_stderr=4096)


@case
def million_setplays(tmp):
    # A million setplays take ~150 s and 3.6 GB in a Debug build (~3.6 KB of
    # IR per minimal setplay, see docs/hardening.md): the full size runs in
    # optimised builds (or with SETPLAY_HOSTILE_FULL=1), 50,000 in Debug and
    # 10,000 under sanitizers, to keep the suite within CI's budget.
    n = 1_000_000 if FULL else 10_000 if SANITIZED else 50_000
    memory = 6 << 30
    with open(f"{tmp}/many.setplay", "w") as f:
        f.writelines(small_setplay(i) for i in range(1, n + 1))
    expect(run(["lint", "many.setplay"], tmp, label=f"lint: {n} clean setplays", timeout=300, memory=memory), 0)
    # Each with an error (an undeclared lead player): --max-errors caps output.
    with open(f"{tmp}/bad.setplay", "w") as f:
        f.writelines(small_setplay(i, role="x") for i in range(1, n + 1))
    r = run(["lint", "--max-errors", "5", "bad.setplay"], tmp, label=f"lint --max-errors 5: {n} bad setplays",
            timeout=300, memory=memory)
    expect(r, 1, "SP0902", None)
    check(len(re.findall(r"^bad\.setplay:\d+:\d+: error: ", r.stderr, re.M)) == 5, r.stderr[:3000])


@case
def many_steps(tmp):
    times = {}
    small, big = (5_000, 50_000) if SANITIZED else (10_000, 100_000)
    for steps in (small, big):
        write(f"{tmp}/s{steps}.setplay", chain(steps))
        r = run(["lint", f"s{steps}.setplay"], tmp, label=f"lint: one setplay, {steps} steps")
        expect(r, 0)
        times[steps] = r.seconds
    verbs = [["graph"], ["convert", "--to", "dot"], ["convert", "--to", "xml"], ["encode", "-o", "s.spb"]]
    for verb in verbs if FULL else verbs[:1]:  # ~10 s each in Debug, three times that under ASan
        r = run([*verb, f"s{big}.setplay"], tmp, label=f"{' '.join(verb)}: {big} steps")
        expect(r, 0)
    check_linear("lint", "steps", times, small, big)


def check_linear(verb, what, times, small, big):
    """10x the input must not take 30x the time (a quadratic pass takes 100x)."""
    ratio = times[big] / max(times[small], 0.05)
    print(f"  {verb}: 10x the {what} took {ratio:.1f}x the time")
    check(ratio < 30, f"{verb} of {big} {what} took {ratio:.1f}x the time of {small}: superlinear")


def check_render_linear(tmp, what, sizes, text_of, max_stderr=64 << 10):
    """render of text_of(n) for both sizes: each drawing written, the time linear."""
    times = {}
    for n in sizes:
        write(f"{tmp}/{what}{n}.setplay", text_of(n))
        r = run(["render", "-o", f"{what}{n}.svg", f"{what}{n}.setplay"], tmp, label=f"render: {n} {what}")
        expect(r, 0, max_stderr=max_stderr)
        times[n] = r.seconds
        check(os.path.getsize(f"{tmp}/{what}{n}.svg") > n * 100, "the drawing is written")
        os.unlink(f"{tmp}/{what}{n}.svg")
    check_linear("render", what, times, *sizes)


def many_roles_text(n):
    """n declared roles and n undeclared ones of the same length: every
    reference is an error whose "did you mean" could look at every role."""
    roles = " ".join(f"(playerRole :roleName role{i})" for i in range(n))
    used = " ".join(f"rolx{i}" for i in range(n))
    return (f"(setplay :name many :players (list {roles})\n"
            f"  :steps (seq (step :id 0 :leadPlayer role0 :participants (list {used}) :transitions (list (finish)))))\n")


@case
def many_roles(tmp):
    # "Did you mean" compared each undeclared role with every declared one:
    # 20,000 of each took 52 s in Release; suggestions are now bounded.
    times = {}
    small, big = (1_000, 10_000) if SANITIZED else (2_000, 20_000)
    for n in (small, big):
        write(f"{tmp}/r{n}.setplay", many_roles_text(n))
        r = run(["lint", "--max-errors", "0", f"r{n}.setplay"], tmp, label=f"lint --max-errors 0: {n} roles")
        expect(r, 1, "SP1004", rf"r{n}\.setplay:2:\d+", max_stderr=1 << 30)
        times[n] = r.seconds
    r = run(["lint", f"r{big}.setplay"], tmp, label=f"lint: {big} roles, default error cap")
    expect(r, 1, "SP1004", rf"r{big}\.setplay:2:\d+")
    check_linear("lint", "roles", times, small, big)


def many_participants_text(n):
    """One step with n placed participants (and n declared roles)."""
    roles = " ".join(f"(playerRole :roleName r{i})" for i in range(n))
    placed = " ".join(f"(at r{i} (pt :x {i % 100 - 50} :y {i % 60 - 30}))" for i in range(n))
    return (f"(setplay :name many :players (list {roles})\n"
            f"  :steps (seq (step :id 0 :leadPlayer r0 :participants (list {placed}) :transitions (list (finish)))))\n")


@case
def render_many_steps(tmp):
    # render found every nextStep's target by scanning the steps (issue 19:
    # 12,500 steps 0.85 s, 100,000 steps 16.75 s); the steps are indexed
    # once now. At these sizes the drawing itself dominates, so this guards
    # against worse than that scan; render_many_participants catches a scan.
    check_render_linear(tmp, "steps", (1_000, 10_000) if SANITIZED else (2_000, 20_000), chain)


@case
def render_many_participants(tmp):
    # Each participant was checked against every one drawn before it (issue
    # 19: 10,000 took 0.28 s, 80,000 9.44 s). Sets now. In a Debug build the
    # scan made 50,000 take 35x the time of 5,000 (at 15,000 under ASan the
    # drawing dominates and the ratio says less).
    check_render_linear(tmp, "participants", (1_500, 15_000) if SANITIZED else (5_000, 50_000),
                        many_participants_text, max_stderr=1 << 30)


@case
def nul_and_invalid_utf8(tmp):
    text = setplay()
    cases = [
        ("nul_name.setplay", text.replace("corner", "cor\0ner", 1), "SP0001", r"nul_name\.setplay:1:\d+"),
        ("nul_comment.setplay", "; a \0 comment\n" + text, "SP0001", r"nul_comment\.setplay:1:\d+"),
        ("utf8_name.setplay", text.replace(b"corner".decode(), "cor\udcffner", 1), "SP0002", r"utf8_name\.setplay:1:\d+"),
        ("utf8_comment.setplay", "; caf\udce9\n" + text, "SP0002", r"utf8_comment\.setplay:1:6"),
        ("utf8_free_text.setplay", text.replace(":id 1", ":id 1 :comment (caf\udce9)", 1), "SP0002",
         r"utf8_free_text\.setplay:1:\d+"),
    ]
    for name, body, code, where in cases:
        write(f"{tmp}/{name}", body.encode("utf-8", "surrogateescape"))
        expect(run(["lint", name], tmp), 1, code, where)
    write(f"{tmp}/ok.setplay", text)
    xml = run(["convert", "--to", "xml", "ok.setplay"], tmp).stdout
    for name, body, code in [
        ("nul.xml", xml.replace(b"corner", b"cor\0ner", 1), "SP0001"),
        ("utf8.xml", xml.replace(b"corner", b"cor\xffner", 1), "SP0002"),
        ("utf8_comment.xml", xml.replace(b"<playbook", b"<!-- caf\xe9 -->\n<playbook", 1), "SP0002"),
    ]:
        write(f"{tmp}/{name}", body)
        expect(run(["lint", name], tmp), 1, code, re.escape(name) + r":\d+:\d+")


@case
def invalid_utf8_in_reports(tmp):
    """Issue 20 item 11: a file name that is not UTF-8, and a binary playbook
    whose string table holds invalid UTF-8, reach every output format as valid
    UTF-8 (U+FFFD in text, JSON strings and annotations; percent-encoded bytes
    in SARIF URIs)."""
    import json
    import zlib
    name = b"caf\xe9 #1.setplay"
    write(os.path.join(tmp.encode(), name), setplay().replace("(shoot)", "(bto :players recever)"))
    write(f"{tmp}/ok.setplay", setplay().replace(":players (list (playerRole :roleName kicker)",
                                                  ":players (list (playerRole :roleName zzzz) (playerRole :roleName kicker)"))
    expect(run(["encode", "-o", "named.spb", "ok.setplay"], tmp), 0)
    data = bytearray(read(f"{tmp}/named.spb"))
    at = data.find(b"zzzz")
    check(at > 0, "the role name is not in the string table")
    data[at:at + 4] = b"zz\xff\xfe"
    data[-4:] = (zlib.crc32(bytes(data[4:-4])) & 0xFFFFFFFF).to_bytes(4, "little")
    write(f"{tmp}/bad.spb", bytes(data))
    # The decoder refuses the name (SP0406), quoting its bytes in the message.
    for target, code in [(name.decode("utf-8", "surrogateescape"), 1), ("bad.spb", 1)]:
        for fmt in ["text", "json", "sarif", "github"]:
            r = run(["lint", "--format", fmt, target], tmp, label=f"lint --format {fmt} {target!r}")
            check(r.code == code, f"{fmt}: exit {r.code}, expected {code}; stderr:\n{r.stderr[:2000]}")
            # run() decodes stderr leniently; the text format's bytes are checked as they are.
            raw = r.stdout if fmt != "text" else subprocess.run(
                [TOOL, "lint", target], cwd=tmp, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                timeout=TIMEOUT).stderr
            try:
                text = raw.decode("utf-8")
            except UnicodeDecodeError as e:
                raise Failure(f"{fmt} output of {target!r} is not UTF-8: {e}: {raw[:300]!r}")
            if not (fmt == "sarif" and target != "bad.spb"):  # SARIF gives a file name only as a URI
                check("\ufffd" in text, f"{fmt}: the invalid bytes are not replaced:\n{text[:2000]}")
            if fmt in ("json", "sarif"):
                doc = json.loads(text)
            if fmt == "sarif" and target != "bad.spb":
                uris = [loc["physicalLocation"]["artifactLocation"]["uri"]
                        for res in doc["runs"][0]["results"] for loc in res["locations"]]
                check(uris and all(u == "caf%E9%20%231.setplay" for u in uris), f"SARIF URIs: {uris}")


@case
def billion_laughs(tmp):
    lol = ['<!DOCTYPE playbook [', ' <!ENTITY lol "lol">']
    for i in range(1, 10):
        prev = f"&lol{i - 1};" if i > 1 else "&lol;"
        lol.append(f' <!ENTITY lol{i} "{prev * 10}">')
    lol.append("]>")
    write(f"{tmp}/lol.xml", XML_HEAD + "\n".join(lol) + "\n<playbook>&lol9;</playbook>\n")
    expect(run(["lint", "lol.xml"], tmp), 1, "SP0302", r"lol\.xml:2:1")
    # An external entity: refused the same way, nothing is fetched.
    write(f"{tmp}/xxe.xml", XML_HEAD + '<!DOCTYPE playbook [<!ENTITY x SYSTEM "file:///etc/passwd">]>\n'
          "<playbook>&x;</playbook>\n")
    r = run(["lint", "xxe.xml"], tmp)
    expect(r, 1, "SP0302", r"xxe\.xml:2:1")
    check("root:" not in r.stderr, "the entity was expanded")


@case
def unreadable(tmp):
    # A FIFO without a writer: opening it must not block.
    os.mkfifo(f"{tmp}/fifo.setplay")
    r = run(["lint", "fifo.setplay"], tmp, timeout=20)
    expect(r, 2, "SP0901", r"setplaytool")
    # A directory where a file is expected (fmt -i DIR formats the files below it;
    # as an output it cannot be replaced).
    os.mkdir(f"{tmp}/dir")
    write(f"{tmp}/ok.setplay", setplay())
    r = run(["convert", "--to", "xml", "-o", "dir", "ok.setplay"], tmp)
    check(r.code == 2 and "cannot write `dir`" in r.stderr and "directory" in r.stderr.lower(), r.stderr)
    # A file the kernel refuses to read (EIO on offset 0).
    expect(run(["lint", "/proc/self/mem"], tmp), 2, "SP0901", None)
    # An endless stream is read up to the 2 GiB file limit and refused (SP0903).
    # The 2 GiB it holds then (3 GiB of address space while the string last
    # doubles) do not fit the usual limit, so this case gets 4 GiB. Not under
    # ASan, where there is no memory limit and its shadow doubles the cost.
    if not SANITIZED:
        r = run(["lint", "/dev/zero"], tmp, memory=4 << 30)
        expect(r, 2, "SP0903", r"setplaytool")
        check("`/dev/zero` is larger than the 2147483648 byte limit" in r.stderr, r.stderr[:500])
    # Permission denied: tests run as root, for whom mode 000 means nothing;
    # drop to `nobody` when runuser can.
    write(f"{tmp}/secret.setplay", setplay())
    os.chmod(f"{tmp}/secret.setplay", 0)
    runuser = shutil.which("runuser")
    if os.geteuid() == 0 and runuser:
        probe = subprocess.run([runuser, "-u", "nobody", "--", TOOL, "explain", "SP0901"], capture_output=True)
        if probe.returncode == 0:
            os.chmod(tmp, 0o755)
            r = run_as_nobody(runuser, ["lint", f"{tmp}/secret.setplay"], tmp)
            expect(r, 2, "SP0901", None)
            check("Permission denied" in r.stderr, r.stderr)
        else:
            print("  (nobody cannot run the tool here; permission-denied check skipped)")


def run_as_nobody(runuser, args, tmp):
    global TOOL
    tool = TOOL
    try:
        TOOL = runuser
        return run(["-u", "nobody", "--", tool, *args], "/", label="as nobody: " + " ".join(args))
    finally:
        TOOL = tool


@case
def symlink_loop(tmp):
    os.makedirs(f"{tmp}/plays/sub")
    write(f"{tmp}/plays/a.setplay", setplay(name="a", sp_id=1, wait="-1"))
    write(f"{tmp}/plays/sub/b.setplay", setplay(name="b", sp_id=2, wait="-2"))
    os.symlink("..", f"{tmp}/plays/sub/up")
    os.symlink(".", f"{tmp}/plays/self")
    os.symlink("sub", f"{tmp}/plays/sub2")
    os.symlink("a.setplay", f"{tmp}/plays/alias.setplay")  # the same file again: read once
    r = run(["lint", "--max-errors", "0", "plays"], tmp)
    expect(r, 1, "SP0201", r"plays/a\.setplay:4:27")
    found = re.findall(r"^(\S+\.setplay):\d+:\d+: error", r.stderr, re.M)
    check(sorted(found) == ["plays/a.setplay", "plays/sub/b.setplay"], f"files reported: {found}")
    check("[SP1011]" not in r.stderr, f"a file was read twice:\n{r.stderr}")


# --- cases: nothing lost ------------------------------------------------------

@case
def batch_with_one_bad_file(tmp):
    ugly = setplay().replace("  ", "      ")  # valid, not canonical
    for name in ("a", "c"):
        write(f"{tmp}/{name}.setplay", ugly)
    bad = ugly.replace(":waitTime 10", ":waitTime", 1) + "(oops"
    write(f"{tmp}/b.setplay", bad)
    before = {n: read(f"{tmp}/{n}") for n in listing(tmp)}
    r = run(["fmt", "-i", "a.setplay", "b.setplay", "c.setplay"], tmp)
    expect(r, 1, None, r"b\.setplay:\d+:\d+")
    # fmt -i writes nothing when any input has errors (documented in fmt_verb).
    check({n: read(f"{tmp}/{n}") for n in listing(tmp)} == before, "a file changed or appeared")
    # convert -o: the target stays as it was.
    write(f"{tmp}/out.xml", b"old content\n")
    r = run(["convert", "--to", "xml", "-o", "out.xml", "a.setplay", "b.setplay"], tmp)
    expect(r, 1, None, r"b\.setplay:\d+:\d+")
    check(read(f"{tmp}/out.xml") == b"old content\n", "out.xml changed")
    r = run(["encode", "-o", "out.xml", "b.setplay"], tmp)
    expect(r, 1, None, r"b\.setplay:\d+:\d+")
    check(read(f"{tmp}/out.xml") == b"old content\n", "out.xml changed")
    # Without the bad file, the good ones are formatted.
    expect(run(["fmt", "-i", "a.setplay", "c.setplay"], tmp), 0)
    check(read(f"{tmp}/a.setplay") != ugly.encode() and read(f"{tmp}/b.setplay") == bad.encode(), "fmt -i")
    check(sorted(listing(tmp)) == ["a.setplay", "b.setplay", "c.setplay", "out.xml"], listing(tmp))


@case
def late_error_after_streaming(tmp):
    # convert -o and graph -o write the temporary file while they read: an
    # error in the last setplay, after megabytes of output were written,
    # still leaves the target as it was and no temporary file.
    good = "".join(setplay(name=f"sp{i}", sp_id=i) for i in range(1, 2500))
    write(f"{tmp}/late.setplay", good + setplay(name="bad", sp_id=2500).replace(":waitTime 10", ":waitTime", 1))
    write(f"{tmp}/good.setplay", good)
    for args in (["convert", "--to", "xml", "-o", "out", "late.setplay"],
                 ["convert", "--to", "dot", "-o", "out", "late.setplay"],
                 ["graph", "-o", "out", "late.setplay"],
                 ["graph", "-o", "out", "good.setplay", "late.setplay"]):
        write(f"{tmp}/out", b"old content\n")
        r = run(args, tmp, label=" ".join(args))
        expect(r, 1, None, r"late\.setplay:\d+:\d+: error")
        check(read(f"{tmp}/out") == b"old content\n" and not temp_files(tmp), f"{args}: out changed or temp left")
    # The same inputs without the error give more than the 1 MiB written at a time.
    r = run(["convert", "--to", "xml", "-o", "out", "good.setplay"], tmp)
    expect(r, 0)
    check(len(read(f"{tmp}/out")) > 2**20 and not temp_files(tmp), "the whole output")


@case
def full_device(tmp):
    if not os.path.exists("/dev/full"):
        raise Skip("no /dev/full")
    write(f"{tmp}/ok.setplay", setplay())
    for args in (["convert", "--to", "xml", "-o", "/dev/full", "ok.setplay"],
                 ["encode", "-o", "/dev/full", "ok.setplay"]):
        r = run(args, tmp)
        check(r.code == 2 and "cannot write `/dev/full`" in r.stderr, f"exit {r.code}: {r.stderr}")
    # Standard output on a full device: the failure is reported, not lost.
    expect(run(["encode", "-o", "s.spb", "ok.setplay"], tmp), 0)
    for args in (["convert", "--to", "xml", "ok.setplay"], ["convert", "--to", "dot", "ok.setplay"],
                 ["fmt", "ok.setplay"], ["encode", "-o", "-", "ok.setplay"], ["decode", "s.spb"],
                 ["dump", "s.spb"], ["ir", "ok.setplay"], ["graph", "ok.setplay"],
                 ["render", "-o", "-", "ok.setplay"], ["lint", "--format", "json", "ok.setplay"], ["explain", "SP0001"]):
        r = run_to(args, tmp, "/dev/full")
        check(r.code == 2 and "No space left on device" in r.stderr,
              f"{' '.join(args)} > /dev/full: exit {r.code}: {r.stderr[:500]}")
    check(listing(tmp) == ["ok.setplay", "s.spb"], listing(tmp))


def run_to(args, tmp, path):
    """Runs the tool with stdout on `path` (a device)."""
    with open(path, "wb") as out:
        start = time.monotonic()
        p = subprocess.run([TOOL, *args], cwd=tmp, stdout=out, stderr=subprocess.PIPE, preexec_fn=_limits,
                           timeout=TIMEOUT)
    r = Result(p.returncode if p.returncode >= 0 else None, -p.returncode if p.returncode < 0 else None, b"",
               p.stderr.decode("utf-8", "replace"), time.monotonic() - start, 0)
    print(f"  {' '.join(args)} > {path}: exit {p.returncode}")
    check(r.signal is None, f"signal {r.signal}")
    check("Sanitizer" not in r.stderr and "runtime error:" not in r.stderr, r.stderr)
    return r


def mount_tmpfs(where, options):
    p = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", where], capture_output=True, text=True)
    if p.returncode != 0:
        raise Skip(f"cannot mount a tmpfs here: {p.stderr.strip()}")


@case
def full_disk(tmp):
    disk = f"{tmp}/disk"
    os.mkdir(disk)
    mount_tmpfs(disk, "size=64k")
    try:
        # A setplay whose canonical forms are far larger than 64 KiB.
        big = "".join(setplay(name=f"sp{i}", sp_id=i) for i in range(1, 1000))
        write(f"{tmp}/big.setplay", big)
        write(f"{disk}/out.xml", b"old content\n")
        write(f"{disk}/small.setplay", setplay())
        for args in (["convert", "--to", "xml", "-o", "disk/out.xml", "big.setplay"],
                     ["encode", "-o", "disk/out.xml", "big.setplay"],
                     ["convert", "--to", "sexpr", "-o", "disk/out.xml", "big.setplay"]):
            r = run(args, tmp)
            check(r.code == 2 and re.search(r"cannot write `disk/out.xml`: (write|fsync|close) failed: No space left on device",
                                            r.stderr), r.stderr)
            check(read(f"{disk}/out.xml") == b"old content\n", "out.xml changed")
            check(listing(disk) == ["out.xml", "small.setplay"], f"left behind: {listing(disk)}")
        # fmt -i of a file that fills the disk: 40 KB of non-canonical text,
        # whose canonical copy does not fit next to it.
        write(f"{disk}/x.setplay", "".join(setplay(name=f"sp{i}", sp_id=i).replace("  ", "      ")
                                           for i in range(1, 50)))
        ugly = read(f"{disk}/x.setplay")
        r = run(["fmt", "-i", "disk/x.setplay"], tmp)
        check(r.code == 2 and re.search(r"cannot write `disk/x.setplay`: (write|fsync|close) failed: No space left on device",
                                        r.stderr), r.stderr)
        check(read(f"{disk}/x.setplay") == ugly, "x.setplay damaged")
        check(listing(disk) == ["out.xml", "small.setplay", "x.setplay"], f"left behind: {listing(disk)}")
    finally:
        subprocess.run(["umount", disk])


@case
def read_only_directory(tmp):
    ro = f"{tmp}/ro"
    os.mkdir(ro)
    mount_tmpfs(ro, "size=1m")
    try:
        ugly = setplay().replace("  ", "      ")
        write(f"{ro}/x.setplay", ugly)
        write(f"{ro}/out.xml", b"old content\n")
        p = subprocess.run(["mount", "-o", "remount,ro", ro], capture_output=True, text=True)
        if p.returncode != 0:
            raise Skip(f"cannot remount read-only: {p.stderr.strip()}")
        r = run(["fmt", "-i", "ro/x.setplay"], tmp)
        check(r.code == 2 and "cannot write `ro/x.setplay`: open of a temporary file failed: Read-only file system"
              in r.stderr, r.stderr)
        r = run(["convert", "--to", "xml", "-o", "ro/out.xml", "ro/x.setplay"], tmp)
        check(r.code == 2 and "Read-only file system" in r.stderr, r.stderr)
        r = run(["encode", "-o", "ro/new.spb", "ro/x.setplay"], tmp)
        check(r.code == 2 and "Read-only file system" in r.stderr, r.stderr)
        check(read(f"{ro}/x.setplay") == ugly.encode() and read(f"{ro}/out.xml") == b"old content\n", "changed")
        check(listing(ro) == ["out.xml", "x.setplay"], listing(ro))
        # In a batch the unwritable file is reported and kept; the files
        # around it are still rewritten (each replacement is atomic).
        write(f"{tmp}/a.setplay", ugly)
        write(f"{tmp}/c.setplay", ugly)
        r = run(["fmt", "-i", "a.setplay", "ro/x.setplay", "c.setplay"], tmp)
        check(r.code == 2 and r.stderr.count("cannot write") == 1 and "cannot write `ro/x.setplay`" in r.stderr,
              r.stderr)
        check(read(f"{ro}/x.setplay") == ugly.encode(), "ro/x.setplay changed")
        canonical = run(["fmt", "ro/x.setplay"], tmp).stdout
        check(canonical != ugly.encode() and read(f"{tmp}/a.setplay") == canonical
              and read(f"{tmp}/c.setplay") == canonical, "a.setplay and c.setplay not rewritten")
    finally:
        subprocess.run(["umount", ro])


# --- cases: writing files (issue 20, items 1-4, 18, 19) -----------------------

UGLY = setplay().replace("  ", "      ")  # valid, not canonical: `fmt -i` rewrites it


def temp_files(directory):
    return [n for n in os.listdir(directory) if ".setplaytool-" in n]


def write_commands(name):
    """The three verbs that replace a file, each aimed at `name`: fmt -i
    rewrites it; convert and encode read src.setplay and write it."""
    return {"fmt -i": ["fmt", "-i", name],
            "convert -o": ["convert", "--to", "xml", "-o", name, "src.setplay"],
            "encode -o": ["encode", "-o", name, "src.setplay"]}


def shim_env(op, n, log, stall=False, errno_value=None):
    env = dict(os.environ, LD_PRELOAD=SHIM, SETPLAY_FAULT_OP=op, SETPLAY_FAULT_N=str(n), SETPLAY_FAULT_LOG=log)
    if stall:
        env["SETPLAY_FAULT_STALL"] = "1"
    if errno_value is not None:
        env["SETPLAY_FAULT_ERRNO"] = str(errno_value)
    # ASan wants to be first in the library list; the shim only wraps calls.
    env["ASAN_OPTIONS"] = (env.get("ASAN_OPTIONS", "") + ":verify_asan_link_order=0").lstrip(":")
    return env


def need_shim():
    if not SHIM:
        raise Skip("no --shim (the fault-injection library)")


def finish(p, what, timeout=TIMEOUT):
    """Waits for a Popen'd tool; kills it and fails the case after `timeout`."""
    try:
        return p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        p.kill()
        p.communicate()
        raise Failure(f"{what}: no answer within {timeout} s")


@case
def interrupted_write(tmp):
    # SIGINT, SIGTERM or SIGHUP in the middle of writing the temporary file
    # (the shim stalls the first write into it): the signal still ends the
    # process, the target is intact and the temporary file is gone.
    need_shim()
    write(f"{tmp}/src.setplay", UGLY)
    for verb, args in write_commands("target").items():
        for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
            write(f"{tmp}/target", UGLY)
            log = f"{tmp}/.log"
            if os.path.exists(log):
                os.unlink(log)
            p = subprocess.Popen([TOOL, *args], cwd=tmp, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                 stderr=subprocess.PIPE, env=shim_env("write", 1, log, stall=True),
                                 preexec_fn=_limits)
            deadline = time.monotonic() + 60
            while time.monotonic() < deadline and not (os.path.exists(log) and "STALL" in read(log).decode()):
                time.sleep(0.01)
            check(os.path.exists(log) and "STALL" in read(log).decode(), f"{verb}: the write never started")
            check(temp_files(tmp), f"{verb}: no temporary file while writing")
            p.send_signal(sig)
            _, err = finish(p, verb)
            print(f"  {verb}, {sig.name} while writing: exit {p.returncode}, left {temp_files(tmp)}")
            check(p.returncode == -sig, f"{verb}: {sig.name} gave exit {p.returncode}: {err.decode()[-2000:]}")
            check(read(f"{tmp}/target") == UGLY.encode(), f"{verb}: the target changed")
            check(not temp_files(tmp), f"{verb}, {sig.name}: temporary file left: {temp_files(tmp)}")


@case
def hard_links(tmp):
    # Replacing a file gives its path a new inode: another hard link to it
    # would silently keep the old text. Refused, unless --break-links.
    write(f"{tmp}/src.setplay", UGLY)
    for verb, args in write_commands("a").items():
        write(f"{tmp}/a", UGLY)
        if os.path.exists(f"{tmp}/b"):
            os.unlink(f"{tmp}/b")
        os.link(f"{tmp}/a", f"{tmp}/b")
        r = run(args, tmp, label=f"{verb} onto a file with two links")
        check(r.code == 2 and "cannot write `a`: it has 2 hard links" in r.stderr and "--break-links" in r.stderr,
              f"{verb}: exit {r.code}: {r.stderr}")
        check(read(f"{tmp}/a") == UGLY.encode() and os.stat(f"{tmp}/a").st_nlink == 2, f"{verb}: a changed")
        r = run([*args, "--break-links"], tmp, label=f"{verb} --break-links")
        expect(r, 0)
        check(read(f"{tmp}/a") != UGLY.encode() and read(f"{tmp}/b") == UGLY.encode(), f"{verb}: --break-links")
        check(os.stat(f"{tmp}/a").st_nlink == 1 and not temp_files(tmp), f"{verb}: links or temp files")


def posix_acl(entries):
    """The kernel's system.posix_acl_access value: version 2, then (tag,
    permissions, id) entries."""
    import struct
    return struct.pack("<I", 2) + b"".join(struct.pack("<HHI", tag, perm, ident) for tag, perm, ident in entries)


@case
def modes_and_attributes(tmp):
    # setuid and setgid survive (the owner is set before the mode, as chown
    # clears them), and so do extended attributes and the ACL.
    write(f"{tmp}/src.setplay", UGLY)
    any_id = 0xFFFFFFFF
    acl = posix_acl([(0x01, 6, any_id), (0x02, 4, 65534), (0x04, 4, any_id), (0x10, 4, any_id), (0x20, 4, any_id)])
    for verb, args in write_commands("a").items():
        write(f"{tmp}/a", UGLY)
        os.chmod(f"{tmp}/a", 0o6755)
        xattrs = True
        try:
            os.setxattr(f"{tmp}/a", "user.origin", b"kept")
        except OSError:
            xattrs = False
        acls = True
        try:
            os.setxattr(f"{tmp}/a", "system.posix_acl_access", acl)
        except OSError:
            acls = False
        acl_before = os.getxattr(f"{tmp}/a", "system.posix_acl_access") if acls else None
        mode_before = stat.S_IMODE(os.stat(f"{tmp}/a").st_mode)
        r = run(args, tmp, label=verb)
        expect(r, 0)
        check(read(f"{tmp}/a") != UGLY.encode(), f"{verb}: not rewritten")
        mode = stat.S_IMODE(os.stat(f"{tmp}/a").st_mode)
        check(mode == mode_before, f"{verb}: mode {mode:04o}, was {mode_before:04o}")
        if xattrs:
            check(os.getxattr(f"{tmp}/a", "user.origin") == b"kept", f"{verb}: user.origin lost")
        if acls:
            check(os.getxattr(f"{tmp}/a", "system.posix_acl_access") == acl_before, f"{verb}: the ACL changed")
        print(f"  {verb}: mode {mode:04o} kept; xattr {'kept' if xattrs else 'not supported'}; "
              f"ACL {'kept' if acls else 'not supported'}")


@case
def long_file_name(tmp):
    # A name of NAME_MAX bytes: the temporary name must still fit.
    write(f"{tmp}/src.setplay", UGLY)
    for length in (236, 255):
        name = "a" * (length - len(".setplay")) + ".setplay"
        for verb, args in write_commands(name).items():
            write(f"{tmp}/{name}", UGLY)
            r = run(args, tmp, label=f"{verb}, a {length}-byte name")
            expect(r, 0)
            check(read(f"{tmp}/{name}") != UGLY.encode() and not temp_files(tmp), f"{verb}: {length} bytes")
    # Multi-byte characters are not cut in half in the temporary name.
    name = "é" * 123 + ".s"  # 248 bytes
    write(f"{tmp}/{name}", UGLY)
    expect(run(["fmt", "-i", name], tmp, label="fmt -i, a 248-byte UTF-8 name"), 0)


@case
def owner_kept_or_warned(tmp):
    # As root the owner is kept; as another user (who may replace a file in a
    # writable directory, but not give it away) the change is said.
    if os.geteuid() != 0:
        raise Skip("needs root")
    write(f"{tmp}/src.setplay", UGLY)
    write(f"{tmp}/theirs.setplay", UGLY)
    os.chown(f"{tmp}/theirs.setplay", 65534, 65534)
    expect(run(["fmt", "-i", "theirs.setplay"], tmp), 0)
    info = os.stat(f"{tmp}/theirs.setplay")
    check((info.st_uid, info.st_gid) == (65534, 65534), f"owner {info.st_uid}:{info.st_gid}")
    runuser = shutil.which("runuser")
    probe = runuser and subprocess.run([runuser, "-u", "nobody", "--", TOOL, "explain", "SP0901"],
                                       capture_output=True).returncode == 0
    if not probe:
        print("  (nobody cannot run the tool here; the other-user half is skipped)")
        return
    os.chmod(tmp, 0o777)
    write(f"{tmp}/mine.setplay", UGLY)
    os.chmod(f"{tmp}/mine.setplay", 0o666)
    r = run_as_nobody(runuser, ["fmt", "-i", f"{tmp}/mine.setplay"], tmp)
    expect(r, 0, max_stderr=4096)
    check(os.stat(f"{tmp}/mine.setplay").st_uid == 65534, "not replaced by nobody")
    check("warning:" in r.stderr and "was owned by user 0" in r.stderr, f"no warning about the owner: {r.stderr}")


@case
def dangling_symlink(tmp):
    write(f"{tmp}/src.setplay", UGLY)
    os.symlink("nowhere/out.xml", f"{tmp}/link")
    r = run(["convert", "--to", "xml", "-o", "link", "src.setplay"], tmp)
    check(r.code == 2 and "symbolic link to `nowhere/out.xml`, which does not exist" in r.stderr, r.stderr)
    check(os.path.islink(f"{tmp}/link") and not os.path.exists(f"{tmp}/nowhere"), "the link changed")


@case
def fault_injection(tmp):
    # SQLite's "nothing lost" test: for every n, the n-th write, fsync, rename
    # or open fails (EIO) during fmt -i, convert -o and encode -o. Before the
    # rename the target must be byte-identical, no temporary file left, exit
    # 2, the message naming the operation; the directory's fsync comes after
    # the rename, so there the new file stands and a warning says so.
    need_shim()
    write(f"{tmp}/src.setplay", UGLY)
    words = {"write": "write failed", "fsync": "fsync failed", "rename": "rename over it failed",
             "open": "open of a temporary file failed"}
    runs = 0
    for verb, args in write_commands("target").items():
        for op in ("write", "fsync", "rename", "open"):
            for n in range(1, 100):
                write(f"{tmp}/target", UGLY)
                log = f"{tmp}/.log"
                if os.path.exists(log):
                    os.unlink(log)
                p = subprocess.run([TOOL, *args], cwd=tmp, stdin=subprocess.DEVNULL, capture_output=True,
                                   env=shim_env(op, n, log), preexec_fn=_limits, timeout=TIMEOUT)
                runs += 1
                err = p.stderr.decode("utf-8", "replace")
                calls = read(log).decode().splitlines() if os.path.exists(log) else []
                failed = [c for c in calls if c.endswith(" FAIL")]
                where = f"{verb}, {op} #{n} ({failed[0] if failed else 'not reached'})"
                check(p.returncode >= 0 and "Sanitizer" not in err, f"{where}: exit {p.returncode}: {err}")
                check(not temp_files(tmp), f"{where}: temporary file left: {temp_files(tmp)}")
                if not failed:  # past the last call: the run is whole
                    check(p.returncode == 0 and err == "", f"{where}: exit {p.returncode}: {err}")
                    break
                path = failed[0].split(" ", 2)[2][:-len(" FAIL")]
                directory = path in (".", tmp)
                if op == "open" and not directory and ".setplaytool-" not in path:
                    # the input itself: SP0901, nothing written
                    check(p.returncode == 2 and "cannot read" in err and "Input/output error" in err, f"{where}: {err}")
                    check(read(f"{tmp}/target") == UGLY.encode(), f"{where}: target changed")
                elif directory:
                    # the directory, after the rename: written, with a warning
                    check(p.returncode == 0 and "warning:" in err and op in err and "Input/output error" in err,
                          f"{where}: exit {p.returncode}: {err}")
                    check(read(f"{tmp}/target") != UGLY.encode(), f"{where}: target not written")
                else:
                    check(p.returncode == 2 and f"cannot write `target`: {words[op]}: Input/output error" in err,
                          f"{where}: exit {p.returncode}: {err}")
                    check(read(f"{tmp}/target") == UGLY.encode(), f"{where}: target changed")
            else:
                raise Failure(f"{verb}: more than 99 {op} calls")
    print(f"  {runs} runs, each with one failing call")


# --- cases: inputs other than playbooks, floods, encodings (issue 20) --------

@case
def option_files(tmp):
    # `lint --regions FILE` is loaded as playbooks are: special files and
    # directories refused, the size limit kept.
    write(f"{tmp}/ok.setplay", setplay())
    os.mkdir(f"{tmp}/dir")
    r = run(["lint", "--regions", "dir", "ok.setplay"], tmp)
    expect(r, 2, "SP0901")
    check("cannot read `dir`: Is a directory" in r.stderr, r.stderr)
    os.mkfifo(f"{tmp}/fifo")
    r = run(["lint", "--regions", "fifo", "ok.setplay"], tmp, timeout=20)
    expect(r, 2, "SP0901")
    check("no process is writing to" in r.stderr, r.stderr)
    r = run(["lint", "--regions", "missing", "ok.setplay"], tmp)
    expect(r, 2, "SP0901")
    write(f"{tmp}/regions.txt", "; a comment\nnearPost  # ours\n\n  farPost\n")
    write(f"{tmp}/uses.setplay", setplay().replace("(shoot)", "(dribble :region (regNamed :name farPost))", 1))
    expect(run(["lint", "uses.setplay"], tmp), 1, "SP1013")
    expect(run(["lint", "--regions", "regions.txt", "uses.setplay"], tmp), 0)
    if FULL:  # 2 GiB read through the same loader as `lint /dev/zero` in `unreadable`
        r = run(["lint", "--regions", "/dev/zero", "ok.setplay"], tmp, memory=4 << 30)
        expect(r, 2, "SP0903")


@case
def growing_file(tmp):
    # A file that grows while it is read is read up to the limit and one byte
    # more, in a string that never grows past the limit (it used to double
    # past it: a 255 MiB file grown to 3 GB took 4 GB for the last byte).
    if SANITIZED:
        raise Skip("needs an address-space limit")
    path = f"{tmp}/grows.setplay"
    with open(path, "wb") as f:
        f.truncate(255 << 20)  # sparse: no disk, reads as NUL bytes; 8x is just under 2 GiB
    p = subprocess.Popen([TOOL, "lint", "grows.setplay"], cwd=tmp, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                         preexec_fn=lambda: _limits(5 << 30))
    # Grow it as soon as the tool has it open (after its fstat).
    deadline = time.monotonic() + 30
    opened = False
    while not opened and time.monotonic() < deadline and p.poll() is None:
        try:
            opened = any(os.readlink(f"/proc/{p.pid}/fd/{fd}") == path for fd in os.listdir(f"/proc/{p.pid}/fd"))
        except OSError:
            pass
    os.truncate(path, 3 << 30)
    _, err = finish(p, "lint of a growing file", timeout=300)  # 2 GiB read, as million_setplays' 300 s
    err = err.decode("utf-8", "replace")
    print(f"  lint of a file grown from 255 MiB to 3 GiB while read: exit {p.returncode} (opened seen: {opened})")
    check(p.returncode == 2 and "[SP0903]" in err, f"exit {p.returncode}: {err[:2000]}")


@case
def xml_attribute_flood(tmp):
    # tinyxml2 is quadratic in the attributes of one element: 50,000 took
    # 24 s. The prescan stops at the 65th.
    write(f"{tmp}/ok.setplay", setplay())
    xml = run(["convert", "--to", "xml", "ok.setplay"], tmp).stdout.decode()
    n = 50_000
    flood = " ".join(f'a{i}="1"' for i in range(n))
    write(f"{tmp}/attrs.xml", xml.replace("<steps>", f"<steps {flood}>", 1))
    r = run(["lint", "attrs.xml"], tmp, label=f"lint: {n} attributes on one element")
    expect(r, 1, "SP0311", r"attrs\.xml:\d+:\d+")
    decls = " ".join(f'xmlns:p{i}="urn:p{i}"' for i in range(n))
    write(f"{tmp}/xmlns.xml", xml.replace("<steps>", f"<steps {decls}>", 1))
    r = run(["lint", "xmlns.xml"], tmp, label=f"lint: {n} xmlns declarations")
    expect(r, 1, "SP0311", r"xmlns\.xml:\d+:\d+")
    # One attribute value of 2 MB makes the tag too long.
    write(f"{tmp}/long.xml", xml.replace("<steps>", '<steps note="' + "x" * (2 << 20) + '">', 1))
    r = run(["lint", "long.xml"], tmp)
    expect(r, 1, "SP0312", r"long\.xml:\d+:\d+")


@case
def encodings(tmp):
    text = setplay()
    # A UTF-8 byte order mark is skipped (Windows editors write one).
    write(f"{tmp}/bom.setplay", b"\xef\xbb\xbf" + text.encode())
    expect(run(["lint", "bom.setplay"], tmp), 0)
    r = run(["fmt", "bom.setplay"], tmp)
    check(r.code == 0 and not r.stdout.startswith(b"\xef\xbb\xbf"), "fmt keeps the BOM")
    # UTF-16 and UTF-32, with a mark or without: named.
    for encoding, mark, data in [("UTF-16LE", "BOM", b"\xff\xfe" + text.encode("utf-16-le")),
                                 ("UTF-16BE", "BOM", b"\xfe\xff" + text.encode("utf-16-be")),
                                 ("UTF-32LE", "BOM", b"\xff\xfe\x00\x00" + text.encode("utf-32-le")),
                                 ("UTF-32BE", "BOM", b"\x00\x00\xfe\xff" + text.encode("utf-32-be")),
                                 ("UTF-16LE", "no BOM", text.encode("utf-16-le")),
                                 ("UTF-16BE", "no BOM", text.encode("utf-16-be"))]:
        write(f"{tmp}/wide.setplay", data)
        r = run(["lint", "wide.setplay"], tmp, label=f"lint: {encoding}, {mark}")
        expect(r, 1, "SP0008", r"wide\.setplay:1:1")
        check(f"the input is {encoding}" in r.stderr and r.stderr.count("error:") == 1, r.stderr[:1500])


@case
def xml_details(tmp):
    write(f"{tmp}/ok.setplay", setplay())
    xml = run(["convert", "--to", "xml", "ok.setplay"], tmp).stdout.decode()
    # A processing instruction inside an element: refused as what it is.
    write(f"{tmp}/pi.xml", xml.replace("<steps>", "<steps><?editor fold?>", 1))
    r = run(["lint", "pi.xml"], tmp)
    expect(r, 1, "SP0313", r"pi\.xml:\d+:\d+")
    # An element moved into another namespace is not ours.
    for name, body, found in [
        ("default.xml", xml.replace("<steps>", '<steps xmlns="urn:other">', 1), "`urn:other`"),
        ("none.xml", xml.replace("<players>", '<players xmlns="">', 1), "no namespace"),
        ("prefix.xml", xml.replace("<steps>", '<steps xmlns:o="urn:other"><o:note/>', 1), "`urn:other`"),
        ("undeclared.xml", xml.replace("<steps>", "<steps><q:note/>", 1), "the undeclared prefix `q`"),
    ]:
        write(f"{tmp}/{name}", body)
        r = run(["lint", name], tmp)
        expect(r, 1, "SP0304", re.escape(name) + r":\d+:\d+")
        check(found in r.stderr, r.stderr)
    # Our namespace declared again, or by a prefix that is not used: fine.
    write(f"{tmp}/again.xml", xml.replace("<steps>", '<steps xmlns="urn:setplaytool:setplay" xmlns:o="urn:x">', 1))
    expect(run(["lint", "again.xml"], tmp), 0)


@case
def thread_creation_failure(tmp):
    # -j 100 under an address-space limit too small for 100 thread stacks:
    # fewer threads, never std::terminate.
    if SANITIZED:
        raise Skip("needs an address-space limit")
    os.mkdir(f"{tmp}/many")
    for i in range(1, 201):
        write(f"{tmp}/many/p{i}.setplay", small_setplay(i))
    for memory in (256 << 20, 512 << 20):
        r = run(["lint", "-j", "100", "many"], tmp, memory=memory, label=f"lint -j 100 under {memory >> 20} MiB")
        check(r.code in (0, 3) and "terminate" not in r.stderr, f"exit {r.code}: {r.stderr[:1000]}")
        check(r.code == 0 or "out of memory" in r.stderr, r.stderr[:1000])


@case
def dump_covers_every_byte(tmp):
    # Every byte of the file is on exactly one line of `dump`, in order.
    examples = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples")
    names = sorted(n for n in os.listdir(examples) if n.endswith(".setplay"))
    check(names, "no examples")
    for name in names:
        for strip in ([], ["--strip"]):
            expect(run(["encode", *strip, "-o", "x.spb", os.path.join(examples, name)], tmp, label=f"encode {name}"), 0)
            data = read(f"{tmp}/x.spb")
            r = run(["dump", "x.spb"], tmp, label=f"dump {name}")
            expect(r, 0)
            at = 0
            for line in r.stdout.decode().splitlines():
                m = re.match(r"^([0-9a-f]{8})  ((?:[0-9a-f]{2} ?)*)", line)
                if not m or not m.group(2).strip():
                    continue
                offset = int(m.group(1), 16)
                shown = bytes.fromhex(m.group(2).replace(" ", ""))
                check(offset == at, f"{name}: a line starts at {offset:#x}, expected {at:#x}: {line}")
                check(data[offset:offset + len(shown)] == shown, f"{name}: wrong bytes at {offset:#x}")
                at += len(shown)
            check(at == len(data), f"{name}{' --strip' if strip else ''}: dump shows {at} of {len(data)} bytes")


@case
def dot_child_and_temp_files(tmp):
    # SIGTERM to the tool while `dot` runs: dot is stopped too, and the
    # tool's temporary files are removed.
    os.mkdir(f"{tmp}/bin")
    os.mkdir(f"{tmp}/t")
    write(f"{tmp}/bin/dot", f"#!/bin/sh\necho $$ > {tmp}/dot.pid\nexec sleep 60\n")
    os.chmod(f"{tmp}/bin/dot", 0o755)
    write(f"{tmp}/ok.setplay", setplay())
    env = dict(os.environ, PATH=f"{tmp}/bin:" + os.environ.get("PATH", ""), TMPDIR=f"{tmp}/t")
    p = subprocess.Popen([TOOL, "graph", "--render", "svg", "-o", "out.svg", "ok.setplay"], cwd=tmp, env=env,
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, preexec_fn=_limits)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and not (os.path.exists(f"{tmp}/dot.pid") and read(f"{tmp}/dot.pid").strip()):
        time.sleep(0.01)
    dot_pid = int(read(f"{tmp}/dot.pid"))
    p.send_signal(signal.SIGTERM)
    finish(p, "graph --render")
    gone = False
    for _ in range(500):
        try:
            os.kill(dot_pid, 0)
        except ProcessLookupError:
            gone = True
            break
        try:  # the tool did not reap it: a zombie counts as gone
            with open(f"/proc/{dot_pid}/stat") as f:
                if f.read().split(") ")[1].startswith("Z"):
                    gone = True
                    break
        except OSError:
            gone = True
            break
        time.sleep(0.01)
    if not gone:
        os.kill(dot_pid, signal.SIGKILL)
    print(f"  graph --render, SIGTERM: exit {p.returncode}, dot {'stopped' if gone else 'still running'}, "
          f"left {os.listdir(f'{tmp}/t')}")
    check(p.returncode == -signal.SIGTERM, f"exit {p.returncode}")
    check(gone, "dot still runs after the tool was terminated")
    check(os.listdir(f"{tmp}/t") == [], f"temporary files left: {os.listdir(f'{tmp}/t')}")
    check(not os.path.exists(f"{tmp}/out.svg"), "out.svg written")


@case
def dot_timeout(tmp):
    # A `dot` that never ends (a stand-in that sleeps): --dot-timeout stops
    # it, says so, exits 3 and writes nothing, for graph --render and for
    # render's HTML page; the stand-in is gone and no temporary file is left.
    os.mkdir(f"{tmp}/bin")
    os.mkdir(f"{tmp}/t")
    write(f"{tmp}/bin/dot", f"#!/bin/sh\necho $$ >> {tmp}/dot.pids\nexec sleep 60\n")
    os.chmod(f"{tmp}/bin/dot", 0o755)
    write(f"{tmp}/ok.setplay", setplay())
    env = dict(os.environ, PATH=f"{tmp}/bin:" + os.environ.get("PATH", ""), TMPDIR=f"{tmp}/t")
    for args, out in ((["graph", "--render", "svg", "--dot-timeout", "0.5", "-o", "out.svg"], "out.svg"),
                      (["render", "--dot-timeout", "0.5", "-o", "page.html"], "page.html")):
        start = time.monotonic()
        p = subprocess.run([TOOL, *args, "ok.setplay"], cwd=tmp, env=env, capture_output=True, timeout=TIMEOUT,
                           preexec_fn=_limits)
        seconds = time.monotonic() - start
        stderr = p.stderr.decode()
        print(f"  {' '.join(args[:1])} with a dot that sleeps: exit {p.returncode}, {seconds:.2f} s")
        check(p.returncode == 3, f"{args[0]}: exit {p.returncode}, expected 3:\n{stderr}")
        check("did not finish within 0.5 s" in stderr and "--dot-timeout" in stderr, stderr)
        check(seconds < 30, f"{args[0]} waited {seconds:.1f} s for a 0.5 s limit")
        check(not os.path.exists(f"{tmp}/{out}"), f"{out} written")
    check(os.listdir(f"{tmp}/t") == [], f"temporary files left: {os.listdir(f'{tmp}/t')}")
    for pid in read(f"{tmp}/dot.pids").split():
        try:
            os.kill(int(pid), 0)
            alive = not open(f"/proc/{int(pid)}/stat").read().split(") ")[1].startswith("Z")
        except (ProcessLookupError, OSError):
            alive = False
        if alive:
            os.kill(int(pid), signal.SIGKILL)
        check(not alive, f"the stand-in dot {pid} still runs")
    # A limit that is not a number of seconds is a usage error, before any work.
    for bad in ("-1", "nan", "inf", "ten"):
        r = run(["graph", "--render", "svg", "--dot-timeout", bad, "ok.setplay"], tmp)
        expect(r, 2)
        check("--dot-timeout" in r.stderr, r.stderr)


@case
def messages(tmp):
    # An overflowing varint names the field plainly.
    write(f"{tmp}/ok.setplay", setplay())
    expect(run(["encode", "-o", "ok.spb", "ok.setplay"], tmp), 0)
    data = bytearray(read(f"{tmp}/ok.spb"))
    r = run(["dump", "ok.spb"], tmp)
    m = re.search(r"^([0-9a-f]{8})  [0-9a-f ]+\s+payload length", r.stdout.decode(), re.M)
    check(m, "no payload length in the dump:\n" + r.stdout.decode()[:1500])
    at = int(m.group(1), 16)
    write(f"{tmp}/varint.spb", bytes(data[:at]) + b"\xff" * 10 + b"\x02" + bytes(data[at + 1:]))
    r = run(["lint", "varint.spb"], tmp)
    check(r.code == 1 and "invalid payload length" in r.stderr and "invalid the" not in r.stderr, r.stderr)
    # A newline in a file name does not split the `file:line:col` prefix.
    name = "two\nlines.setplay"
    write(f"{tmp}/{name}", setplay(wait="-1"))
    r = run(["lint", name], tmp)
    expect(r, 1, "SP0201", re.escape("two\\nlines.setplay") + r":4:27")


@case
def binary_semantic_diagnostics(tmp):
    # A semantic error in a binary playbook blames the node's byte offset
    # (`x.spb:0x2f`), as the binary reader's own diagnostics do, with no
    # "source line" of raw bytes.
    write(f"{tmp}/bad.setplay", small_setplay(1, role="x"))
    expect(run(["encode", "-o", "bad.spb", "bad.setplay"], tmp), 0)
    r = run(["lint", "bad.spb"], tmp)
    expect(r, 1, "SP1004", r"bad\.spb:0x[0-9a-f]+")
    offset = int(re.search(r"^bad\.spb:0x([0-9a-f]+): error", r.stderr, re.M).group(1), 16)
    data = read(f"{tmp}/bad.spb")
    check(0 < offset < len(data), f"offset {offset:#x} of {len(data)} bytes")
    check(" | " not in r.stderr, f"a source line is shown:\n{r.stderr}")
    r = run(["lint", "--format", "json", "bad.spb"], tmp)
    check(r.code == 1 and f'"offset":{offset}' in r.stdout.decode().replace(" ", ""), r.stdout.decode()[:1000])


@case
def fmt_check_cost(tmp):
    # fmt --check of a file rewritten throughout (one-line setplays become
    # many lines, none of them in the old text) searched kMaxCost^2 steps for
    # every kMaxCost lines: 6x the time of `fmt` itself. The diff now costs
    # about what printing it does.
    n = 1_000 if SANITIZED else 4_000
    times = {}
    for size in (n // 10, n):
        write(f"{tmp}/p{size}.setplay", "".join(small_setplay(i) for i in range(1, size + 1)))
        plain = run(["fmt", f"p{size}.setplay"], tmp, label=f"fmt: {size} one-line setplays")
        expect(plain, 0)
        r = run(["fmt", "--check", f"p{size}.setplay"], tmp, label=f"fmt --check: {size} one-line setplays")
        expect(r, 1)
        check(r.stdout.count(b"\n+") > size, "the diff is not there")
        times[size] = r.seconds
    print(f"  fmt --check / fmt: {r.seconds / max(plain.seconds, 0.05):.1f}x")
    check(r.seconds < 3 * plain.seconds + 0.5, f"fmt --check {r.seconds:.1f} s against fmt {plain.seconds:.1f} s")
    check_linear("fmt --check", "setplays", times, n // 10, n)
# --- cases: the same file twice, output over input (issue 20, items 15 and 16) --

@case
def same_input_twice(tmp):
    """A file given twice, or given and found in its directory, is read once
    (one SP0911 note), never reported as a duplicate of itself; two stripped
    binaries do not clash on the names the decoder invents (`setplay0`), and
    converting the two gives a playbook that lints clean."""
    os.mkdir(f"{tmp}/d")
    write(f"{tmp}/d/a.setplay", setplay("corner", 1))
    write(f"{tmp}/d/b.setplay", setplay("kickoff", 2))
    for args in (["lint", "d/a.setplay", "d/a.setplay"], ["lint", "d/a.setplay", "d"], ["lint", "d", "d"],
                 ["lint", "d/a.setplay", "./d/../d/a.setplay"]):
        r = run(args, tmp)
        expect(r, 0)
        check("SP1011" not in r.stderr and "SP1012" not in r.stderr, r.stderr)
        check(r.stderr.count("[SP0911]") == 1, f"{args}: one SP0911 note expected:\n{r.stderr}")
    r = run(["convert", "--to", "sexpr", "d/a.setplay", "d"], tmp)
    check(r.code == 0 and r.stdout.count(b"(setplay") == 2, r.stderr)
    # Stripped binaries: every setplay is `setplay0` to the decoder.
    write(f"{tmp}/c.setplay", setplay("corner", 3))
    for name in ("a", "b"):
        expect(run(["encode", "--strip", "-o", f"{name}.spb", f"d/{name}.setplay"], tmp), 0)
    expect(run(["encode", "--strip", "-o", "c.spb", "c.setplay"], tmp), 0)
    r = run(["lint", "a.spb", "b.spb", "c.spb"], tmp)
    expect(r, 0)
    check("SP1011" not in r.stderr, r.stderr)
    r = run(["lint", "a.spb", "c.setplay", "c.spb"], tmp)  # a real id clash is still one
    expect(r, 1, "SP1012")
    for to in ("binary", "sexpr"):
        expect(run(["convert", "--to", to, "-o", f"ab.{to}", "a.spb", "b.spb"], tmp), 0)
        r = run(["lint", f"ab.{to}"], tmp)
        expect(r, 0)
        check(r.stderr == "", f"convert --to {to} of two stripped binaries does not lint clean:\n{r.stderr}")
    r = run(["decode", "ab.binary"], tmp)
    check(b":name setplay0" in r.stdout and b":name setplay1" in r.stdout, r.stdout[:2000])


@case
def output_is_input(tmp):
    """`-o FILE` naming an input (directly, through a symlink or a hard link,
    or found in a directory input) is refused with exit 2 and the file kept;
    `fmt -i`, which is meant to rewrite in place, still does."""
    text = setplay()
    write(f"{tmp}/in.setplay", text)
    os.symlink("in.setplay", f"{tmp}/link.setplay")
    os.link(f"{tmp}/in.setplay", f"{tmp}/hard.setplay")
    os.mkdir(f"{tmp}/d")
    write(f"{tmp}/d/x.setplay", setplay("other", 2))
    for args in (["encode", "-o", "in.setplay", "in.setplay"],
                 ["encode", "-o", "link.setplay", "in.setplay"],
                 ["convert", "--to", "xml", "-o", "hard.setplay", "in.setplay"],
                 ["convert", "--to", "binary", "-o", "d/x.setplay", "d"],
                 ["graph", "-o", "in.setplay", "in.setplay"],
                 ["render", "--format", "svg", "-o", "in.setplay", "in.setplay"]):
        r = run(args, tmp)
        expect(r, 2)
        check("is also an input" in r.stderr, r.stderr)
    check(read(f"{tmp}/in.setplay") == text.encode(), "in.setplay changed")
    check(read(f"{tmp}/d/x.setplay") == setplay("other", 2).encode(), "d/x.setplay changed")
    check(listing(tmp) == ["d", "hard.setplay", "in.setplay", "link.setplay"], listing(tmp))
    expect(run(["encode", "-o", "out.spb", "in.setplay"], tmp), 0)
    expect(run(["encode", "-o", "out.spb", "in.setplay"], tmp), 0)  # an output that exists, not an input
    write(f"{tmp}/ugly.setplay", text.replace("\n", " "))
    expect(run(["fmt", "-i", "ugly.setplay"], tmp), 0)
    check(read(f"{tmp}/ugly.setplay") == run(["fmt", "in.setplay"], tmp).stdout, "fmt -i did not rewrite")


def main():
    global TOOL, SANITIZED, FULL, SHIM
    parser = argparse.ArgumentParser()
    parser.add_argument("--tool")
    parser.add_argument("--sanitized", action="store_true", help="no address-space limit (ASan)")
    parser.add_argument("--build-type", default="", help="CMAKE_BUILD_TYPE: optimised builds run the full sizes")
    parser.add_argument("--shim", help="the fault-injection library (tests/faults/fault_shim.c)")
    parser.add_argument("--list", action="store_true")
    parser.add_argument("cases", nargs="*")
    args = parser.parse_args()
    if args.list:
        print("\n".join(CASES))
        return 0
    TOOL, SANITIZED = os.path.abspath(args.tool), args.sanitized
    SHIM = os.path.abspath(args.shim) if args.shim else None
    FULL = os.environ.get("SETPLAY_HOSTILE_FULL") == "1" or (
        not SANITIZED and args.build_type in ("Release", "RelWithDebInfo", "MinSizeRel"))
    status = 0
    for name in args.cases or CASES:
        print(f"{name}:")
        with tempfile.TemporaryDirectory(prefix=f"hostile-{name}-") as tmp:
            try:
                CASES[name](tmp)
                print(f"PASS {name}")
            except Skip as e:
                print(f"SKIP {name}: {e}")
                status = status or SKIP
            except Failure as e:
                print(f"FAIL {name}: {e}")
                status = 1
    return 1 if status == 1 else status


if __name__ == "__main__":
    sys.exit(main())
