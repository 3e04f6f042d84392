#!/usr/bin/env bash
# Checks that this build flies the leaderboard's policies exactly as the committed runs say: reruns
# each named policy (default: all of make.sh's) in each mode (MODES, default "swept point") on
# every test suite into a scratch folder, and compares every episodes.csv row with the committed
# one (episodes.csv holds no measured column: latency lives in latency.csv). Prints one line per
# run and exits non-zero if any row differs. Run from anywhere; uses build/bin/dodgebench (or
# $DODGEBENCH), THREADS (default 2) threads and OUT (default runs/leaderboard-check) for the runs.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
bin=${DODGEBENCH:-build/bin/dodgebench}
out=${OUT:-runs/leaderboard-check}
suites=(dodgedrone-easy dodgedrone-medium dodgedrone-hard)
for e in warehouse street forest wasteland; do for l in easy medium hard; do suites+=("$e-$l"); done; done
suite_args=()
for s in "${suites[@]}"; do suite_args+=(--suite "$s"); done
policies=("$@")
if [ ${#policies[@]} -eq 0 ]; then
  policies=(assets/policies/teacher.pt assets/policies/student.pt assets/policies/teacher-speed-limited.pt
            builtin:straight builtin:reactive builtin:reactive:slots=48)
fi
slug() { echo "$1" | tr '/:' '--'; }
status=0
for mode in ${MODES:-swept point}; do
  for p in "${policies[@]}"; do
    committed=results/leaderboard/$mode/$(slug "$p")/episodes.csv
    [ -f "$committed" ] || { echo "$mode $p: no committed run ($committed)" >&2; status=1; continue; }
    dir=$out/$mode/$(slug "$p")
    rm -rf "$dir"
    "$bin" run --policy "$p" "${suite_args[@]}" --collision "$mode" --threads "${THREADS:-2}" \
        --out "$dir" --quiet > /dev/null
    if diff <(grep -v '^#' "$committed") <(grep -v '^#' "$dir/episodes.csv") > "$dir/rows.diff"; then
      echo "$mode $p: $(grep -vc '^#' "$committed") rows, all the same"
    else
      echo "$mode $p: rows differ ($(grep -c '^>' "$dir/rows.diff") of $(grep -vc '^#' "$committed"); $dir/rows.diff)"
      status=1
    fi
  done
done
exit $status
