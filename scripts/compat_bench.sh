#!/bin/sh
# The figures of docs/compat.md: the in-process differential over 10,000
# generated playbooks (besides the corpus, tests/compat/cases and the
# examples), then the mutation campaign, at nice 5.
# Usage: scripts/compat_bench.sh [BUILD_DIR] [INPUTS]
# BUILD_DIR defaults to build/release (configure it with `cmake --preset release`
# first: under ASan the campaign runs ~10 inputs a second, in Release ~2,000);
# INPUTS (default 1000000) is the campaign's size.
set -e
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build/release}
INPUTS=${2:-1000000}
OUT=$BUILD/compat-bench
mkdir -p "$OUT/findings"
cmake --build "$BUILD" -j2 --target libsetplay_check libsetplay_diff  # libsetplay_diff is not in the default build
/usr/bin/time -f "check: %e s, %M KB" nice -n 5 "$BUILD/tests/compat/libsetplay_check" --work "$OUT/check" \
  --generated 10000 "$ROOT/../shared/corpus" "$ROOT/tests/compat/cases" "$ROOT"/tests/compat/regressions/*.setplay \
  --refused-with SP1304 "$ROOT/examples/defend-opp-corner.setplay" \
  --refused-with SP1313 "$ROOT/examples/freekick-parametric.setplay" --must-write "$ROOT/examples" | tail -n 40
/usr/bin/time -f "campaign: %e s, %M KB" nice -n 5 "$BUILD/tests/compat/libsetplay_diff" --inputs "$INPUTS" \
  --generated 500 --out "$OUT/findings" "$ROOT"/examples/*.setplay "$ROOT"/tests/compat/cases/*.setplay
