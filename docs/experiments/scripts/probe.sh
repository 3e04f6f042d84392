#!/usr/bin/env bash
# Does a trained policy avoid obstacles, or only react to them? (docs/experiments/README.md,
# diagnostics)
#   probe.sh POLICY.pt NAME      writes runs/experiments/NAME/
# 1. Flies the first 8 dodgedrone-easy test scenarios as they are and with every obstacle
#    removed (one 0.1 m sphere left in a far corner: a scenario needs an obstacle), and writes
#    NAME/deviation.csv: how far apart the two paths are at the moment the first one ends.
# 2. Flies one 0.7 m sphere in an empty field, 6 m ahead of the start at five placements, with
#    the policy and builtin:reactive, and writes NAME/one-sphere.csv: where each is when it
#    passes x = 6 m and how the episode ended.
# The recordings it flies are removed at the end (about 200 MB); the two CSV files stay.
# Run from anywhere (POLICY relative to the working directory); uses build/bin/dodgebench (or
# $DODGEBENCH) and python3.
set -euo pipefail
[ $# -eq 2 ] && [[ "$2" != */* ]] || { echo "usage: probe.sh POLICY.pt NAME" >&2; exit 2; }
policy=$(realpath "$1")
cd "$(dirname "${BASH_SOURCE[0]}")/../../.."
bin=${DODGEBENCH:-build/bin/dodgebench}
out=runs/experiments/$2
rm -rf "$out" && mkdir -p "$out"
"$bin" run --policy "$policy" --suite dodgedrone-easy --record --quiet --threads 1 \
    --out "$out/with" > /dev/null
python3 - "$out" <<'PY'
import glob, os, sys
out = sys.argv[1]
os.makedirs(f"{out}/empty", exist_ok=True)
os.makedirs(f"{out}/one", exist_ok=True)
for f in [f"{out}/with/scenarios/dodgedrone-easy/{i}.yaml" for i in range(8)]:
    text = open(f).read()
    head = text[:text.index("obstacles:")]
    open(f"{out}/empty/{os.path.basename(f)}", "w").write(head + """obstacles:
  - id: "far"
    shape: {type: sphere, radius: 0.1}
    pose: {position: [64, 9.5, 9.5]}
    motion: {type: static}
""")
    one_head = head
for name, y, z in [("right", -1, 1), ("left", 1, 1), ("above", 0, 2), ("below", 0, 0.2), ("ahead", 0, 1)]:
    head = one_head.split("\n", 2)
    open(f"{out}/one/{name}.yaml", "w").write(one_head.replace(head[1], f'name: "one-sphere-{name}"') + f"""obstacles:
  - id: "ball"
    shape: {{type: sphere, radius: 0.7}}
    pose: {{position: [6, {y}, {z}]}}
    motion: {{type: static}}
""")
PY
"$bin" run --policy "$policy" --scenarios "$out/empty" --record --quiet --threads 1 \
    --out "$out/without" > /dev/null
"$bin" run --policy "$policy" --policy builtin:reactive --scenarios "$out/one" --record --quiet \
    --threads 1 --out "$out/one-run" > /dev/null
python3 - "$out" <<'PY'
import csv, glob, os, sys
out = sys.argv[1]
def path(f):
    return [(float(r["t"]), float(r["px"]), float(r["py"]), float(r["pz"])) for r in csv.DictReader(open(f))]
def rows(d):
    return [r for r in csv.DictReader(l for l in open(f"{d}/episodes.csv") if not l.startswith("#"))]
with open(f"{out}/deviation.csv", "w") as w:
    w.write("scenario,end_with_obstacles,t_s,x_m,deviation_m\n")
    ends = {r["scenario_index"]: r["end_reason"] for r in rows(f"{out}/with")}
    for i in map(str, range(8)):
        f = glob.glob(f"{out}/with/recordings/*/*/{i}_0.csv")[0]
        a = path(f)
        b = path(glob.glob(f"{out}/without/recordings/*/*/{os.path.basename(f)}")[0])
        k = min(len(a), len(b)) - 1
        d = sum((a[k][j] - b[k][j]) ** 2 for j in (1, 2, 3)) ** 0.5
        w.write(f"{i},{ends[i]},{a[k][0]:.2f},{a[k][1]:.2f},{d:.2f}\n")
with open(f"{out}/one-sphere.csv", "w") as w:
    w.write("policy,sphere,y_at_6m,z_at_6m,end\n")
    for r in rows(f"{out}/one-run"):
        pol = r["policy"]
        folder = [g for g in glob.glob(f"{out}/one-run/recordings/*") if os.path.basename(g).endswith(os.path.basename(pol).replace(":", "_"))][0]
        rec = path(glob.glob(f"{folder}/*/{r['scenario_index']}_0.csv")[0])
        k = next((i for i, p in enumerate(rec) if p[1] >= 6.0), len(rec) - 1)
        w.write(f"{os.path.basename(pol)},{r['scenario'].replace('one-sphere-', '')},{rec[k][2]:.2f},{rec[k][3]:.2f},{r['end_reason']}\n")
PY
rm -rf "$out/with" "$out/without" "$out/one-run" "$out/empty" "$out/one"  # 200 MB of recordings
cat "$out/deviation.csv" "$out/one-sphere.csv"
