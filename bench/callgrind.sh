#!/usr/bin/env bash
# Instructions per call of one component (loop | plant), from callgrind:
# the difference between runs of 2N and N calls cancels the set-up.
#   bench/callgrind.sh BUILD_DIR/bench_latency loop [N]
set -euo pipefail
binary=$1 component=$2 n=${3:-20000}
count() {
  local out
  out=$(mktemp)
  valgrind --tool=callgrind --callgrind-out-file="$out" "$binary" --calls "$1" "$component" 2>&1 |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
  rm -f "$out"
}
small=$(count "$n")
large=$(count $((2 * n)))
echo "$component: $(( (large - small) / n )) instructions per call"
