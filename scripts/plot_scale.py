#!/usr/bin/env python3
"""Plots bench_scale's cost curve (docs/scale.md) as an SVG, from its JSON output:

    build/release/tests/bench/bench_scale --benchmark_repetitions=3 \
        --benchmark_report_aggregates_only=true --benchmark_format=json > scale.json
    python3 scripts/plot_scale.py scale.json docs/images/scale/cost_curve.svg
"""
import json
import math
import sys


def medians(path):
    out = {}
    for b in json.load(open(path))["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        name = b["run_name"].split("/")
        out.setdefault(name[0], {})[int(name[1]) if len(name) > 1 and name[1].isdigit() else 0] = b
    return out


def main(source, target):
    m = medians(source)
    series = [("shortlist (VLAD + exact search)", "BM_Shortlist", "#1f77b4"),
              ("whole query (shortlist + compare K = 32 + decide)", "BM_QueryAtScale", "#d62728")]
    w, h, left, top, pw, ph = 720, 420, 80, 30, 560, 320
    xs = [1000, 10000, 100000]
    lo, hi = 0.1, 1000.0  # ms, log scale

    def x(n):
        return left + (math.log10(n) - 3) / 2 * pw

    def y(ms):
        return top + ph - (math.log10(ms) - math.log10(lo)) / (math.log10(hi) - math.log10(lo)) * ph

    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">',
           f'<rect x="0" y="0" width="{w}" height="{h}" fill="white"/>',
           f'<rect x="{left}" y="{top}" width="{pw}" height="{ph}" fill="none" stroke="black"/>']
    for n in xs:
        svg.append(f'<text x="{x(n)}" y="{top + ph + 18}" text-anchor="middle">{n:,}</text>')
    for ms in [0.1, 1, 10, 100, 1000]:
        svg.append(f'<line x1="{left}" y1="{y(ms)}" x2="{left + pw}" y2="{y(ms)}" stroke="#ddd"/>')
        svg.append(f'<text x="{left - 8}" y="{y(ms) + 4}" text-anchor="end">{ms:g} ms</text>')
    for target_ms, label in [(50, "target at 10k"), (200, "target at 100k")]:
        svg.append(f'<line x1="{left}" y1="{y(target_ms)}" x2="{left + pw}" y2="{y(target_ms)}" stroke="#999" stroke-dasharray="4,4"/>')
        svg.append(f'<text x="{left + pw - 4}" y="{y(target_ms) - 4}" text-anchor="end" fill="#666">{label}: {target_ms} ms</text>')
    for i, (label, key, colour) in enumerate(series):
        points = [(n, m[key][n]["real_time"]) for n in xs if key in m and n in m[key]]
        path = " ".join(f"{x(n):.1f},{y(t):.1f}" for n, t in points)
        svg.append(f'<polyline points="{path}" fill="none" stroke="{colour}" stroke-width="2"/>')
        for n, t in points:
            svg.append(f'<circle cx="{x(n):.1f}" cy="{y(t):.1f}" r="3" fill="{colour}"/>')
            svg.append(f'<text x="{x(n) + 6:.1f}" y="{y(t) - 6:.1f}" fill="{colour}">{t:.1f}</text>')
        svg.append(f'<text x="{left + 10}" y="{top + 18 + 16 * i}" fill="{colour}">{label}</text>')
    svg.append(f'<text x="{left + pw / 2}" y="{h - 6}" text-anchor="middle">references in the database (bench_scale, 2 cores, medians)</text>')
    svg.append("</svg>")
    open(target, "w").write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
