#!/bin/sh
# Builds the seed corpus of the fuzz targets (docs/fuzzing.md) from the
# shipped examples and the golden-test inputs:
#   OUT/sexpr/   the .setplay files as they are (fuzz_sexpr_reader, fuzz_round_trip)
#   OUT/xml/     those `setplaytool convert --to xml` accepts (fuzz_xml_reader)
#   OUT/binary/  those `setplaytool encode` accepts, plain and --strip (fuzz_binary_reader)
# Usage: make_corpus.sh SETPLAYTOOL SOURCE_DIR OUT [EXTRA_DIR...]
# EXTRA_DIRs (e.g. the shared corpus) add more .setplay files when they exist.
set -eu
if [ $# -lt 3 ]; then
  echo "usage: $0 SETPLAYTOOL SOURCE_DIR OUT [EXTRA_DIR...]" >&2
  exit 2
fi
tool=$1; src=$2; out=$3; shift 3

rm -rf "$out"
mkdir -p "$out/sexpr" "$out/xml" "$out/binary"

# One line per source: PATH and the seed's name. The conversions run in
# parallel (JOBS, default 4): hundreds of small processes.
list=$out/.sources
: >"$list"
for f in "$src"/examples/*.setplay; do echo "$f example-$(basename "$f" .setplay)" >>"$list"; done
for f in "$src"/tests/golden/*.setplay; do echo "$f golden-$(basename "$f" .setplay)" >>"$list"; done
for dir in "$@"; do
  [ -d "$dir" ] || continue
  find "$dir" -name '*.setplay' | sort | while read -r f; do
    echo "$f extra-$(basename "$(dirname "$f")")-$(basename "$f" .setplay)" >>"$list"
  done
done
n=$(wc -l <"$list")

# A sanitized tool's leak check at exit costs most of each conversion's time
# here; leaks are the unit tests' and the replays' business, not the fixture's.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
export ASAN_OPTIONS

# Inputs with errors are still good s-expression seeds; XML and binary seeds
# exist only for those the tool converts.
# shellcheck disable=SC2016
xargs -P "${JOBS:-4}" -n 2 sh -c '
  tool=$0 out=$1 f=$2 name=$3
  cp "$f" "$out/sexpr/$name.setplay"
  "$tool" convert --to xml -o "$out/xml/$name.xml" "$f" >/dev/null 2>&1 || rm -f "$out/xml/$name.xml"
  "$tool" encode -o "$out/binary/$name.spb" "$f" >/dev/null 2>&1 || rm -f "$out/binary/$name.spb"
  "$tool" encode --strip -o "$out/binary/$name-strip.spb" "$f" >/dev/null 2>&1 || rm -f "$out/binary/$name-strip.spb"
' "$tool" "$out" <"$list"
rm -f "$list"

echo "seed corpus in $out: $n sources;" \
  "$(ls "$out/sexpr" | wc -l) s-expression, $(ls "$out/xml" | wc -l) XML, $(ls "$out/binary" | wc -l) binary seeds"
