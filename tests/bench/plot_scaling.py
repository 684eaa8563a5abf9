#!/usr/bin/env python3
"""The README's scaling picture: total time against the number of points, one line per method, from the Markdown
table that `arsurf_bench --clouds model:SPEC,... --markdown FILE` writes. Standard library only; writes an SVG.

    tests/bench/plot_scaling.py TABLE.md screenshots/scaling.svg
"""
import math
import re
import sys

ROW = re.compile(r"^\| [^|]*\((\d+) points, unorganized\) \| ([^|]+) \| [^|]* \| ([\d.]+) \|")
COLOURS = ["#d1495b", "#00798c", "#edae49", "#30638e", "#66a182"]


def read(path):
    series = {}
    for line in open(path, encoding="utf-8"):
        m = ROW.match(line)
        if m:
            series.setdefault(m.group(2).strip(), []).append((int(m.group(1)), float(m.group(3)) / 1000.0))
    for points in series.values():
        points.sort()
    return series


def plot(series, out):
    width, height, left, right, top, bottom = 720, 440, 70, 190, 30, 55
    xs = [p for s in series.values() for p, _ in s]
    ys = [t for s in series.values() for _, t in s]
    x0, x1 = math.log10(min(xs) / 1.3), math.log10(max(xs) * 1.3)
    y0, y1 = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
    px = lambda x: left + (math.log10(x) - x0) / (x1 - x0) * (width - left - right)
    py = lambda y: height - bottom - (math.log10(y) - y0) / (y1 - y0) * (height - top - bottom)
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" '
           f'font-size="12"><rect width="100%" height="100%" fill="white"/>']
    for e in range(y0, y1 + 1):  # decades of time
        for k in (1, 2, 5):
            y = k * 10 ** e
            if e == y1 and k > 1:
                continue
            svg.append(f'<line x1="{left}" x2="{width - right}" y1="{py(y):.1f}" y2="{py(y):.1f}" '
                       f'stroke="{"#bbb" if k == 1 else "#eee"}"/>')
            label = f"{y * 1000:g} ms" if y < 1 else f"{y:g} s"
            svg.append(f'<text x="{left - 6}" y="{py(y) + 4:.1f}" text-anchor="end">{label}</text>')
    for x in sorted({p for p in xs}):
        svg.append(f'<line y1="{top}" y2="{height - bottom}" x1="{px(x):.1f}" x2="{px(x):.1f}" stroke="#eee"/>')
        svg.append(f'<text x="{px(x):.1f}" y="{height - bottom + 16}" text-anchor="middle">{x / 1e6:.2g} M</text>')
    svg.append(f'<text x="{(left + width - right) / 2}" y="{height - 12}" text-anchor="middle">points '
               f'(the built-in room as a model, log scale)</text>')
    svg.append(f'<text x="16" y="{(top + height - bottom) / 2}" text-anchor="middle" '
               f'transform="rotate(-90 16 {(top + height - bottom) / 2})">total time, log scale</text>')
    for i, (name, points) in enumerate(series.items()):
        c = COLOURS[i % len(COLOURS)]
        for (pa, ta), (pb, tb) in zip(points, points[1:]):  # segments, not a polyline: some renderers fill those
            svg.append(f'<line x1="{px(pa):.1f}" y1="{py(ta):.1f}" x2="{px(pb):.1f}" y2="{py(tb):.1f}" stroke="{c}" '
                       f'stroke-width="2.5"/>')
        for p, t in points:
            svg.append(f'<circle cx="{px(p):.1f}" cy="{py(t):.1f}" r="3.5" fill="{c}"/>')
        # Linear growth from the first point, dashed, to read the slope against.
        (p0, t0), (p9, _) = points[0], points[-1]
        svg.append(f'<line x1="{px(p0):.1f}" y1="{py(t0):.1f}" x2="{px(p9):.1f}" y2="{py(t0 * p9 / p0):.1f}" '
                   f'stroke="{c}" stroke-dasharray="4 4" stroke-opacity="0.6"/>')
        ly = top + 20 + 22 * i
        svg.append(f'<line x1="{width - right + 14}" x2="{width - right + 38}" y1="{ly}" y2="{ly}" stroke="{c}" '
                   f'stroke-width="2.5"/><text x="{width - right + 44}" y="{ly + 4}">{name}</text>')
    ly = top + 20 + 22 * len(series)
    svg.append(f'<line x1="{width - right + 14}" x2="{width - right + 38}" y1="{ly}" y2="{ly}" stroke="#666" '
               f'stroke-dasharray="4 4"/><text x="{width - right + 44}" y="{ly + 4}">linear growth</text>')
    svg.append("</svg>")
    with open(out, "w", encoding="utf-8") as f:
        f.write("\n".join(svg) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    data = read(sys.argv[1])
    if not data:
        sys.exit(f"no unorganized rows in {sys.argv[1]}")
    plot(data, sys.argv[2])
