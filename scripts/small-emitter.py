#!/usr/bin/env python3
"""A small emitter in front of a wall: how much light the cone tracer gives the wall, against the exact value.

Each scene is a grey wall (2 x 2 m, albedo 0.5, at z = 0, facing +z) and, centred on the wall's normal through
the origin, a black square of side A m that emits radiance 1 towards the wall from distance D m; nothing else
lights it. The wall's indirect diffuse at the origin is exactly albedo/pi x E, with E the irradiance of the
square (the view factor of a parallel rectangle), so the ratio needs no Monte Carlo reference. The script
probes the wall's pixel at the origin (`svogi render --probe`) and prints, for each scene, the exact value,
the tracer's, their ratio, and the share of the tracer's light that comes from cones other than the one
along the normal (cone 0), which in truth see nothing of a source this small (docs/quality.md, "A small
emitter").

  python3 scripts/small-emitter.py [--build DIR] [--write DIR] [--angles] [-- svogi render options]

--angles: the tracer's angular response instead. A square of side 0.1 m faces the origin from polar angle
theta (0-84 degrees off the wall's normal, in steps of 6) at distances 0.5-1.3 m and four azimuths; its exact
light at the origin is integrated over the square. Per angle the table gives the tracer's light over the
exact value (mean over the scenes, and their spread), the parts of it that each ring of cones gives, and the
ideal cone tracer's (`--probe-ideal`, the same cones' exact mean radiance). A tracer whose cones shared out
the hemisphere as their weights say would be near 1 at every angle on average over the scenes; the last row
is the mean over the hemisphere weighted by cos(theta) (docs/quality.md, "The tracer's angular response").
--write DIR: only write the scenes, both sets (scripts/validate-gltf.sh checks them).
"""
import base64
import json
import math
import os
import re
import struct
import subprocess
import sys
import tempfile

DISTANCES = (0.25, 0.5, 1.0, 1.5)
SIDES = (0.05, 0.2)
ALBEDO = 0.5


def write_scene(path, emitter, normal):
    """The wall and an emitter quad (its corners, counter-clockwise seen from the side it faces: `normal`)."""
    quads = [  # positions, normal, material
        ([(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)], (0, 0, 1), 0),
        (emitter, normal, 1),
    ]
    data, views, accessors, meshes = b"", [], [], []

    def add(values, fmt, count, component, kind, target, bounds=None):
        nonlocal data
        blob = struct.pack("<%d%s" % (len(values), fmt), *values)
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(blob), "target": target})
        data += blob + b"\0" * (-len(blob) % 4)
        accessor = {"bufferView": len(views) - 1, "componentType": component, "count": count, "type": kind}
        if bounds:
            accessor["min"], accessor["max"] = bounds
        accessors.append(accessor)
        return len(accessors) - 1

    for corners, normal, material in quads:
        bounds = ([min(c[i] for c in corners) for i in range(3)], [max(c[i] for c in corners) for i in range(3)])
        position = add([v for c in corners for v in c], "f", 4, 5126, "VEC3", 34962, bounds)
        normals = add(list(normal) * 4, "f", 4, 5126, "VEC3", 34962)
        indices = add([0, 1, 2, 0, 2, 3], "H", 6, 5123, "SCALAR", 34963)
        meshes.append({"primitives": [{"attributes": {"POSITION": position, "NORMAL": normals},
                                       "indices": indices, "material": material}]})
    gltf = {
        "asset": {"version": "2.0", "generator": "svogi scripts/small-emitter.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"mesh": 0, "name": "wall"}, {"mesh": 1, "name": "emitter"}],
        "meshes": meshes,
        "materials": [
            {"name": "wall", "pbrMetallicRoughness": {"baseColorFactor": [ALBEDO, ALBEDO, ALBEDO, 1],
                                                      "metallicFactor": 0, "roughnessFactor": 1}},
            {"name": "emitter", "pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0,
                                                         "roughnessFactor": 1}, "emissiveFactor": [1, 1, 1]},
        ],
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
    }
    with open(path, "w") as f:
        json.dump(gltf, f, indent=1)


def exact(distance, side):
    """albedo/pi x the irradiance at the origin of a parallel square of radiance 1 centred above it."""
    x = side / 2 / distance  # four corner rectangles of half-side x (in units of the distance)
    corner = (x / math.sqrt(1 + x * x) * math.atan(x / math.sqrt(1 + x * x))) / math.pi  # view factor
    return ALBEDO * 4 * corner  # albedo/pi x E, with E = pi x the view factor for radiance 1


