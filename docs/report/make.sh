#!/usr/bin/env bash
# The README's pictures of `dodgebench report`, made from a real run:
#   docs/report/make.sh      (about a minute on 2 cores; needs ./setup.sh to have run)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
run=build/docs-report/run
report=build/docs-report/report
rm -rf build/docs-report
build/bin/dodgebench run --policy builtin:reactive --policy builtin:straight \
    --policy assets/policies/teacher.pt --suite dodgedrone-medium --record --quiet --out "$run"
build/bin/dodgebench report "$run" --out "$report" --max-recordings 30 --png --png-episodes 3
shot() { node web/tools/screenshot.mjs "$report" "$@"; }
shot docs/report/leaderboard.png --select '#overview' --height 900
shot docs/report/replay.png --select '.replay' --episode 0 --time contact  # builtin:reactive, scenario 0: a contact
shot docs/report/views.png --select '.views' --episode 2
cp "$report/png/top-2.png" docs/report/top-view-matplotlib.png
cp "$report/png/success.png" docs/report/success-matplotlib.png
