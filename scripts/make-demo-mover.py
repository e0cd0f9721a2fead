#!/usr/bin/env python3
"""Writes assets/demo/mover.gltf: what moves through Sponza in the demo (scripts/demo.sh adds it with --add).

A glowing orange cube, 0.8 m, that circles the courtyard on an ellipse 8 m by 1.3 m in 8 s while it turns, and
a blue-white point light (40 cd) that orbits 4.5 m up on an ellipse 6 m by 3 m in 6 s, and a red banner, 1.2 m
by 3 m, hanging at x = -4, z = -1.7 from 4.2 m, skinned to a chain of four joints that sway in a travelling wave
(4 s). glTF 2.0, one file (the buffer as a data URI), KHR_lights_punctual and KHR_materials_emissive_strength;
it passes the Khronos validator
(scripts/validate-gltf.sh). Standard library only; the same bytes every run.
"""
import base64
import json
import math
import os
import struct

KEYS = 33  # keys per loop, the last equal to the first


def cube(half):
    faces = [  # normal, two tangent axes
        ((1, 0, 0), (0, 0, -1), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
        ((0, 1, 0), (1, 0, 0), (0, 0, -1)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
        ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0)),
    ]
    pos, nrm, idx = [], [], []
    for n, u, v in faces:
        base = len(pos)
        for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            pos.append(tuple(half * (n[k] + su * u[k] + sv * v[k]) for k in range(3)))
            nrm.append(n)
        idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return pos, nrm, idx


def quat_y(angle):
    return (0.0, math.sin(angle / 2), 0.0, math.cos(angle / 2))


def quat_z(angle):
    return (0.0, 0.0, math.sin(angle / 2), math.cos(angle / 2))


BANNER_TOP, BANNER_LENGTH, BANNER_WIDTH = 4.2, 3.0, 1.2
JOINTS = 4  # down the banner, 0.75 m apart; the last carries the bottom quarter


