#!/usr/bin/env bash
# The benchmark suite (docs/performance.md): builds nothing, runs everything,
# prints one Markdown report on stdout (progress on stderr).
#   bench/run_bench.sh [BUILD_DIR] [--quick] [--runs N] [--sizes 1,10,100] [--workdir DIR] [--no-gbench]
# BUILD_DIR defaults to build/release. --quick: 1 MiB only, one run each.
# The driver is bench/run_bench.py; this wrapper only finds python3.
set -euo pipefail
command -v python3 >/dev/null || { echo "run_bench.sh: python3 is needed" >&2; exit 1; }
exec python3 "$(dirname "${BASH_SOURCE[0]}")/run_bench.py" "$@"