def scenes(folder):
    made = []
    for d in DISTANCES:
        for a in SIDES:
            path = os.path.join(folder, "small-emitter-d%.2f-a%.2f.gltf" % (d, a))
            h = a / 2
            write_scene(path, [(-h, -h, d), (-h, h, d), (h, h, d), (h, -h, d)], (0, 0, -1))
            made.append((d, a, path))
    return made


ANGLE_DISTANCES = (0.5, 0.7, 0.9, 1.1, 1.3)
ANGLE_AZIMUTHS = (30, 120, 210, 300)
ANGLE_SIDE = 0.1


def facing_square(distance, theta, phi, side):
    """A square of `side` at `distance` from the origin, polar angle theta and azimuth phi (radians), facing
    the origin: its corners (counter-clockwise seen from the origin), its normal, and the exact albedo/pi x
    irradiance it gives the origin at radiance 1 (a 40 x 40 midpoint sum over the square)."""
    c = (distance * math.sin(theta) * math.cos(phi), distance * math.sin(theta) * math.sin(phi),
         distance * math.cos(theta))
    n = tuple(-x / distance for x in c)

    def cross(u, v):
        return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])

    up = (0, 0, 1) if abs(n[2]) < 0.9 else (1, 0, 0)
    t = cross(up, n)
    t = tuple(x / math.sqrt(sum(y * y for y in t)) for x in t)
    b = cross(n, t)
    h = side / 2
    corners = [tuple(c[i] + h * (u * t[i] + v * b[i]) for i in range(3)) for u, v in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    cells, irradiance = 40, 0.0
    for i in range(cells):
        for j in range(cells):
            u, v = -h + (i + 0.5) * side / cells, -h + (j + 0.5) * side / cells
            p = [c[k] + u * t[k] + v * b[k] for k in range(3)]
            r2 = sum(x * x for x in p)
            r = math.sqrt(r2)
            cos_wall, cos_square = p[2] / r, -sum(p[k] * n[k] for k in range(3)) / r
            if cos_wall > 0 and cos_square > 0:
                irradiance += cos_wall * cos_square / r2 * (side / cells) ** 2
    return corners, n, ALBEDO / math.pi * irradiance


def angle_scenes(folder):
    made = []
    for d in ANGLE_DISTANCES:
        for theta in range(0, 90, 6):
            for phi in ANGLE_AZIMUTHS if theta else ANGLE_AZIMUTHS[:1]:
                path = os.path.join(folder, "small-emitter-angle-d%.1f-t%02d-p%03d.gltf" % (d, theta, phi))
                corners, normal, truth = facing_square(d, math.radians(theta), math.radians(phi), ANGLE_SIDE)
                # Along the normal the square is the parallel one, whose light has a closed form.
                if theta == 0 and abs(truth / exact(d, ANGLE_SIDE) - 1) > 1e-3:
                    sys.exit("small-emitter.py: the midpoint sum (%.6g) disagrees with the view factor (%.6g)"
                             % (truth, exact(d, ANGLE_SIDE)))
                write_scene(path, corners, normal)
                made.append((theta, truth, path))
    return made


def probe(svogi, path, extra, ideal=False):
    """The traced light at the wall's origin, each cone's (polar angle off the wall's normal in degrees,
    weight x red radiance), and with `ideal` the ideal cone tracer's light."""
    out = subprocess.run([svogi, "render", path, "--size", "128x128", "--resolution", "128", "--view",
                          "indirect-diffuse", "--eye", "0.6,0,0.3", "--target", "0,0,0", "--sun", "0,45,0",
                          "--probe", "64,64", "--out", path[:-len(".gltf")] + ".png"] +
                         (["--probe-ideal", "4096"] if ideal else []) + extra,
                         capture_output=True, text=True)
    text = out.stdout + out.stderr
    total = re.search(r"^pixel 64,64: indirect diffuse (\S+).*; albedo (\S+)", text, re.M)
    perfect = re.search(r"^ideal indirect diffuse (\S+)", text, re.M)
    # The probe's own table of cones only (--probe-ideal prints a second one after it).
    table = text.split("diffuse cones of")[0]
    cones = re.findall(r"^(\d+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)", table, re.M)
    if out.returncode != 0 or not total or not cones or (ideal and not perfect):
        sys.exit("small-emitter.py: %s: svogi render --probe failed: %s" % (path, text.strip()[-300:]))
    weighted = [(math.degrees(math.acos(max(-1.0, min(1.0, float(z))))), float(w) * float(r))
                for _, _, _, z, w, r in cones]
    # The G-buffer stores the wall's albedo in 8 bits (0.496 for 0.5): the traced light is the cones' light
    # times the albedo that the trace saw, so it is put back on the wall's own albedo, which the exact light
    # and the ideal cones use.
    seen = float(total.group(2))
    if seen <= 0.0:
        sys.exit("small-emitter.py: %s: the probed pixel has no albedo: %s" % (path, text.strip()[-300:]))
    return float(total.group(1)) * ALBEDO / seen, weighted, float(perfect.group(1)) if ideal else None


def angles(svogi, folder, extra):
    rows = []  # (theta, tracer / exact, {ring's polar angle: its part}, ideal / exact)
    for theta, truth, path in angle_scenes(folder):
        gpu, weighted, perfect = probe(svogi, path, extra, ideal=True)
        total = sum(w for _, w in weighted)
        parts = {}
        for polar, w in weighted:
            ring = int(round(polar))
            parts[ring] = parts.get(ring, 0.0) + (gpu * w / total / truth if total > 0 else 0.0)
        rows.append((theta, gpu / truth, parts, perfect / truth))
    rings = sorted({ring for _, _, parts, _ in rows for ring in parts})
    print("| theta | scenes | tracer / exact | spread (sd) | " +
          " | ".join("cones at %d deg" % r for r in rings) + " | ideal cones / exact |")
    print("| ---: " * (5 + len(rings)) + "|")
    mean = {"tracer": 0.0, "ideal": 0.0, "measure": 0.0}
    for theta in sorted({r[0] for r in rows}):
        mine = [r for r in rows if r[0] == theta]
        n = len(mine)
        ratio = sum(r[1] for r in mine) / n
        spread = math.sqrt(sum((r[1] - ratio) ** 2 for r in mine) / n)
        ideal = sum(r[3] for r in mine) / n
        parts = [sum(r[2].get(ring, 0.0) for r in mine) / n for ring in rings]
        print("| %d | %d | %.2f | %.2f | %s | %.2f |" % (theta, n, ratio, spread, " | ".join("%.2f" % p for p in parts), ideal))
        # The bin's share of the cosine-weighted hemisphere: theta +- 3 degrees.
        lo, hi = math.radians(max(theta - 3, 0)), math.radians(min(theta + 3, 90))
        measure = math.sin(hi) ** 2 - math.sin(lo) ** 2
        mean["tracer"] += measure * ratio
        mean["ideal"] += measure * ideal
        mean["measure"] += measure
    print("| cosine-weighted mean | %d | %.2f | | %s | %.2f |" % (
        len(rows), mean["tracer"] / mean["measure"], " | ".join("" for _ in rings), mean["ideal"] / mean["measure"]))


def main(argv):
    build, write_only, extra, by_angle = "build", None, [], False
    if "--" in argv:
        extra = argv[argv.index("--") + 1:]
        argv = argv[:argv.index("--")]
    if "--angles" in argv:
        by_angle = True
        argv = [a for a in argv if a != "--angles"]
    i = 0
    while i < len(argv):
        if argv[i] not in ("--build", "--write"):
            sys.exit("small-emitter.py: unknown option '%s' (svogi's own options go after --)" % argv[i])
        if i + 1 == len(argv):
            sys.exit("small-emitter.py: %s needs a folder" % argv[i])
        if argv[i] == "--build":
            build = argv[i + 1]
        else:
            write_only = argv[i + 1]
        i += 2
    if write_only:
        os.makedirs(write_only, exist_ok=True)
        scenes(write_only)
        angle_scenes(write_only)
        return
    svogi = os.path.join(build, "svogi")
    if not os.access(svogi, os.X_OK):
        sys.exit("small-emitter.py: %s: not built" % svogi)
    with tempfile.TemporaryDirectory() as folder:
        if by_angle:
            angles(svogi, folder, extra)
            return
        print("| D m | A m | source's half-angle | exact | tracer | tracer / exact | share from cones off the normal |")
        print("| ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
        for d, a, path in scenes(folder):
            truth = exact(d, a)
            gpu, weighted, _ = probe(svogi, path, extra)
            total = sum(w for _, w in weighted)
            others = 1.0 - weighted[0][1] / total if total > 0 else 0.0  # cone 0 lies along the normal
            half = math.degrees(math.atan(a / 2 * math.sqrt(2) / d))
            print("| %.2f | %.2f | %.1f deg | %.4g | %.4g | %.2f | %.2f |" % (d, a, half, truth, gpu, gpu / truth, others))


if __name__ == "__main__":
    main(sys.argv[1:])
