#!/usr/bin/env bash
# Regenerates the pictures in docs/pictures/ from two examples, and the
# Chromium screenshots of three (NAME-after.png; the NAME-before.png beside
# them are the drawings before issue 19, kept as they were).
#   scripts/gen_pictures.sh [path/to/setplaytool]
set -euo pipefail
cd "$(dirname "$0")/.."
tool=${1:-build/release/cli/setplaytool}
for name in fig10-simpleCorner playon-one-two; do
  "$tool" graph "examples/$name.setplay" --render svg -o "docs/pictures/$name-graph.svg"
  "$tool" render "examples/$name.setplay" -o "docs/pictures/$name-field.svg"
done
if command -v chromium > /dev/null; then
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  for name in corner-short defend-opp-corner freekick-parametric; do
    "$tool" render "examples/$name.setplay" -o "$tmp/$name.svg"
    chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir="$tmp/profile" \
      --window-size=860,1300 --virtual-time-budget=3000 --screenshot="docs/pictures/$name-after.png" \
      "file://$tmp/$name.svg" 2> /dev/null
  done
fi
