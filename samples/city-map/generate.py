#!/usr/bin/env python3
"""Draws samples/city-map/scene.svg: a city map with hundreds of raised buildings.

A river with a gradient, parks with radial gradients, a street grid cut by a diagonal avenue,
blocks filled with building footprints (rectangles, L shapes, courtyard blocks), each a path
with data-height, and trees as small raised circles. Deterministic (a fixed seed): run it
again and the same document comes out. Usage: generate.py [OUT.svg]
"""
import math
import random
import sys

W, H = 1600, 1000
rng = random.Random(2026)
out = []
put = out.append

put(f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {W} {H}" width="{W}" height="{H}">')
put('<defs>'
    '<linearGradient id="river" x1="0" y1="0" x2="1" y2="1">'
    '<stop offset="0" stop-color="#7fb2d6"/><stop offset="1" stop-color="#4f86b8"/></linearGradient>'
    '<radialGradient id="park" cx="0.5" cy="0.5" r="0.6">'
    '<stop offset="0" stop-color="#a7cf8e"/><stop offset="1" stop-color="#7fae6a"/></radialGradient>'
    '<radialGradient id="crown" cx="0.35" cy="0.35" r="0.7">'
    '<stop offset="0" stop-color="#6fa35a"/><stop offset="1" stop-color="#3d6e34"/></radialGradient>'
    '<linearGradient id="roofA" x1="0" y1="0" x2="1" y2="1">'
    '<stop offset="0" stop-color="#d9cbb4"/><stop offset="1" stop-color="#b9a88e"/></linearGradient>'
    '<linearGradient id="roofB" x1="0" y1="0" x2="0" y2="1">'
    '<stop offset="0" stop-color="#c9b8a6"/><stop offset="1" stop-color="#a8917c"/></linearGradient>'
    '</defs>')
put(f'<rect width="{W}" height="{H}" fill="#ece6da"/>')

# The river: a band across the lower left.
def river_y(x):
    return 760 + 90 * math.sin(x / 260.0)
top = " ".join(f"L{x:.0f} {river_y(x) - 45:.1f}" for x in range(0, W + 1, 40))
bottom = " ".join(f"L{x:.0f} {river_y(x) + 45:.1f}" for x in range(W, -1, -40))
put(f'<path d="M0 {river_y(0) - 45:.1f} {top} {bottom} Z" fill="url(#river)"/>')

# Streets: a grid with an avenue at 30 degrees; blocks between them.
block, street = 118, 22
avenue = lambda x: 120 + x * math.tan(math.radians(24))
put('<g id="streets" fill="none" stroke="#f8f5ef" stroke-linecap="square">')
for gx in range(0, W + 1, block):
    put(f'<path d="M{gx} 0 V{H}" stroke-width="{street}"/>')
for gy in range(0, H + 1, block):
    put(f'<path d="M0 {gy} H{W}" stroke-width="{street}"/>')
put(f'<path d="M0 {avenue(0):.1f} L{W} {avenue(W):.1f}" stroke-width="30"/>')
put('</g>')

parks = {(3, 2), (4, 2), (9, 5), (10, 5), (1, 5)}
buildings = trees = 0
roofs = ["#cfc3b1", "#bfb2a2", "url(#roofA)", "url(#roofB)", "#c8b9a0", "#b6aa9b"]
put('<g id="buildings" stroke="#8f8373" stroke-width="0.8">')
for bx in range(W // block):
    for by in range(H // block):
        x0, y0 = bx * block + street / 2 + 3, by * block + street / 2 + 3
        size = block - street - 6
        cx, cy = x0 + size / 2, y0 + size / 2
        if abs(cy - river_y(cx)) < 110:
            continue  # the river and its banks
        if (bx, by) in parks:
            put(f'<rect x="{x0}" y="{y0}" width="{size}" height="{size}" rx="6" fill="url(#park)" stroke="none"/>')
            for _ in range(7):
                tx, ty = x0 + rng.uniform(10, size - 10), y0 + rng.uniform(10, size - 10)
                r = rng.uniform(5, 9)
                put(f'<circle id="tree{trees}" cx="{tx:.1f}" cy="{ty:.1f}" r="{r:.1f}" fill="url(#crown)" stroke="none" data-height="{rng.uniform(8, 14):.1f}"/>')
                trees += 1
            continue
        # Split the block into 2 x 2 or 3 x 2 lots; each lot one footprint.
        nx, ny = rng.choice([(2, 2), (3, 2), (2, 3)])
        lw, lh = size / nx, size / ny
        for i in range(nx):
            for j in range(ny):
                lx, ly = x0 + i * lw + 2, y0 + j * lh + 2
                w, h = lw - 4, lh - 4
                mid = (lx + w / 2, ly + h / 2)
                if abs(mid[1] - avenue(mid[0])) < 22:
                    continue  # the avenue runs through this lot
                z = rng.choice([6, 8, 10, 12, 16, 22, 30]) * rng.uniform(0.8, 1.2)
                fill = rng.choice(roofs)
                kind = rng.random()
                if kind < 0.55:
                    d = f"M{lx:.1f} {ly:.1f}h{w:.1f}v{h:.1f}h{-w:.1f}z"
                elif kind < 0.85:  # an L
                    a, b = w * rng.uniform(0.4, 0.6), h * rng.uniform(0.4, 0.6)
                    d = f"M{lx:.1f} {ly:.1f}h{w:.1f}v{b:.1f}h{-(w - a):.1f}v{h - b:.1f}h{-a:.1f}z"
                else:  # a courtyard block
                    m = min(w, h) * 0.3
                    d = (f"M{lx:.1f} {ly:.1f}h{w:.1f}v{h:.1f}h{-w:.1f}z"
                         f"M{lx + m:.1f} {ly + m:.1f}v{h - 2 * m:.1f}h{w - 2 * m:.1f}v{-(h - 2 * m):.1f}z")
                put(f'<path id="bldg{buildings}" d="{d}" fill="{fill}" fill-rule="evenodd" data-height="{z:.1f}"/>')
                buildings += 1
put('</g>')
# A tower of glass on the avenue, and the street names.
put(f'<rect id="glass-tower" x="700" y="{avenue(720) - 70:.1f}" width="40" height="40" fill="#9cc7d8" opacity="0.6" stroke="#58798a" data-height="60"/>')
put('<g font-family="sans-serif" font-size="14" fill="#6b6257">'
    f'<text x="40" y="{river_y(40) + 5:.0f}" fill="#e8f1f8" font-style="italic">River Dlls</text>'
    f'<text x="900" y="{avenue(900) + 5:.0f}" transform="rotate(24 900 {avenue(900):.0f})">Gel Avenue</text>'
    '</g>')
put('</svg>')
svg = "\n".join(out) + "\n"
path = sys.argv[1] if len(sys.argv) > 1 else __file__.rsplit("/", 1)[0] + "/scene.svg"
with open(path, "w") as f:
    f.write(svg)
print(f"wrote {path}: {buildings} buildings, {trees} trees")
