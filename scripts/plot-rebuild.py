#!/usr/bin/env python3
"""The rebuild's stages as stacked bars (each resolution scaled to its baseline), a baseline against the default voxelizer per resolution, from the JSON
that scripts/bench-rebuild.sh writes (medians of the rounds). Writes an SVG (no plotting library needed).
   python3 scripts/plot-rebuild.py BENCH_DIR OUT.svg"""
import glob
import json
import os
import statistics
import sys

STAGES = [("voxelize", "#4c78a8"), ("build", "#f58518"), ("leaves", "#54a24b"), ("mipmap", "#b279a2")]


def load(folder):
    runs = {}
    for f in glob.glob(os.path.join(folder, "*.json")):
        kind, res, _ = os.path.basename(f)[:-5].split("-")
        runs.setdefault((int(res), kind), []).append(json.load(open(f)))
    return {key: {s: statistics.median(j["stage_ms"][s]["median"] for j in js) for s in
                  [s for s, _ in STAGES] + ["rebuild"]} | {"fragments": js[0]["fragments"]}
            for key, js in runs.items()}


def main(folder, out):
    data = load(folder)
    resolutions = sorted({r for r, k in data if (r, "base") in data and (r, "compute") in data})
    width, height, left, top, bottom = 760, 440, 70, 60, 70
    # Each resolution to its own scale, c312465's rebuild the full height: the ratio reads off the bars.
    group = (width - left - 20) / len(resolutions)
    bar = group / 3
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" font-size="12">',
           f'<rect width="{width}" height="{height}" fill="white"/>',
           f'<text x="{left}" y="18" font-size="14">Sponza rebuild by stage, median ms of the rounds</text>',
           f'<text x="{left}" y="34">left bar: c312465, scaled to full height per resolution; right: the default '
           f'compute path</text>']
    for i, r in enumerate(resolutions):
        for j, kind in enumerate(("base", "compute")):
            x = left + i * group + (0.25 + j * 1.25) * bar
            y = height - bottom
            d = data[(r, kind)]
            scale = (height - top - bottom) / data[(r, "base")]["rebuild"]
            for stage, colour in STAGES:
                h = d[stage] * scale
                y -= h
                svg.append(f'<rect x="{x:.1f}" y="{y:.1f}" width="{bar:.1f}" height="{h:.1f}" fill="{colour}"/>')
            svg.append(f'<text x="{x + bar / 2:.1f}" y="{y - 4:.1f}" text-anchor="middle">{d["rebuild"]:.0f}</text>')
        ratio = data[(r, "compute")]["rebuild"] / data[(r, "base")]["rebuild"]
        cx = left + i * group + 1.125 * bar
        svg.append(f'<text x="{cx:.1f}" y="{height - bottom + 18}" text-anchor="middle">{r}³ '
                   f'({data[(r, "compute")]["fragments"] / 1e6:.2f} M fragments)</text>')
        svg.append(f'<text x="{cx:.1f}" y="{height - bottom + 34}" text-anchor="middle">{ratio:.2f}x</text>')
    for k, (stage, colour) in enumerate(STAGES):
        x = left + k * 110
        svg.append(f'<rect x="{x}" y="{height - 22}" width="12" height="12" fill="{colour}"/>')
        svg.append(f'<text x="{x + 16}" y="{height - 12}">{stage}</text>')
    svg.append("</svg>")
    with open(out, "w") as f:
        f.write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
