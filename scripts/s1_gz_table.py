#!/usr/bin/env python3
"""Righting-arm table of the S1 Supramax (sim_core/hull/supramax.cpp), reproducible.

Method (an estimate, not a stability-booklet value): prismatic hull with the midship section
(breadth B, depth D, bilge radius R, flat deck, no camber, no sheer, hatch coamings and hatch
covers not counted as buoyant). For each heel the waterline is moved until the submerged
section area equals the upright one (constant displacement), and GZ is the horizontal distance
from G to the centroid of the submerged area. KN = GZ + KG sin(phi). Pure standard library.
Usage: python3 scripts/s1_gz_table.py [KG]
"""
import math
import sys

B, D, T, R = 32.26, 18.0, 12.8, 2.0  # [m] as in supramax.cpp
KG = float(sys.argv[1]) if len(sys.argv) > 1 else 10.58


def section():
    pts = []
    n = 24
    # starboard bilge arc, centre (-B/2 + R, R), from bottom to side
    for i in range(n + 1):
        a = -math.pi / 2 - (math.pi / 2) * i / n
        pts.append((-B / 2 + R + R * math.cos(a), R + R * math.sin(a)))
    pts.append((-B / 2, D))
    pts.append((B / 2, D))
    for i in range(n + 1):
        a = 0.0 - (math.pi / 2) * i / n
        pts.append((B / 2 - R + R * math.cos(a), R + R * math.sin(a)))
    return pts[::-1]  # counter-clockwise


def clip_below(poly, level):
    out = []
    for i in range(len(poly)):
        p, q = poly[i], poly[(i + 1) % len(poly)]
        pin, qin = p[1] <= level, q[1] <= level
        if pin:
            out.append(p)
        if pin != qin:
            t = (level - p[1]) / (q[1] - p[1])
            out.append((p[0] + t * (q[0] - p[0]), level))
    return out


def area_centroid(poly):
    a = cy = cz = 0.0
    for i in range(len(poly)):
        (y0, z0), (y1, z1) = poly[i], poly[(i + 1) % len(poly)]
        c = y0 * z1 - y1 * z0
        a += c
        cy += (y0 + y1) * c
        cz += (z0 + z1) * c
    a *= 0.5
    return a, cy / (6 * a), cz / (6 * a)


def heeled(poly, phi):
    c, s = math.cos(phi), math.sin(phi)
    return [(c * y - s * z, s * y + c * z) for (y, z) in poly]


sec = section()
a0, _, kb0 = area_centroid(clip_below(sec, T))
print("KM from the 1 deg point:", end=" ")
for deg in [1] + list(range(0, 185, 5)):
    phi = math.radians(deg)
    h = heeled(sec, phi)
    lo, hi = min(p[1] for p in h), max(p[1] for p in h)
    if deg == 180:
        print(f"{deg:3d} deg  GZ {0.0:7.3f}  KN {0.0:7.3f}")
        continue
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if area_centroid(clip_below(h, mid))[0] < a0:
            lo = mid
        else:
            hi = mid
    _, yb, _ = area_centroid(clip_below(h, 0.5 * (lo + hi)))
    yg = -math.sin(phi) * KG  # G on the centreline at height KG, heeled
    gz = yg - yb
    if deg == 1:
        print(f"{gz / math.sin(phi) + KG:.3f} m")
        continue
    print(f"{deg:3d} deg  GZ {gz:7.3f}  KN {gz + KG * math.sin(phi):7.3f}")
print(f"section area {a0:.2f} m^2, KB {kb0:.3f} m")
