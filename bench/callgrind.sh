#!/usr/bin/env bash
# Instructions per call of one component, from callgrind: the difference
# between runs of 2N and N calls cancels the recording and set-up.
#   bench/callgrind.sh BUILD_DIR/bench_latency COMPONENT [N] [--collect FUNCTION] [extra bench_latency options]
# e.g. bench/callgrind.sh build/bench/bench_latency controller 10000 --window 500
# --collect counts only inside FUNCTION and what it calls (callgrind's
# --toggle-collect, wildcards allowed), leaving out the harness's own work:
#   bench/callgrind.sh build/bench/bench_latency plant 10000 --collect 'anmpc::*Plant::step*'
# Fails (exit 1) when a run fails, an unknown component among them.
set -euo pipefail
binary=$1 component=$2 n=${3:-10000}
shift $(( $# < 3 ? $# : 3 ))
collect=()
if [[ ${1:-} == --collect ]]; then
  collect=(--toggle-collect="$2")
  shift 2
fi
count() {
  local calls=$1 out log
  shift
  out=$(mktemp) log=$(mktemp)
  if ! valgrind --tool=callgrind --callgrind-out-file="$out" "${collect[@]}" "$binary" --only "$component" --calls "$calls" "$@" >"$log" 2>&1; then
    grep -v '^==' "$log" >&2 || true
    rm -f "$out" "$log"
    return 1
  fi
  sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$log"
  rm -f "$out" "$log"
}
small=$(count "$n" "$@") || { echo "callgrind.sh: the run of '$component' failed" >&2; exit 1; }
large=$(count $((2 * n)) "$@") || { echo "callgrind.sh: the run of '$component' failed" >&2; exit 1; }
echo "$component: $(( (large - small) / n )) instructions per call"
