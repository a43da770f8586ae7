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

n=0
add() {  # add FILE PREFIX
  name="$2-$(basename "$1" .setplay)"
  cp "$1" "$out/sexpr/$name.setplay"
  # Inputs with errors are still good s-expression seeds; XML and binary
  # seeds exist only for those the tool converts.
  "$tool" convert --to xml -o "$out/xml/$name.xml" "$1" >/dev/null 2>&1 || rm -f "$out/xml/$name.xml"
  "$tool" encode -o "$out/binary/$name.spb" "$1" >/dev/null 2>&1 || rm -f "$out/binary/$name.spb"
  "$tool" encode --strip -o "$out/binary/$name-strip.spb" "$1" >/dev/null 2>&1 || rm -f "$out/binary/$name-strip.spb"
  n=$((n + 1))
}

for f in "$src"/examples/*.setplay; do add "$f" example; done
for f in "$src"/tests/golden/*.setplay; do add "$f" golden; done
for dir in "$@"; do
  [ -d "$dir" ] || continue
  for f in $(find "$dir" -name '*.setplay' | sort); do add "$f" "extra-$(basename "$(dirname "$f")")"; done
done

echo "seed corpus in $out: $n sources;" \
  "$(ls "$out/sexpr" | wc -l) s-expression, $(ls "$out/xml" | wc -l) XML, $(ls "$out/binary" | wc -l) binary seeds"
