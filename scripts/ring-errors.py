#!/usr/bin/env python3
"""The voxel estimate's error ring by ring, on the generated room suite (docs/quality.md, "Ring by ring").

For each room it traces the default cones' three rings apart (`svogi render --cone-ring R --trace full`:
the centre cone, the inner ring, the outer ring), and the ideal cone tracer's same three rings on the CPU
(`svogi_suite ideal-rings`), and prints against the room's cached reference:
  - the relative MAE of the GPU image and of the ideal cones' image;
  - each ring's signed error, GPU ring minus ideal ring, over the reference's sum (they add up to the GPU's
    energy minus the ideal's);
  - in 8 x 8 blocks of pixels (block means, where the ideal's noise at its rays per cone has mostly averaged
    out): the relative MAE of the GPU image, then of the GPU image with one ring replaced by its ideal:
    how much of the voxel estimate's error that ring carries.
Only the tuning half (seeds 1-16) unless --held-out or --all is given (docs/quality.md: tune on the one,
report the other).
  python3 scripts/ring-errors.py [--build DIR] [--held-out | --all] [--rooms 1,7] [--rays N] [-- svogi options]
About a minute a room at the default 1,024 rays a cone (the ideal's).
"""
import math
import os
import shutil
import subprocess
import sys
import tempfile

BLOCK = 8


def read_hdr(path):
    """A Radiance .hdr (RGBE, flat or run-length encoded) as a list of rows of (r, g, b)."""
    data = open(path, 'rb').read()
    i = 0
    while True:  # the header ends at an empty line
        j = data.index(b'\n', i)
        line, i = data[i:j], j + 1
        if line.strip() == b'':
            break
    j = data.index(b'\n', i)
    dims, i = data[i:j].split(), j + 1
    height, width = int(dims[1]), int(dims[3])
    rows = []
    for _ in range(height):
        if data[i] == 2 and data[i + 1] == 2:
            i += 4
            channels = []
            for _ in range(4):
                row = []
                while len(row) < width:
                    n = data[i]
                    i += 1
                    if n > 128:
                        row += [data[i]] * (n - 128)
                        i += 1
                    else:
                        row += list(data[i:i + n])
                        i += n
                channels.append(row)
            rgbe = list(zip(*channels))
        else:
            rgbe = [tuple(data[i + 4 * x:i + 4 * x + 4]) for x in range(width)]
            i += 4 * width
        rows.append([tuple((c + 0.5) * math.ldexp(1.0, e - 136) for c in (r, g, b)) if e else (0.0, 0.0, 0.0)
                     for r, g, b, e in rgbe])
    return rows


def channels(rows):
    return [c for row in rows for px in row for c in px]


def block_sums(rows):
    n = len(rows)
    return [sum(c for y in range(by, by + BLOCK) for x in range(bx, bx + BLOCK) for c in rows[y][x])
            for by in range(0, n, BLOCK) for bx in range(0, n, BLOCK)]


def mae(a, b, total):
    return sum(abs(x - y) for x, y in zip(a, b)) / total


def run(cmd):
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def whole_numbers(text, what):
    try:
        numbers = [int(n) for n in text.split(',')]
    except ValueError:
        sys.exit(f"ring-errors.py: {what} '{text}' is not a list of whole numbers")
    if any(n < 1 for n in numbers):
        sys.exit(f"ring-errors.py: {what} '{text}' must be 1 or more")
    return numbers


def main(argv):
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    build, half, rooms, rays, extra = os.path.join(root, 'build'), 'tuning', None, 1024, []
    args = list(argv)
    while args:
        a = args.pop(0)
        if a == '--build' and args:
            build = args.pop(0)
        elif a in ('--held-out', '--all'):
            half = a[2:]
        elif a == '--rooms' and args:
            rooms = set(whole_numbers(args.pop(0), '--rooms'))
        elif a == '--rays' and args:
            rays = whole_numbers(args.pop(0), '--rays')[0]
        elif a == '--':
            extra = args
            break
        else:
            sys.exit(f"ring-errors.py: unknown option '{a}' (svogi's own options go after --)")
    svogi, suite = os.path.join(build, 'svogi'), os.path.join(build, 'tests', 'svogi_suite')
    refs = os.path.join(root, 'tests', 'suite', 'references')
    work = tempfile.mkdtemp()
    try:
        report(svogi, suite, refs, work, half, rooms, rays, extra)
    finally:
        shutil.rmtree(work)


