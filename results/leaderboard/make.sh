#!/usr/bin/env bash
# Reproduces results/leaderboard/: the shipped policies and the built-in baselines on every test
# suite (open-field DodgeDrone levels and the four environments), in `swept` mode and, for
# comparison, in DodgeDrone's `point` mode; then leaderboard.csv and leaderboard.md from the
# runs' summary.csv files. Each policy has its own run per mode, `<mode>/<policy>/` (the policy
# with / and : as -): `make.sh` runs those that are missing, `make.sh POLICY...` reruns those
# policies' (after retraining one). Run from anywhere; uses build/bin/dodgebench (or $DODGEBENCH).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
bin=${DODGEBENCH:-build/bin/dodgebench}
out=results/leaderboard
suites=(dodgedrone-easy dodgedrone-medium dodgedrone-hard)
for e in warehouse street forest wasteland; do for l in easy medium hard; do suites+=("$e-$l"); done; done
policies=(assets/policies/teacher.pt assets/policies/student.pt assets/policies/teacher-speed-limited.pt
          builtin:straight builtin:reactive builtin:reactive:slots=48)
redo=("$@")
for r in "${redo[@]}"; do
  [[ " ${policies[*]} " == *" $r "* ]] || { echo "make.sh: '$r' is not one of: ${policies[*]}" >&2; exit 2; }
done
slug() { echo "$1" | tr '/:' '--'; }
suite_args=()
for s in "${suites[@]}"; do suite_args+=(--suite "$s"); done
for mode in swept point; do
  for p in "${policies[@]}"; do
    dir="$out/$mode/$(slug "$p")"
    if [[ " ${redo[*]} " == *" $p "* ]]; then rm -rf "$dir"; fi
    [ -f "$dir/summary.csv" ] && continue
    rm -rf "$dir"
    echo "$mode: $p" >&2
    "$bin" run --policy "$p" "${suite_args[@]}" --collision "$mode" --threads "${THREADS:-2}" \
        --out "$dir" --quiet
  done
done
# One row per mode x policy x suite (the suites here each hold one level x environment).
{
  echo "mode,policy,suite,episodes,successes,success_rate,ci95_low,ci95_high,time_to_finish_mean_s,avg_speed_mean_mps,min_clearance_median_m,ends_goal,ends_contact,ends_out_of_bounds,ends_timeout"
  for mode in swept point; do
    for p in "${policies[@]}"; do
      grep -v '^#' "$out/$mode/$(slug "$p")/summary.csv" | awk -F, -v m="$mode" 'NR > 1 {
        print m "," $1 "," $2 "," $5 "," $6 "," $7 "," $8 "," $9 "," $10 "," $12 "," $14 "," $15 "," $16 "," $17 "," $18 }'
    done
  done
} > "$out/leaderboard.csv"
# Markdown: success rate [95 % interval] and mean speed, one table per mode.
awk -F, -v suites="${suites[*]}" '
  BEGIN { n = split(suites, S, " ") }
  NR > 1 { key = $1 SUBSEP $2 SUBSEP $3; cell[key] = sprintf("%.0f %% [%.0f, %.0f], %.1f m/s", 100 * $6, 100 * $7, 100 * $8, $10);
           if (!($1 SUBSEP $2 in seen)) { seen[$1 SUBSEP $2] = 1; order[$1] = order[$1] "\t" $2 } }
  END {
    for (mi = 1; mi <= 2; ++mi) {
      m = (mi == 1) ? "swept" : "point"
      printf "### `%s` collision checking\n\n| policy |", m
      for (i = 1; i <= n; ++i) printf " %s |", S[i]
      printf "\n|---|"; for (i = 1; i <= n; ++i) printf "---|"; printf "\n"
      np = split(substr(order[m], 2), P, "\t")
      for (j = 1; j <= np; ++j) {
        printf "| `%s` |", P[j]
        for (i = 1; i <= n; ++i) printf " %s |", cell[m SUBSEP P[j] SUBSEP S[i]]
        printf "\n"
      }
      printf "\n"
    }
  }' "$out/leaderboard.csv" > "$out/leaderboard.md"
echo "wrote $out/leaderboard.csv and $out/leaderboard.md"
