#!/usr/bin/env bash
# Builds the `fuzz` preset and runs the libFuzzer targets (docs/fuzzing.md).
#   fuzz/run_fuzzers.sh [-n RUNS] [-t SECONDS] [-p PARALLEL] [-B] [TARGET...]
#     -n RUNS      executions per target (default 1000000; -runs=N)
#     -t SECONDS   stop a target after this long even if RUNS are not done
#                  (-max_total_time; default 0: no limit)
#     -p PARALLEL  targets run at once (default 1)
#     -B           do not build (reuse build/fuzz as it is)
#     TARGET       default: all four
# Per target the work lives in build/fuzz/work/TARGET/: corpus/ (what the run
# found, kept for the next run), artifacts/ (crash-*, leak-*, timeout-*), log.
# Prints per target the executions done, exec/s and the result; exits 1 if
# any target found something.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
build=$root/build/fuzz
runs=1000000
seconds=0
parallel=1
do_build=1
while getopts "n:t:p:B" opt; do
  case $opt in
    n) runs=$OPTARG ;;
    t) seconds=$OPTARG ;;
    p) parallel=$OPTARG ;;
    B) do_build=0 ;;
    *) sed -n '2,14p' "$0" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_sexpr_reader fuzz_xml_reader fuzz_binary_reader fuzz_round_trip)

cd "$root"
if [ $do_build = 1 ]; then
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz
  cmake --build build/fuzz -j2 --target setplaytool  # makes the binary and XML seeds
fi
if [ ! -d "$build/corpus" ] || [ $do_build = 1 ]; then
  sh "$here/make_corpus.sh" "$build/cli/setplaytool" "$root" "$build/corpus" "$root/../shared/corpus"
fi

seeds_of() {
  case $1 in
    fuzz_xml_reader) echo xml ;;
    fuzz_binary_reader) echo binary ;;
    *) echo sexpr ;;
  esac
}

run_one() {
  local t=$1 work=$build/work/$1
  mkdir -p "$work/corpus" "$work/artifacts"
  local rc=0
  nice -n 10 "$build/fuzz/$t" -runs="$runs" -max_total_time="$seconds" -max_len=4096 -rss_limit_mb=2048 -timeout=10 \
    -dict="$here/setplay.dict" -artifact_prefix="$work/artifacts/" -print_final_stats=1 \
    "$work/corpus" "$build/corpus/$(seeds_of "$t")" >"$work/log" 2>&1 || rc=$?
  local executed rate
  executed=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$work/log" | tail -1)
  if [ $rc = 0 ] && [ "${executed:-0}" -lt "$runs" ]; then
    echo "$t: ${executed:-?} executions, ${rate:-?} exec/s: OK (time limit reached before $runs runs)"
  elif [ $rc = 0 ]; then
    echo "$t: ${executed:-?} executions, ${rate:-?} exec/s: OK"
  else
    echo "$t: ${executed:-?} executions, ${rate:-?} exec/s: FAILED (exit $rc); see $work/log and $work/artifacts/"
  fi
  return $rc
}

status=0
pids=()
for t in "${targets[@]}"; do
  run_one "$t" &
  pids+=($!)
  if [ ${#pids[@]} -ge "$parallel" ]; then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
exit $status
