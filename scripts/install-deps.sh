#!/usr/bin/env bash
# Installs what a fresh Debian 12 machine lacks to build and test setplaytool.
# Needs root (or sudo). Does nothing when everything is already there.
set -euo pipefail

packages=(
  g++ cmake make pkg-config python3
  libboost-dev libboost-program-options-dev libtinyxml2-dev libfmt-dev catch2
  libbenchmark-dev graphviz libxml2-utils
  libpugixml-dev  # bench/ only: a peer in the benchmarks (docs/performance.md)
  zstd  # scripts/size_table.py
  chromium
  nlohmann-json3-dev  # JSON and SARIF output
  libtomlplusplus-dev  # setplaytool.toml, the project configuration
  python3-jsonschema  # tests: SARIF output against the official schema
  python3-rfc3987  # tests: lets jsonschema check the `uri` formats of SARIF
  spin gcc  # verify: the SPIN model checker and a C compiler for pan.c
  clang  # verify: compiles pan.c about twice as fast as gcc at -O0 (cc without it)
  gcc-arm-none-eabi  # tests: the robots' reader built for a Cortex-M4
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
