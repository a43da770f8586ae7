#!/usr/bin/env python3
"""CTest `bench/quick`: bench/run_bench.sh BUILD_DIR --quick runs and prints the
report. Checks that the script works and its tables are there; never a
timing, never a target (those are only reported)."""

import subprocess
import sys
from pathlib import Path

build = sys.argv[1]
script = Path(__file__).resolve().parent / "run_bench.sh"
r = subprocess.run(["bash", str(script), build, "--quick"], capture_output=True, text=True, timeout=600)
sys.stderr.write(r.stderr[-4000:])
if r.returncode != 0:
    sys.exit(f"bench smoke test: run_bench.sh --quick exited with {r.returncode}")
out = r.stdout
for heading in ("## Machine", "## Every command, as a process", "## `lint` against the peers", "## Targets"):
    if heading not in out:
        sys.exit(f"bench smoke test: the report lacks `{heading}`:\n{out}")
rows = [line for line in out.splitlines() if line.startswith("| setplaytool lint |")]
if not rows or "FAILED" in out:
    sys.exit(f"bench smoke test: no lint row, or a FAILED row:\n{out}")
print(out)
