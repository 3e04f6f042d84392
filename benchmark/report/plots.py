#!/usr/bin/python3
"""PNG charts of a dodgebench report, for papers and READMEs (matplotlib, no browser).

    /usr/bin/python3 plots.py REPORT_DIR [--episodes N]

Reads REPORT_DIR/data/results.js and episode-*.js (written by `dodgebench report`) and writes
REPORT_DIR/png/: success.png (success rate with its 95 % interval), times.png and speeds.png
(distributions), clearance.png (histogram of the minimum clearance), and top-<k>.png (the top
view of recorded episode k: obstacles where they were as the drone passed, path coloured by
speed, contact circled). `dodgebench report --png` writes this script and runs it; edit a copy
to restyle a figure.
"""
import argparse
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402


def load_js(path):
    """The JSON value assigned in a data/*.js file (`window.X = {...};` or `window.X[k] = {...};`)."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    body = text[text.rindex("] = ") + 4:] if "DODGE_EPISODES[" in text else text[text.index(" = ") + 3:]
    return json.loads(body.strip().rstrip(";"))


def rows_of(table):
    return [dict(zip(table["columns"], r)) for r in table["rows"]]


def label(r):
    return f"{r['policy']} · {r['suite']}"


def success_chart(board, out):
    rows = [r for r in board if r.get("success_rate") is not None]
    if not rows:
        return None
    fig, ax = plt.subplots(figsize=(8, 0.6 + 0.32 * len(rows)))
    ys = range(len(rows))
    rate = [100 * r["success_rate"] for r in rows]
    # Clamped at 0: the Wilson bound of 0 successes is 0 up to rounding (3e-18).
    lo = [max(0.0, 100 * (r["success_rate"] - r["success_ci95_low"])) for r in rows]
    hi = [max(0.0, 100 * (r["success_ci95_high"] - r["success_rate"])) for r in rows]
    ax.barh(ys, rate, color="#9ecae1")
    ax.errorbar(rate, ys, xerr=[lo, hi], fmt="o", color="black", capsize=3, markersize=3)
    ax.set_yticks(list(ys), [label(r) + (f" {r['level']}/{r['environment']}" if r.get("level") not in (None, "-") and r["level"] not in r["suite"] else "") for r in rows])
    ax.invert_yaxis()
    ax.set_xlim(0, 100)
    ax.set_xlabel("success (%), 95 % Wilson interval")
    ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=150, bbox_inches="tight")
    plt.close(fig)
    return out


def distribution(episodes, column, xlabel, out, only_success=False):
    groups = {}
    for e in episodes:
        if only_success and e.get("success") != 1:
            continue
        if isinstance(e.get(column), (int, float)):
            groups.setdefault(label(e), []).append(e[column])
    if not groups:
        return None
    names = list(groups)
    fig, ax = plt.subplots(figsize=(8, 0.6 + 0.36 * len(names)))
    ax.boxplot([groups[n] for n in names], vert=False, labels=names)
    ax.invert_yaxis()
    ax.set_xlabel(xlabel)
    ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=150, bbox_inches="tight")
    plt.close(fig)
    return out


def clearance(episodes, out):
    groups = {}
    for e in episodes:
        if isinstance(e.get("min_clearance_m"), (int, float)):
            groups.setdefault(e["policy"], []).append(e["min_clearance_m"])
    if not groups:
        return None
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for name, values in groups.items():
        ax.hist(values, bins=30, alpha=0.55, label=name)
    ax.axvline(0, color="red", linewidth=1)
    ax.set_xlabel("minimum clearance over the episode (m; below 0 is contact)")
    ax.set_ylabel("episodes")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=150, bbox_inches="tight")
    plt.close(fig)
    return out


def top_view(ep, title, out):
    fig, ax = plt.subplots(figsize=(12, 4.2))
    xs, ys = ep["px"], ep["py"]
    scene = ep.get("scene")
    if scene:
        polys, colors = [], []
        hit = ep["contact"]["object"] if ep.get("contact") else None
        for o in scene["objects"]:
            if "top_c" in o:  # a sphere: its outline is a circle
                cx, cy = o["top_c"]
                polys.append([(cx + o["r"] * math.cos(a), cy + o["r"] * math.sin(a)) for a in (2 * math.pi * i / 48 for i in range(48))])
            elif len(o["top"]) >= 3:
                polys.append(o["top"])
            else:
                continue
            colors.append("#ff9896" if o["id"] == hit else "#eef0e8" if o["flat"] else "#b8b2a6" if o["env"] else "#9aa3b0" if o["static"] else "#c5b0d5")
        ax.add_collection(PolyCollection(polys, facecolors=colors, edgecolors="#5a6474", linewidths=0.3))
        ax.axvline(scene["goal_x"], color="#2ca02c", linestyle="--", linewidth=1)
    pts = list(zip(xs, ys))
    segs = [[pts[k - 1], pts[k]] for k in range(1, len(pts))]
    lc = LineCollection(segs, array=ep["speed"][1:], cmap="viridis", linewidths=2)
    ax.add_collection(lc)
    fig.colorbar(lc, ax=ax, label="speed (m/s)", pad=0.01, shrink=0.8)
    ax.plot(xs[0], ys[0], "ko", markersize=4)
    if ep.get("contact") and ep["contact"]["point"][0] is not None:
        p = ep["contact"]["point"]
        ax.plot(p[0], p[1], "o", markersize=12, markerfacecolor="none", markeredgecolor="#d62728", markeredgewidth=2)
    ax.set_xlim(min(xs) - 3, max(max(xs) + 3, scene["goal_x"] + 2 if scene else 0))
    ax.set_ylim(min(ys) - 6, max(ys) + 6)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=150, bbox_inches="tight")
    plt.close(fig)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("report_dir")
    ap.add_argument("--episodes", type=int, default=6, help="top views of the first N recordings")
    a = ap.parse_args()
    data = load_js(os.path.join(a.report_dir, "data", "results.js"))
    board, episodes = rows_of(data["summary"]), rows_of(data["episodes"])
    out = os.path.join(a.report_dir, "png")
    os.makedirs(out, exist_ok=True)
    made = [
        success_chart(board, os.path.join(out, "success.png")),
        distribution(episodes, "time_to_finish_s", "time to finish, successful episodes (s)", os.path.join(out, "times.png"), True),
        distribution(episodes, "avg_speed_mps", "average speed (m/s)", os.path.join(out, "speeds.png")),
        clearance(episodes, os.path.join(out, "clearance.png")),
    ]
    for rec in data["recordings"][: a.episodes]:
        ep = load_js(os.path.join(a.report_dir, rec["file"]))
        e = episodes[rec["row"]]
        title = f"{e['policy']} · {e['suite']} · scenario {e['scenario_index']} · episode {e['episode']}: {e['end_reason']}"
        made.append(top_view(ep, title, os.path.join(out, f"top-{rec['index']}.png")))
    for m in made:
        if m:
            print(m)
    return 0


if __name__ == "__main__":
    sys.exit(main())