def report(svogi, suite, refs, work, half, rooms, rays, extra):
    listing = subprocess.run([suite, 'write', work], check=True, capture_output=True, text=True).stdout
    picked = []
    for line in listing.splitlines():
        name, which = line.split()[0], line.split()[1].rstrip(':')
        if not name.startswith('room-'):
            continue
        seed = int(name[5:])
        if (half == 'all' or which == half) and (rooms is None or seed in rooms):
            picked.append((name, seed))
    if not picked:
        sys.exit('ring-errors.py: no room picked')
    print(f'{"room":8} {"MAE":>6} {"ideal":>6} | signed, GPU ring - ideal ring: {"centre":>7} {"inner":>7} '
          f'{"outer":>7} | {BLOCK}x{BLOCK} blocks: {"MAE":>6}, one ring ideal: {"centre":>6} {"inner":>6} '
          f'{"outer":>6}')
    sums = []
    for name, seed in picked:
        gltf = os.path.join(work, name + '.gltf')
        gpu = []
        for ring in range(3):
            out = os.path.join(work, f'{name}-gpu-ring{ring}.hdr')
            run([svogi, 'render', gltf, '--camera', 'front', '--size', '128x128', '--resolution', '128',
                 '--view', 'indirect-diffuse', '--trace', 'full', '--cone-ring', str(ring), '--log-level', 'warn',
                 '--out', out] + extra)
            gpu.append(read_hdr(out))
        run([suite, 'ideal-rings', str(seed), os.path.join(work, name), str(rays)])
        ideal = [read_hdr(os.path.join(work, f'{name}-ring{ring}.hdr')) for ring in range(3)]
        ref = read_hdr(os.path.join(refs, name + '-indirect.hdr'))

        r, total = channels(ref), sum(channels(ref))
        g = [channels(im) for im in gpu]
        i = [channels(im) for im in ideal]
        whole = [a + b + c for a, b, c in zip(*g)]
        whole_ideal = [a + b + c for a, b, c in zip(*i)]
        signed = [(sum(g[k]) - sum(i[k])) / total for k in range(3)]
        gb, ib, rb = [block_sums(im) for im in gpu], [block_sums(im) for im in ideal], block_sums(ref)
        gwhole = [a + b + c for a, b, c in zip(*gb)]
        swapped = [mae([w - a + b for w, a, b in zip(gwhole, gb[k], ib[k])], rb, total) for k in range(3)]
        row = [mae(whole, r, total), mae(whole_ideal, r, total)] + signed + [mae(gwhole, rb, total)] + swapped
        sums.append(row)
        print(f'{name:8} {row[0]:6.3f} {row[1]:6.3f} | {"":31}{row[2]:+7.3f} {row[3]:+7.3f} {row[4]:+7.3f} | '
              f'{"":10}{row[5]:6.3f}, {"":15}{row[6]:6.3f} {row[7]:6.3f} {row[8]:6.3f}', flush=True)
    mean = [sum(col) / len(sums) for col in zip(*sums)]
    print(f'{"mean":8} {mean[0]:6.3f} {mean[1]:6.3f} | {"":31}{mean[2]:+7.3f} {mean[3]:+7.3f} {mean[4]:+7.3f} | '
          f'{"":10}{mean[5]:6.3f}, {"":15}{mean[6]:6.3f} {mean[7]:6.3f} {mean[8]:6.3f}')
    print(f'({len(sums)} rooms of the {half} half{"s" if half == "all" else ""}; ideal rings at {rays} rays a cone; '
          f'the mean of per-room figures)')


if __name__ == '__main__':
    main(sys.argv[1:])
