#!/bin/sh
# Runs every libFuzzer harness of BUILD (the 'fuzz' preset's folder) for SECONDS each, from a
# seed corpus made of the shipped files and the malformed inputs of the tests, plus the inputs
# of crashes found earlier (tests/fuzz/regressions/HARNESS/). A crash stops the run with the
# harness's report and leaves the input in BUILD/fuzz-findings/; add it to regressions/ with
# the fix. The seed is fixed: a run explores the same inputs in the same order, so CI meets
# nothing a longer run here did not.
#   tests/fuzz/run-fuzzers.sh build/fuzz 30
set -e
build=${1:?usage: run-fuzzers.sh BUILD SECONDS}
seconds=${2:-30}
src=$(cd "$(dirname "$0")/../.." && pwd)
data=/usr/share/doc/opencv-doc/examples/data
work="$build/fuzz-work"
findings="$build/fuzz-findings"
rm -rf "$work"
mkdir -p "$work" "$findings"
seed() {  # seed HARNESS FILES...
  h=$1
  shift
  mkdir -p "$work/$h"
  for f in "$@"; do
    [ -f "$f" ] && cp "$f" "$work/$h/$(echo "$f" | tr '/' '_')"
  done
  # Earlier findings; those that hang a third-party parser (*hang*) are replayed by the unit
  # tests instead: each leaves a thread spinning in the parser, which would slow this run.
  if [ -d "$src/tests/fuzz/regressions/$h" ]; then
    for f in "$src/tests/fuzz/regressions/$h"/*; do
      case "$f" in *hang*) ;; *) cp "$f" "$work/$h/" ;; esac
    done
  fi
}
seed fuzz_net "$src"/tests/malformed/*.inet "$src"/nets/*.inet "$src"/nets/subnets/*.inet
seed fuzz_camera "$data"/*.yml "$data"/*.xml "$src"/tests/fuzz/seeds/camera/*
seed fuzz_cloud "$src"/tests/fuzz/seeds/cloud/*
seed fuzz_urdf "$src"/nets/robots/*.urdf "$src"/nets/scenes/*.urdf
seed fuzz_remote "$src"/tests/fuzz/seeds/remote/*.bin
seed fuzz_bag "$src"/tests/fuzz/seeds/bag/*.bag
status=0
for h in fuzz_net fuzz_camera fuzz_cloud fuzz_urdf fuzz_remote fuzz_bag; do
  exe="$build/bin/$h"
  [ -x "$exe" ] || { echo "run-fuzzers: $exe not built"; status=1; continue; }
  echo "== $h: $seconds s from $(ls "$work/$h" | wc -l) seeds"
  # -rss_limit_mb: a reader that needs more than 2 GiB for a small input is a finding too.
  if ! ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1 \
      "$exe" "$work/$h" -seed=1 -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -artifact_prefix="$findings/$h-" -print_final_stats=1 > "$work/$h.log" 2>&1; then
    echo "run-fuzzers: $h found a problem; its input is in $findings:"
    tail -60 "$work/$h.log"
    status=1
  else
    grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$work/$h.log" | sed "s/^/  /"
  fi
done
exit $status