def banner():
    """A grid in the banner's plane (x = 0 in its node, width along z), 4 columns by 12 rows, hanging from its
    top edge; each vertex weighted between the two joints around its height."""
    cols, rows = 4, 12
    pos, nrm, joints, weights, idx = [], [], [], [], []
    step = BANNER_LENGTH / JOINTS
    for r in range(rows + 1):
        depth = BANNER_LENGTH * r / rows  # below the top
        k = min(int(depth / step), JOINTS - 1)
        f = min(depth / step - k, 1.0) if k < JOINTS - 1 else 0.0
        for c in range(cols + 1):
            pos.append((0.0, -depth, BANNER_WIDTH * (c / cols - 0.5)))
            nrm.append((1.0, 0.0, 0.0))
            if f > 0.0:
                joints.append((k, k + 1, 0, 0))
                weights.append((1.0 - f, f, 0.0, 0.0))
            else:
                joints.append((k, 0, 0, 0))
                weights.append((1.0, 0.0, 0.0, 0.0))
    for r in range(rows):
        for c in range(cols):
            a = r * (cols + 1) + c
            idx += [a, a + cols + 1, a + cols + 2, a, a + cols + 2, a + 1]
    return pos, nrm, joints, weights, idx


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = os.path.join(root, "assets", "demo", "mover.gltf")
    pos, nrm, idx = cube(0.4)
    times = [8.0 * k / (KEYS - 1) for k in range(KEYS)]
    path = [(8.0 * math.cos(2 * math.pi * t / 8.0), 0.4, 1.3 * math.sin(2 * math.pi * t / 8.0)) for t in times]
    turn = [quat_y(-2 * math.pi * t / 8.0) for t in times]
    light_times = [6.0 * k / (KEYS - 1) for k in range(KEYS)]
    orbit = [(6.0 * math.cos(2 * math.pi * t / 6.0), 4.5, 6.0 * math.sin(2 * math.pi * t / 6.0) * 0.5)
             for t in light_times]

    blob = bytearray()
    views, accessors = [], []

    def add(values, fmt, count, type_, component, target=None, minmax=False):
        while len(blob) % 4:
            blob.append(0)
        offset = len(blob)
        for v in values:
            blob.extend(struct.pack(fmt, *v) if isinstance(v, tuple) else struct.pack(fmt, v))
        view = {"buffer": 0, "byteOffset": offset, "byteLength": len(blob) - offset}
        if target:
            view["target"] = target
        views.append(view)
        acc = {"bufferView": len(views) - 1, "componentType": component, "count": count, "type": type_}
        if minmax:
            flat = [v if isinstance(v, tuple) else (v,) for v in values]
            acc["min"] = [min(c[i] for c in flat) for i in range(len(flat[0]))]
            acc["max"] = [max(c[i] for c in flat) for i in range(len(flat[0]))]
        accessors.append(acc)
        return len(accessors) - 1

    FLOAT, USHORT = 5126, 5123
    a_pos = add(pos, "<3f", len(pos), "VEC3", FLOAT, 34962, True)
    a_nrm = add(nrm, "<3f", len(nrm), "VEC3", FLOAT, 34962)
    a_idx = add(idx, "<H", len(idx), "SCALAR", USHORT, 34963)
    a_t = add(times, "<f", KEYS, "SCALAR", FLOAT, None, True)
    a_path = add(path, "<3f", KEYS, "VEC3", FLOAT)
    a_turn = add(turn, "<4f", KEYS, "VEC4", FLOAT)
    a_lt = add(light_times, "<f", KEYS, "SCALAR", FLOAT, None, True)
    a_orbit = add(orbit, "<3f", KEYS, "VEC3", FLOAT)
    # The banner: joint k at 0.75 m below the one above it; joints 1..3 sway about z (the banner's width) in a
    # wave that travels down it, 4 s a period, phase 1 radian per joint.
    b_pos, b_nrm, b_joints, b_weights, b_idx = banner()
    a_bpos = add(b_pos, "<3f", len(b_pos), "VEC3", FLOAT, 34962, True)
    a_bnrm = add(b_nrm, "<3f", len(b_nrm), "VEC3", FLOAT, 34962)
    a_bjoints = add(b_joints, "<4B", len(b_joints), "VEC4", 5121, 34962)
    a_bweights = add(b_weights, "<4f", len(b_weights), "VEC4", FLOAT, 34962)
    a_bidx = add(b_idx, "<H", len(b_idx), "SCALAR", USHORT, 34963)
    step = BANNER_LENGTH / JOINTS
    inverse_bind = [(1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, k * step, 0, 1.0) for k in range(JOINTS)]
    a_ibm = add(inverse_bind, "<16f", JOINTS, "MAT4", FLOAT)
    sway_times = [4.0 * k / (KEYS - 1) for k in range(KEYS)]
    a_st = add(sway_times, "<f", KEYS, "SCALAR", FLOAT, None, True)
    a_sway = [add([quat_z(0.22 * math.sin(2 * math.pi * t / 4.0 - j)) for t in sway_times], "<4f", KEYS, "VEC4",
                  FLOAT) for j in range(1, JOINTS)]
    first_joint = 3  # node index of joint 0 (nodes: mover, light, banner mesh, joints)

    gltf = {
        "asset": {"version": "2.0", "generator": "svogi scripts/make-demo-mover.py"},
        "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_emissive_strength"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"name": "orbiting light", "type": "point", "color": [0.6, 0.75, 1.0], "intensity": 40.0}]}},
        "scene": 0,
        "scenes": [{"nodes": [0, 1, 2, first_joint]}],
        "nodes": [
            {"name": "mover", "mesh": 0, "translation": list(path[0]), "rotation": list(turn[0])},
            {"name": "orbiting light", "translation": list(orbit[0]),
             "extensions": {"KHR_lights_punctual": {"light": 0}}},
            {"name": "banner", "mesh": 1, "skin": 0},
        ] + [dict({"name": "banner joint %d" % j,
                   "translation": [-4.0, BANNER_TOP, -1.7] if j == 0 else [0.0, -step, 0.0]},
                  **({"children": [first_joint + j + 1]} if j + 1 < JOINTS else {})) for j in range(JOINTS)],
        "skins": [{"name": "banner", "joints": [first_joint + j for j in range(JOINTS)],
                   "inverseBindMatrices": a_ibm, "skeleton": first_joint}],
        "meshes": [{"name": "cube", "primitives": [
            {"attributes": {"POSITION": a_pos, "NORMAL": a_nrm}, "indices": a_idx, "material": 0}]},
                   {"name": "banner", "primitives": [
                       {"attributes": {"POSITION": a_bpos, "NORMAL": a_bnrm, "JOINTS_0": a_bjoints,
                                       "WEIGHTS_0": a_bweights}, "indices": a_bidx, "material": 1}]}],
        "materials": [{"name": "glowing orange",
                       "pbrMetallicRoughness": {"baseColorFactor": [1.0, 0.45, 0.1, 1.0], "metallicFactor": 0.0,
                                                "roughnessFactor": 0.6},
                       "emissiveFactor": [1.0, 0.4, 0.08],
                       "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 6.0}}},
                      {"name": "banner red", "doubleSided": True,
                       "pbrMetallicRoughness": {"baseColorFactor": [0.85, 0.06, 0.05, 1.0], "metallicFactor": 0.0,
                                                "roughnessFactor": 0.9}}],
        "animations": [{"name": "loop", "channels": [
            {"sampler": 0, "target": {"node": 0, "path": "translation"}},
            {"sampler": 1, "target": {"node": 0, "path": "rotation"}},
            {"sampler": 2, "target": {"node": 1, "path": "translation"}}] + [
            {"sampler": 2 + j, "target": {"node": first_joint + j, "path": "rotation"}} for j in range(1, JOINTS)],
            "samplers": [{"input": a_t, "output": a_path, "interpolation": "LINEAR"},
                         {"input": a_t, "output": a_turn, "interpolation": "LINEAR"},
                         {"input": a_lt, "output": a_orbit, "interpolation": "LINEAR"}] + [
                {"input": a_st, "output": a_sway[j - 1], "interpolation": "LINEAR"} for j in range(1, JOINTS)]}],
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
    }
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w") as f:
        json.dump(gltf, f, indent=1)
        f.write("\n")
    print(out)


if __name__ == "__main__":
    main()
