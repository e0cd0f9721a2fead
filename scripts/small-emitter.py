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

  python3 scripts/small-emitter.py [--build DIR] [--write DIR] [-- svogi render options]

--write DIR: only write the scenes (scripts/validate-gltf.sh checks them).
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


def write_scene(path, distance, side):
    h = side / 2
    quads = [  # positions, normal, material
        ([(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)], (0, 0, 1), 0),
        ([(-h, -h, distance), (-h, h, distance), (h, h, distance), (h, -h, distance)], (0, 0, -1), 1),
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
            write_scene(path, d, a)
            made.append((d, a, path))
    return made


def probe(svogi, path, extra):
    out = subprocess.run([svogi, "render", path, "--size", "128x128", "--resolution", "128", "--view",
                          "indirect-diffuse", "--eye", "0.6,0,0.3", "--target", "0,0,0", "--sun", "0,45,0",
                          "--probe", "64,64", "--out", path[:-len(".gltf")] + ".png"] + extra,
                         capture_output=True, text=True)
    text = out.stdout + out.stderr
    total = re.search(r"^pixel 64,64: indirect diffuse (\S+)", text, re.M)
    # The probe's own table of cones only (--probe-ideal, if given, prints a second one after it).
    table = text.split("diffuse cones of")[0]
    cones = re.findall(r"^(\d+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)", table, re.M)
    if out.returncode != 0 or not total or not cones:
        sys.exit("small-emitter.py: %s: svogi render --probe failed: %s" % (path, text.strip()[-300:]))
    weighted = [float(w) * float(r) for _, _, _, _, w, r in cones]  # weight x red radiance
    return float(total.group(1)), 1.0 - weighted[0] / sum(weighted) if sum(weighted) > 0 else 0.0


def main(argv):
    build, write_only, extra = "build", None, []
    if "--" in argv:
        extra = argv[argv.index("--") + 1:]
        argv = argv[:argv.index("--")]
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
        return
    svogi = os.path.join(build, "svogi")
    if not os.access(svogi, os.X_OK):
        sys.exit("small-emitter.py: %s: not built" % svogi)
    with tempfile.TemporaryDirectory() as folder:
        print("| D m | A m | source's half-angle | exact | tracer | tracer / exact | share from cones off the normal |")
        print("| ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
        for d, a, path in scenes(folder):
            truth = exact(d, a)
            gpu, others = probe(svogi, path, extra)
            half = math.degrees(math.atan(a / 2 * math.sqrt(2) / d))
            print("| %.2f | %.2f | %.1f deg | %.4g | %.4g | %.2f | %.2f |" % (d, a, half, truth, gpu, gpu / truth, others))


if __name__ == "__main__":
    main(sys.argv[1:])
