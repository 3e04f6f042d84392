#!/usr/bin/env python3
"""Success rate against mean average speed of the built-in planners on the open-field test
suites, from the runs' summary.csv files, as one SVG (standard library only): builtin:reactive
with 48 slots (../builtins-open-field) and builtin:lookahead with its path model of the attitude
and the motors (this folder). Given the summary.csv of builtin:lookahead's run with its old path
model (the velocity loop alone; no longer in the tree), it draws that run as well:

    git show eda28f5:results/lookahead-open-field/summary.csv > /tmp/old-model-summary.csv
    python3 results/lookahead-loop-open-field/speed.py /tmp/old-model-summary.csv \
        > results/lookahead-loop-open-field/speed.svg

(the committed speed.svg was made so). Without the argument it draws the two runs in the tree.
"""
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
RUNS = [  # (summary file, policy prefix, label, colour)
    (os.path.join(HERE, "..", "builtins-open-field", "summary.csv"), "builtin:reactive:slots=48",
     "reactive, 48 slots (6, 8, 10 m/s)", "#1f77b4"),
]
if len(sys.argv) > 1:
    RUNS.append((sys.argv[1], "builtin:lookahead", "lookahead, old model (8-16 m/s)", "#d62728"))
RUNS.append((os.path.join(HERE, "summary.csv"), "builtin:lookahead",
             "lookahead, new model (8-17 m/s)", "#9467bd"))
PANELS = [("dodgedrone-medium", 10.0, 0.85), ("dodgedrone-hard", 8.0, 0.65)]  # suite, goal


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


W, H, PAD = 360, 260, 48
X0, X1 = 3.0, 13.0  # m/s
out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" '
       'font-size="11">' % (2 * W, H + 40)]
for p, (suite, goal_speed, goal_rate) in enumerate(PANELS):
    ox = p * W

    def sx(v):
        return ox + PAD + (v - X0) / (X1 - X0) * (W - 1.5 * PAD)

    def sy(r):
        return H - PAD + 10 - r * (H - 1.5 * PAD)

    out.append('<rect x="%.1f" y="%.1f" width="%.1f" height="%.1f" fill="#2ca02c" '
               'fill-opacity="0.12"/>' % (sx(goal_speed), sy(1), sx(X1) - sx(goal_speed),
                                          sy(goal_rate) - sy(1)))
    out.append('<text x="%.1f" y="%.1f" fill="#2ca02c">goal</text>' % (sx(goal_speed) + 4,
                                                                       sy(1) + 12))
    for r in (0, 0.25, 0.5, 0.75, 1):
        out.append('<line x1="%.1f" x2="%.1f" y1="%.1f" y2="%.1f" stroke="#ddd"/>'
                   % (sx(X0), sx(X1), sy(r), sy(r)))
        out.append('<text x="%.1f" y="%.1f" text-anchor="end">%d %%</text>'
                   % (sx(X0) - 4, sy(r) + 4, round(100 * r)))
    for v in range(int(X0), int(X1) + 1):
        out.append('<text x="%.1f" y="%.1f" text-anchor="middle">%d</text>' % (sx(v), sy(0) + 14, v))
    out.append('<text x="%.1f" y="%.1f" text-anchor="middle">mean average speed (m/s)</text>'
               % (sx((X0 + X1) / 2), sy(0) + 28))
    out.append('<text x="%.1f" y="%.1f" text-anchor="middle" font-weight="bold">%s, swept</text>'
               % (sx((X0 + X1) / 2), 14, suite))
    for path, prefix, label, colour in RUNS:
        pts = []
        for row in rows(path):
            if row["suite"] != suite or not row["policy"].startswith(prefix):
                continue
            pts.append((float(row["avg_speed_mean_mps"]), float(row["success_rate"]),
                        float(row["success_ci95_low"]), float(row["success_ci95_high"])))
        pts.sort()
        out.append('<polyline fill="none" stroke="%s" points="%s"/>'
                   % (colour, " ".join("%.1f,%.1f" % (sx(v), sy(r)) for v, r, _, _ in pts)))
        for v, r, lo, hi in pts:
            out.append('<line x1="%.1f" x2="%.1f" y1="%.1f" y2="%.1f" stroke="%s"/>'
                       % (sx(v), sx(v), sy(lo), sy(hi), colour))
            out.append('<circle cx="%.1f" cy="%.1f" r="3" fill="%s"/>' % (sx(v), sy(r), colour))
for k, (_, _, label, colour) in enumerate(RUNS):
    out.append('<circle cx="%d" cy="%d" r="4" fill="%s"/><text x="%d" y="%d">%s</text>'
               % (PAD + 220 * k, H + 26, colour, PAD + 220 * k + 8, H + 30, label))
out.append("</svg>")
print("\n".join(out))
