#!/usr/bin/env python3
"""Paired comparison of two runs on the same test suites (docs/experiments/README.md).

usage: paired.py A-run/episodes.csv B-run/episodes.csv [--points 10]

Episodes are paired by suite and scenario. For each suite it prints the successes of A and B and
the discordant episodes (A only / B only). Then, over all episodes, the exact two-sided sign test
on the discordant ones, and, taking the discordant counts as they are and each discordant
episode as equally likely to fall either way (no real difference), the probability that B is
more than --points points under A on a suite, and that it is on none of them.
"""
import argparse
import csv
import math


def successes(path):
    with open(path) as f:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        return {(r["suite"], r["scenario"]): int(r["success"]) for r in rows}


def binomial_tail(n, accept):
    """P(accept(x)) for x ~ Binomial(n, 1/2)."""
    return sum(math.comb(n, x) for x in range(n + 1) if accept(x)) / 2**n


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("--points", type=float, default=10.0)
    args = parser.parse_args()
    a, b = successes(args.a), successes(args.b)
    if a.keys() != b.keys():
        raise SystemExit("paired.py: the two runs hold different episodes")
    suites = sorted({suite for suite, _ in a})
    print("suite,episodes,a_successes,b_successes,a_only,b_only,p_b_more_than_points_under")
    none_under = 1.0
    a_only_all = b_only_all = 0
    for suite in suites:
        keys = [k for k in a if k[0] == suite]
        n = len(keys)
        a_only = sum(1 for k in keys if a[k] and not b[k])
        b_only = sum(1 for k in keys if b[k] and not a[k])
        d = a_only + b_only
        # B - A = (b_only - a_only) / n, with b_only ~ Binomial(d, 1/2) under no difference
        p = binomial_tail(d, lambda x: (2 * x - d) / n < -args.points / 100.0)
        none_under *= 1.0 - p
        a_only_all += a_only
        b_only_all += b_only
        print(f"{suite},{n},{sum(a[k] for k in keys)},{sum(b[k] for k in keys)},"
              f"{a_only},{b_only},{p:.3f}")
    d = a_only_all + b_only_all
    low = min(a_only_all, b_only_all)
    sign = min(1.0, 2 * binomial_tail(d, lambda x: x <= low))
    print(f"all: {len(a)} episodes, A {sum(a.values())}, B {sum(b.values())} successes; "
          f"A only {a_only_all}, B only {b_only_all}; two-sided sign test p = {sign:.2f}")
    print(f"no real difference: P(B more than {args.points:g} points under A on no suite) = "
          f"{none_under:.2f}")


if __name__ == "__main__":
    main()
