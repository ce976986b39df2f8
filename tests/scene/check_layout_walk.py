#!/usr/bin/env python3
"""Checks what tests/scene/programs/layout_walk.cpp printed (running on trax-sim or as its
--host build) against the layout worked out here, independently of the scene library, from
the .obj/.mtl/.view/.light files and simtrax's loader rules (docs/memory-layout.md)."""
import argparse
import math
import os
import struct
import sys


def f32(x):
    return struct.unpack('<f', struct.pack('<f', x))[0]


def bits(x):
    return struct.unpack('<I', struct.pack('<f', x))[0]


def as_float(word):
    return struct.unpack('<f', struct.pack('<I', word))[0]


def as_int(word):
    return word - (1 << 32) if word & 0x80000000 else word


class Failure(Exception):
    pass


def expect(condition, message):
    if not condition:
        raise Failure(message)


def read_output(path):
    slots, parts, reached = {}, {}, None
    with open(path) as f:
        lines = f.read().split('\n')
    i = 0
    while i < len(lines):
        words = lines[i].split()
        i += 1
        if not words:
            continue
        if words[0] == 'slot':
            slots[int(words[1])] = int(words[2], 16)
        elif words[0] == 'reached':
            reached = int(words[1])
        else:
            name, start, count = words[0], int(words[1]), int(words[2])
            parts[name] = (start, [int(w, 16) for w in lines[i:i + count]])
            i += count
    return slots, parts, reached


def read_mtl(path):
    materials = []
    for line in open(path):
        w = line.split()
        if not w or w[0].startswith('#'):
            continue
        if w[0] == 'newmtl':
            materials.append({'name': w[1], 'illum': 0, 'Ka': [0.0] * 3, 'Kd': [0.0] * 3,
                              'Ks': [0.0] * 3})
        elif w[0] in ('Ka', 'Kd', 'Ks'):
            materials[-1][w[0]] = [f32(float(v)) for v in w[1:4]]
        elif w[0] == 'illum':
            materials[-1]['illum'] = int(w[1])
    return materials


def read_obj(path, names):
    v, vt, tris, material = [], [], [], 0
    for line in open(path):
        w = line.split()
        if not w:
            continue
        if w[0] == 'v':
            v.append(tuple(f32(float(x)) for x in w[1:4]))
        elif w[0] == 'vt':
            vt.append(tuple(f32(float(x)) for x in (w[1:4] + ['0', '0'])[:3]))
        elif w[0] == 'usemtl':
            material = names.index(w[1]) if w[1] in names else len(names)
        elif w[0] == 'f':
            corners = [c.split('/') for c in w[1:]]
            for k in range(1, len(corners) - 1):
                tri = [corners[0], corners[k], corners[k + 1]]
                tris.append({'p': [v[int(c[0]) - 1] for c in tri],
                             't': [vt[int(c[1]) - 1] if len(c) > 1 and c[1] else (0.0,) * 3
                                   for c in tri],
                             'm': material})
    return tris


def unit(a):
    k = 1.0 / math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])
    return [a[0] * k, a[1] * k, a[2] * k]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def camera_words(view, far):
    n = [f32(float(x)) for x in open(view).read().split()]
    eye, gaze, up = n[0:3], n[3:6], n[6:9]
    aperture, left, right, bottom, top, distance = n[9:15]
    w = unit([-g for g in gaze])
    u = unit(cross(unit(up), w))
    vv = unit(cross(w, u))
    ug = unit(gaze)
    corner = [eye[i] + left * u[i] + bottom * vv[i] + distance * ug[i] for i in range(3)]
    us = [x / distance for x in u]
    aspect = f32(f32(right - left) / f32(top - bottom))
    vs = [x / distance / aspect for x in unit(cross(us, gaze))]
    across = [f32(right - left) * x for x in u]
    upv = [f32(top - bottom) * x for x in vv]
    vectors = [eye, corner, across, upv, ug, us, vs, unit(us), unit(vs)]
    return [bits(x) for vec in vectors for x in vec] + [
        bits(x) for x in (aperture, left, right, bottom, top, distance, far)]


