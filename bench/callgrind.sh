#!/usr/bin/env bash
# Instructions per call of one component, from callgrind: the difference
# between runs of 2N and N calls cancels the recording and set-up.
#   bench/callgrind.sh BUILD_DIR/bench_latency COMPONENT [N] [extra bench_latency options]
# e.g. bench/callgrind.sh build/bench/bench_latency controller 10000 --window 500
set -euo pipefail
binary=$1 component=$2 n=${3:-10000}
shift $(( $# < 3 ? $# : 3 ))
count() {
  local calls=$1 out
  shift
  out=$(mktemp)
  valgrind --tool=callgrind --callgrind-out-file="$out" "$binary" --only "$component" --calls "$calls" "$@" 2>&1 |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
  rm -f "$out"
}
small=$(count "$n" "$@")
large=$(count $((2 * n)) "$@")
echo "$component: $(( (large - small) / n )) instructions per call"
