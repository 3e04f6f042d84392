#!/usr/bin/env bash
# Makes docs/pictures/compare-modes.png, the README's mode comparison: the share of true contacts
# that the point, body and swept checks detect, from `dodgebench compare-modes` (its default
# 1000 passes per row, a second on one core), drawn by matplotlib (Debian's python3-matplotlib).
# Run from anywhere; uses build/bin/dodgebench (or $DODGEBENCH).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
bin=${DODGEBENCH:-build/bin/dodgebench}
table=$("$bin" compare-modes)
/usr/bin/python3 - docs/pictures/compare-modes.png <<PY
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

rows = []
for line in """$table""".splitlines():
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if len(cells) == 7 and cells[0].replace(".", "").isdigit():
        rows.append([float(cells[0]), float(cells[1])] + [float(c.rstrip(" %")) for c in cells[3:6]])
if not rows:
    sys.exit("compare-modes printed no table rows")
radii = sorted({r[1] for r in rows})
fig, axes = plt.subplots(1, len(radii), figsize=(11, 3.2), sharey=True)
styles = {"point": ("#d62728", "o"), "body": ("#ff7f0e", "s"), "swept": ("#2ca02c", "^")}
for ax, radius in zip(axes, radii):
    sel = sorted((r for r in rows if r[1] == radius), key=lambda r: r[0])
    speeds = [r[0] for r in sel]
    for i, mode in enumerate(("point", "body", "swept")):
        colour, marker = styles[mode]
        ax.plot(speeds, [r[2 + i] for r in sel], color=colour, marker=marker, label=mode)
    ax.set_title(f"sphere radius {radius:g} m")
    ax.set_xlabel("speed (m/s)")
    ax.set_ylim(0, 105)
    ax.grid(alpha=0.3)
axes[0].set_ylabel("true contacts detected (%)")
axes[-1].legend(loc="lower left")
fig.tight_layout()
fig.savefig(sys.argv[1], dpi=110)
print("wrote", sys.argv[1])
PY
