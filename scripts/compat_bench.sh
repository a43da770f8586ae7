#!/bin/sh
# The figures of docs/compat.md: the differential run over 10,000 generated
# playbooks (besides the examples, docs/rules.md and the corpus) and the
# mutation campaign, at nice 19. Usage: scripts/compat_bench.sh [BUILD_DIR] [INPUTS]
# BUILD_DIR defaults to build/dev and must hold setplaytool and setplay_irgen_dump
# (libsetplay_diff is built here); INPUTS (default 1000000) is the campaign's size.
set -e
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build/dev}
INPUTS=${2:-1000000}
ORACLE_SRC=$ROOT/../shared/tools/libsetplay-oracle
OUT=$BUILD/compat-bench
mkdir -p "$OUT/findings"
cmake --build "$BUILD" --target libsetplay_diff  # not part of the default build
nice -n 19 python3 "$ROOT/tests/compat/oracle_diff.py" --tool "$BUILD/cli/setplaytool" \
  --oracle-src "$ORACLE_SRC" --oracle-out "$BUILD/tests/compat/libsetplay-oracle" \
  --irgen "$BUILD/tests/support/setplay_irgen_dump" --generated 10000 --rules "$ROOT/docs/rules.md" \
  "$ROOT/examples" "$ROOT/../shared/corpus" "$ROOT/tests/compat/cases" | tail -n 40
nice -n 19 "$BUILD/tests/compat/libsetplay_diff" --inputs "$INPUTS" --generated 500 --out "$OUT/findings" \
  "$ROOT"/examples/*.setplay "$ROOT"/tests/compat/cases/*.setplay
