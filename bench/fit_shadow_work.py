#!/usr/bin/env python3
"""Fits the shadow term of the work model (engine/accuracy/configuration.h: kShadowTexel,
kShadowTriangle, kShadowLookup, kShadowTap) to glint_shadow_bench's medians, and prints the
cost table of docs/shadow-speed.md.

Each benchmark draws a shadowed frame and its shadowless peer in the same iterations, so the
machine's speed cancels: the peer's modelled work (--quality auto's weights: one unit per Phong
pixel-light, 0.5 per covered pixel, 30 per triangle, more below 4000-pixel triangles; see
engine/accuracy/auto_quality.cpp) divided into its median time gives the unit's milliseconds in
that run, and the shadowed frame's extra time in those units is fitted by least squares on
relative residuals as
    extra = layers * (texel * res^2 + triangle * triangles) + casting * covered * (lookup + tap * taps)
with taps 1 (none), 9 (pcf), 16 (smooth).

usage: build/bench/glint_shadow_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \\
           --benchmark_out=shadow.json --benchmark_out_format=json
       bench/fit_shadow_work.py shadow.json
"""
import json
import math
import re
import sys

TAPS = {0: 1, 1: 9, 2: 16}
FILTERS = {0: "none", 1: "pcf", 2: "smooth"}


def peer_work(lights, covered, triangles):
    return lights * covered + 0.5 * covered + 30.0 * triangles * max(1.0, math.sqrt(triangles / 4000.0))


def solve(a, b):
    """Gaussian elimination with partial pivoting (a: n x n, b: n)."""
    n = len(b)
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(m[r][c]))
        m[c], m[p] = m[p], m[c]
        for r in range(n):
            if r != c and m[c][c] != 0:
                f = m[r][c] / m[c][c]
                m[r] = [x - f * y for x, y in zip(m[r], m[c])]
    return [m[i][n] / m[i][i] for i in range(n)]


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    data = json.load(open(sys.argv[1]))
    rows = []
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        args = dict((k, int(v)) for k, v in re.findall(r"(\w+):(\d+)", b["run_name"]))
        taps = TAPS[args["filter"]]
        unit_ms = b["peer_ms"] / peer_work(b["casting"], b["covered"], b["triangles"])
        extra = (b["shadow_ms"] - b["peer_ms"]) / unit_ms
        features = [b["layers"] * args["res"] ** 2, b["layers"] * b["triangles"], b["casting"] * b["covered"],
                    b["casting"] * b["covered"] * taps]
        rows.append((b, args, features, extra))
    # Relative residuals: every configuration counts alike, however large its frame.
    ata = [[sum(r[2][i] * r[2][j] / r[3] ** 2 for r in rows) for j in range(4)] for i in range(4)]
    atb = [sum(r[2][i] / r[3] for r in rows) for i in range(4)]
    w = solve(ata, atb)
    print("| light | map | filter | triangles | shadowed ms | peer ms | ratio | extra (units) | fitted |")
    print("|---|---|---|---|---|---|---|---|---|")
    for b, args, f, extra in rows:
        fit = sum(x * y for x, y in zip(w, f))
        print(f"| {b['label']} | {args['res']} | {FILTERS[args['filter']]} | {int(b['triangles'])} | "
              f"{b['shadow_ms']:.1f} | {b['peer_ms']:.1f} | {b['ratio']:.2f} | {extra:.3g} | {fit:.3g} |")
    print(f"\ninline constexpr double kShadowTexel = {w[0]:.3g}, kShadowTriangle = {w[1]:.3g}, "
          f"kShadowLookup = {w[2]:.3g}, kShadowTap = {w[3]:.3g};")


if __name__ == "__main__":
    main()
