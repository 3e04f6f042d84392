#!/usr/bin/env bash
# Reproduces results/leaderboard/: the shipped policies and the built-in baselines on every test
# suite (open-field DodgeDrone levels and the four environments), in `swept` mode and, for
# comparison, in DodgeDrone's `point` mode; then leaderboard.csv and leaderboard.md from the
# runs' summary.csv and latency.csv files. Each policy has its own run per mode, `<mode>/<policy>/` (the policy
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
# One row per mode x policy x suite (the suites here each hold one level x environment), with the
# policy's privilege class (policy-info) and its mean latency per decision from latency.csv. A
# run made before latency.csv had feature_mean_us timed the network alone: for a policy with a
# feature stage its latency is left empty (not measured with the whole decision).
info=$(mktemp)
trap 'rm -f "$info"' EXIT
for p in "${policies[@]}"; do
  "$bin" policy-info "$p" > "$info.one"
  echo "$p,$(grep -m1 '^  privilege: ' "$info.one" | sed 's/^  privilege: //'),$(grep -c 'feature stage' "$info.one" || true)"
done > "$info"
rm -f "$info.one"
/usr/bin/python3 - "$out" "$info" "${suites[*]}" "${policies[@]}" <<'PY'
import csv, sys
out, info_file, suites, policies = sys.argv[1], sys.argv[2], sys.argv[3].split(), sys.argv[4:]
info = {}
for line in open(info_file):
    policy, privilege, stage = line.rstrip("\n").rsplit(",", 2)
    info[policy] = (privilege, stage != "0")
slug = lambda p: p.replace("/", "-").replace(":", "-")
def rows(path):
    lines = [l for l in open(path) if not l.startswith("#")]
    return list(csv.DictReader(lines))
board = []
for mode in ("swept", "point"):
    for p in policies:
        run = f"{out}/{mode}/{slug(p)}"
        latency = {}
        lat_rows = rows(f"{run}/latency.csv")
        timed = not info[p][1] or (lat_rows and "feature_mean_us" in lat_rows[0])
        for r in lat_rows:
            calls = float(r["policy_calls"])
            t = latency.setdefault(r["suite"], [0.0, 0.0, 0.0])
            t[0] += calls
            t[1] += calls * float(r["latency_mean_us"])
            t[2] += calls * float(r.get("feature_mean_us") or 0)
        for r in rows(f"{run}/summary.csv"):
            calls, total, feature = latency.get(r["suite"], [0, 0, 0])
            board.append({"mode": mode, "policy": p, "privilege": info[p][0], "suite": r["suite"],
                          "episodes": r["episodes"], "successes": r["successes"],
                          "success_rate": r["success_rate"], "ci95_low": r["success_ci95_low"],
                          "ci95_high": r["success_ci95_high"],
                          "time_to_finish_mean_s": r["time_to_finish_mean_s"],
                          "avg_speed_mean_mps": r["avg_speed_mean_mps"],
                          "min_clearance_median_m": r["min_clearance_median_m"],
                          "ends_goal": r["ends_goal"], "ends_contact": r["ends_contact"],
                          "ends_out_of_bounds": r["ends_out_of_bounds"],
                          "ends_timeout": r["ends_timeout"],
                          "latency_mean_us": f"{total / calls:.1f}" if timed and calls else "",
                          "feature_mean_us": f"{feature / calls:.1f}" if timed and calls else ""})
with open(f"{out}/leaderboard.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(board[0]), lineterminator="\n")
    w.writeheader()
    w.writerows(board)
# Markdown: one table per mode, the policies ranked within their privilege class by their
# successes over all suites; success rate [95 % interval] and mean speed per suite.
classes = ["state", "+map", "+velocities"]
with open(f"{out}/leaderboard.md", "w") as f:
    for mode in ("swept", "point"):
        f.write(f"### `{mode}` collision checking\n\n| class | rank | policy | latency_us |")
        f.write("".join(f" {s} |" for s in suites) + "\n|---|---|---|---|" + "---|" * len(suites) + "\n")
        mine = [r for r in board if r["mode"] == mode]
        for c in classes:
            ranked = sorted({r["policy"] for r in mine if r["privilege"] == c},
                            key=lambda p: (-sum(int(r["successes"]) for r in mine if r["policy"] == p),
                                           policies.index(p)))
            for rank, p in enumerate(ranked, 1):
                cells = {r["suite"]: r for r in mine if r["policy"] == p}
                lat = [r for r in mine if r["policy"] == p and r["latency_mean_us"]]
                latency = "-" if not lat else "%.0f" % (sum(float(r["latency_mean_us"]) for r in lat) / len(lat))
                f.write(f"| `{c}` | {rank} | `{p}` | {latency} |")
                for s in suites:
                    r = cells[s]
                    f.write(" %.0f %% [%.0f, %.0f], %.1f m/s |" % (100 * float(r["success_rate"]),
                            100 * float(r["ci95_low"]), 100 * float(r["ci95_high"]),
                            float(r["avg_speed_mean_mps"])))
                f.write("\n")
        f.write("\n")
    f.write("(class: what the policy reads, `state` < `+map` < `+velocities`; rank: within the class, by "
            "successes over all suites; latency_us: mean wall time per decision, feature stage included, "
            "averaged over the suites; `-`: the run timed the network alone)\n")
PY
echo "wrote $out/leaderboard.csv and $out/leaderboard.md"
