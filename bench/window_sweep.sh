#!/usr/bin/env bash
# How the controller's cost grows with the mode filters' window N:
# callgrind instructions per Controller::step for each N (mode_stride 1 and 7).
#   bench/window_sweep.sh BUILD_DIR/bench_latency [--mode-method exact|grid]
set -euo pipefail
binary=$1
shift
here=$(dirname "$0")
printf '%8s %14s %14s %14s\n' N "stride 1" "stride 7" "mode_filter"
for n in 50 100 200 500 1000 2000; do
  one=$("$here/callgrind.sh" "$binary" controller 5000 --window "$n" "$@" | awk '{print $2}')
  seven=$("$here/callgrind.sh" "$binary" controller 5000 --window "$n" --stride 7 "$@" | awk '{print $2}')
  filter=$("$here/callgrind.sh" "$binary" mode_filter 5000 --window "$n" "$@" | awk '{print $2}')
  printf '%8s %14s %14s %14s\n' "$n" "$one" "$seven" "$filter"
done
