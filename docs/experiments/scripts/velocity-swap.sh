#!/usr/bin/env bash
# Does the velocity estimate limit the student? The shipped teacher fed estimated obstacle
# velocities (as its student sees them) and the shipped student fed the true ones (privileged),
# on every test suite, swept. Each is the shipped archive with only its metadata's
# candidate_clearance.obstacle_velocities changed (and " [diagnostic: ...]" added to its name):
# the networks are the same bytes. Writes those archives and their runs,
# runs/experiments/velocity-swap/<teacher-estimated|student-true>{.pt,-run/}.
# Run from anywhere; uses build/bin/dodgebench (or $DODGEBENCH) and python3.
set -euo pipefail
{
cd "$(dirname "${BASH_SOURCE[0]}")/../../.."
bin=${DODGEBENCH:-build/bin/dodgebench}
out=runs/experiments/velocity-swap
swap() {  # archive, new obstacle_velocities (JSON), label, output archive
  python3 - "$@" <<'PY'
import json, sys, zipfile
src, value, label, dst = sys.argv[1], json.loads(sys.argv[2]), sys.argv[3], sys.argv[4]
with zipfile.ZipFile(src) as z, zipfile.ZipFile(dst, "w", zipfile.ZIP_STORED) as o:
    for info in z.infolist():
        data = z.read(info.filename)
        if info.filename.endswith("extra/dodgebench.json"):
            m = json.loads(data)
            for c in m["observation"]:
                if c["component"] == "candidate_clearance":
                    c["obstacle_velocities"] = value
                    if value is True:
                        c.pop("velocity_interval", None)
            m["name"] += " [diagnostic: " + label + "]"
            data = json.dumps(m).encode()
        o.writestr(info.filename, data)
PY
}
mkdir -p "$out"
swap assets/policies/teacher.pt '"estimated"' "estimated obstacle velocities" "$out/teacher-estimated.pt"
swap assets/policies/student.pt 'true' "true obstacle velocities" "$out/student-true.pt"
suites=(dodgedrone-easy dodgedrone-medium dodgedrone-hard)
for e in warehouse street forest wasteland; do for l in easy medium hard; do suites+=("$e-$l"); done; done
args=()
for s in "${suites[@]}"; do args+=(--suite "$s"); done
for p in teacher-estimated student-true; do
  echo "$p" >&2
  rm -rf "$out/$p-run"
  "$bin" run --policy "$out/$p.pt" "${args[@]}" --collision swept --threads "${THREADS:-2}" \
      --out "$out/$p-run" --quiet > /dev/null
done
exit
}
