#!/usr/bin/env bash
# Checks that a policy's reported latency is what its decisions cost: for each POLICY, the wall
# time of `dodgebench run --threads 1` on SUITE minus that of builtin:straight on the same
# scenarios, divided by the policy's steps, against the mean latency per decision that the run's
# latency.csv reports (weighted by calls). Work the evaluator does for the policy outside its
# timed decision would show as a per-step excess. The difference also holds the per-step cost of
# sensing, physics and contact beyond straight's, so on an idle machine the two agree within a
# few tens of percent; the check fails beyond TOLERANCE (default 0.25).
#   benchmark/tools/latency_check.sh [--suite SUITE] POLICY...
# Uses build/bin/dodgebench (or $DODGEBENCH); writes its runs under runs/latency-check/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
bin=${DODGEBENCH:-build/bin/dodgebench}
suite=dodgedrone-medium
if [ "${1:-}" = "--suite" ]; then suite=$2; shift 2; fi
[ $# -gt 0 ] || { echo "usage: $0 [--suite SUITE] POLICY..." >&2; exit 2; }
out=runs/latency-check
timed_run() {  # POLICY DIR -> prints seconds
  rm -rf "$2"
  local t0 t1
  t0=$(date +%s%N)
  "$bin" run --policy "$1" --suite "$suite" --threads 1 --out "$2" --quiet > /dev/null
  t1=$(date +%s%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", (b - a) / 1e9 }'
}
steps() { grep -v '^#' "$1/episodes.csv" | awk -F, 'NR > 1 { n += $(NF - 1) } END { print n }'; }
base=$(timed_run builtin:straight "$out/straight")
base_steps=$(steps "$out/straight")
status=0
for p in "$@"; do
  dir=$out/$(echo "$p" | tr '/:' '--')
  wall=$(timed_run "$p" "$dir")
  n=$(steps "$dir")
  reported=$(grep -v '^#' "$dir/latency.csv" |
             awk -F, 'NR > 1 { c += $5; l += $5 * $6; f += $5 * $9 } END { printf "%.3f %.3f", l / c, f / c }')
  read -r latency feature <<< "$reported"
  per_step=$(awk -v w="$wall" -v b="$base" -v n="$n" 'BEGIN { printf "%.1f", (w - b) * 1e6 / n }')
  ratio=$(awk -v s="$per_step" -v l="$latency" 'BEGIN { printf "%.3f", s / l }')
  verdict=$(echo "$ratio" | awk -v t="${TOLERANCE:-0.25}" '{ print ($1 >= 1 - t && $1 <= 1 + t) ? "agree" : "DISAGREE" }')
  printf '%s on %s: %s s for %s steps, builtin:straight %s s for %s; excess %s us a step, reported latency %s us (feature stage %s us): ratio %s, %s\n' \
      "$p" "$suite" "$wall" "$n" "$base" "$base_steps" "$per_step" "$latency" "$feature" "$ratio" "$verdict"
  [ "$verdict" = agree ] || status=1
done
exit $status