def faure(base):
    if base == 2:
        return [0, 1]
    if base % 2 == 0:
        half = faure(base // 2)
        return [2 * x for x in half] + [2 * x + 1 for x in half]
    c = (base - 1) // 2
    p = [x + 1 if x >= c else x for x in faure(base - 1)]
    return p[:c] + [c] + p[c:]


def hammersley():
    table = []
    for i in range(64):
        table.append(i / 64.0)
        for base in (2, 3, 5, 7, 11, 13, 17):
            sigma, value, scale, n = faure(base), 0.0, 1.0 / base, i
            while n:
                value += sigma[n % base] * scale
                n //= base
                scale /= base
            table.append(value)
    return [bits(f32(float('%g' % x))) for x in table]


def check(args):
    slots, parts, reached = read_output(args.output)
    W, H = args.width, args.height
    materials = read_mtl(args.mtl)
    names = [m['name'] for m in materials]
    tris = read_obj(args.obj, names)
    grey = f32(0.78)
    materials.append({'name': 'grey', 'illum': 0, 'Ka': [grey] * 3, 'Kd': [grey] * 3,
                      'Ks': [grey] * 3})

    # Header values.
    expect(slots[0] == 0, 'word 0')
    expect(slots[1] == W and slots[4] == H, 'XRES/YRES')
    expect(slots[2] == bits(f32(1.0 / W)) and slots[3] == bits(float(W)), 'INV_XRES/F_XRES')
    expect(slots[5] == bits(f32(1.0 / H)) and slots[6] == bits(float(H)), 'INV_YRES/F_YRES')
    expect(slots[16] == 1 and slots[17] == 1, 'RAY_DEPTH/NUM_SAMPLES')
    expect(slots[18] == bits(f32(1e-4)), 'EPSILON')
    expect(slots[29] == len(tris), 'NUM_TRIANGLES %d, the file has %d' % (slots[29], len(tris)))
    expect(slots[39] == len(materials), 'NUM_MATLS')

    # Addresses, part by part, with simtrax's gaps and alignment.
    fb = 41  # simtrax's first word after the header
    expect(slots[7] == fb, 'START_FB')
    expect(slots[31] == fb + 3 * W * H, 'START_ZBUFFER')
    matls = fb + 4 * W * H
    expect(slots[9] == matls, 'START_MATLS')
    after = matls + 25 * len(materials) + 1
    root = after + (8 - after % 8)
    expect(slots[8] == root, 'START_SCENE %d, expected %d' % (slots[8], root))
    nodes = slots[21]
    expect(slots[28] == root + 8 * nodes, 'START_TRIANGLES')
    expect(slots[30] == slots[28] + 11 * len(tris), 'START_TEX_COORDS')
    expect(slots[36] == slots[30] + 9 * len(tris), 'vertex normals')
    expect(slots[22] == slots[36] + 9 * len(tris), 'START_COSTS')
    expect(slots[26] == slots[22] + nodes and slots[27] == slots[26] + nodes, 'node tables')
    expect(slots[10] == slots[27] + nodes + 1, 'START_CAMERA')
    expect(slots[11] == slots[10] + 35, 'START_BG')
    expect(slots[12] == slots[11] + 3 and slots[13] == slots[12] + 3, 'START_LIGHT/PERMUTE')
    expect(slots[19] == slots[13] + 512 and slots[14] == slots[19] + 512, 'HAMMERSLEY/END')

    # Materials.
    start, m = parts['materials']
    for k, mat in enumerate(materials):
        w = m[25 * k:25 * k + 25]
        expect(as_int(w[0]) == mat['illum'], '%s illum' % mat['name'])
        expect(w[1:10] == [bits(x) for x in mat['Ka'] + mat['Kd'] + mat['Ks']],
               '%s colours' % mat['name'])
        for t in range(3):
            expect(w[10 + 5 * t] == 0xffffffff, '%s has no texture' % mat['name'])

    # Triangles: each file triangle once, object id = position.
    _, t = parts['triangles']
    _, tc = parts['texcoords']
    unused = list(range(len(tris)))
    for i in range(len(tris)):
        w = t[11 * i:11 * i + 11]
        expect(w[9] == i, 'object id of triangle %d' % i)
        found = None
        for k in unused:
            e = tris[k]
            if w[0:9] == [bits(c) for p in e['p'] for c in p]:
                found = k
                break
        expect(found is not None, 'triangle %d is not in the .obj file' % i)
        unused.remove(found)
        expect(w[10] == tris[found]['m'], 'material of triangle %d' % i)
        expect(tc[9 * i:9 * i + 9] == [bits(c) for p in tris[found]['t'] for c in p],
               'texture coordinates of triangle %d' % i)

    # BVH: every node's box is its subtree's exact bounds, max widened by 0.001f.
    _, n = parts['nodes']
    tri_points = [[as_float(x) for x in t[11 * i:11 * i + 9]] for i in range(len(tris))]
    seen = [0] * len(tris)

    def subtree(index, depth):
        expect(depth < 64, 'BVH deeper than 64')
        w = n[8 * index:8 * index + 8]
        children, first = as_int(w[6]), w[7]
        if children < 0:
            expect(children == -1 and first % 2 == 1, 'interior node %d' % index)
            lo1, hi1 = subtree(first, depth + 1)
            lo2, hi2 = subtree(first + 1, depth + 1)
            lo = [min(a, b) for a, b in zip(lo1, lo2)]
            hi = [max(a, b) for a, b in zip(hi1, hi2)]
        else:
            offset = first - slots[28]
            expect(children > 0 and offset % 11 == 0, 'leaf node %d' % index)
            lo, hi = [math.inf] * 3, [-math.inf] * 3
            for k in range(offset // 11, offset // 11 + children):
                seen[k] += 1
                for c in range(9):
                    lo[c % 3] = min(lo[c % 3], tri_points[k][c])
                    hi[c % 3] = max(hi[c % 3], tri_points[k][c])
        expect(w[0:3] == [bits(x) for x in lo], 'min of node %d' % index)
        expect(w[3:6] == [bits(f32(x + f32(0.001))) for x in hi], 'max of node %d' % index)
        return lo, hi

    subtree(0, 0)
    expect(seen == [1] * len(tris), 'every triangle in exactly one leaf')
    expect(reached == len(tris), 'the program reached %s triangles' % reached)

    # Camera, background, light, tables, queue.
    expect(parts['camera'][1] == camera_words(args.view, f32(1000.0)), 'camera words')
    expect(parts['background'][1] == [bits(1.0)] * 3, 'background')
    light = [bits(f32(float(x))) for x in open(args.light).read().split()]
    expect(parts['light'][1] == light, 'light')
    p = parts['permutation'][1]
    expect(p[:6] == [151, 160, 137, 91, 90, 15] and p[:256] == p[256:], 'permutation')
    expect(sorted(p[:256]) == list(range(256)), 'permutation of 0..255')
    expect(parts['hammersley'][1] == hammersley(), 'Hammersley table')
    end = slots[14]
    expect(parts['queue'] == (end, [end + 2, end + 2]), 'free-memory queue')


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--output', required=True, help="the program's printed output")
    parser.add_argument('--scene', required=True, help='directory with the Cornell box')
    parser.add_argument('--width', type=int, required=True)
    parser.add_argument('--height', type=int, required=True)
    args = parser.parse_args()
    args.obj = os.path.join(args.scene, 'CornellBox.obj')
    args.mtl = os.path.join(args.scene, 'CornellBox.mtl')
    args.view = os.path.join(args.scene, 'cornell.view')
    args.light = os.path.join(args.scene, 'cornell.light')
    try:
        check(args)
    except Failure as e:
        print('layout mismatch: %s' % e)
        return 1
    print('layout matches')
    return 0


if __name__ == '__main__':
    sys.exit(main())
