#!/usr/bin/env bash
# Short teacher runs that compare what limits the teacher (README "dodgebench train"):
# 3 M steps each on the easy level, about 6 min each on 2 cores. The archives (*.pt) are not
# committed: the runs (*-run/), curves and logs are.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
bin=../../../build/bin/dodgebench
for name in baseline low-noise low-noise-safety; do
  "$bin" train teacher --config "$name.yaml" --out "$name.pt" --curve "$name-curve.csv" \
      2> "$name.log"
  "$bin" run --policy "$name.pt" --suite dodgedrone-easy --quiet --out "$name-run" > /dev/null
  grep -v '^#' "$name-run/summary.csv" | cut -d, -f1-9 | tail -1
done
