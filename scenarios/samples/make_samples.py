#!/usr/bin/env python3
"""Writes the bundled samples for `herdsim label` (standard library only, no randomness).

    python3 scenarios/samples/make_samples.py      # rewrites the files next to this script

flocks.csv -- 40 sheep (metres) meant for --comm-range 1.5: four flocks and four strays.
    block  12 sheep on a 4 x 3 lattice, spacing 1.0 m
    ring   10 sheep on a circle of radius 1.6 m (neighbours ~0.99 m apart)
    line    8 sheep on a diagonal, 1.27 m apart (an elongated flock)
    tight   6 sheep on a hexagon of radius 0.8 m
    strays  4 single sheep
  Every gap between groups is over 3.4 m, more than two 1.5 m cells, so `exact` and `grid`
  (cell size = comm range) find the same 8 flocks (4 groups + 4 strays); the script checks it.

flocks.png / flocks.pgm -- the same 32 x 24 binary image (PNG 8-bit grey 0/255; PGM plain
  P2 with maxval 1, readable as text) with shapes that tell 4- from 8-connectivity:
  a filled rectangle, a hollow square with one pixel inside it, a diagonal line, an L, a comb
  whose prongs join only at the bottom, two squares touching only at a corner, one pixel.
  8-connectivity: 8 components; 4-connectivity: 14 (the diagonal splits into 6 pixels and
  the corner-touching squares into 2).
"""
import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
COMM_RANGE = 1.5


def scene():
    groups = []
    groups.append([(2.0 + i, 2.0 + j) for j in range(3) for i in range(4)])
    groups.append([(round(12.0 + 1.6 * math.cos(2 * math.pi * k / 10), 2),
                    round(3.5 + 1.6 * math.sin(2 * math.pi * k / 10), 2)) for k in range(10)])
    groups.append([(round(2.0 + 0.9 * k, 2), round(9.0 + 0.9 * k, 2)) for k in range(8)])
    groups.append([(round(15.0 + 0.8 * math.cos(math.pi * k / 3), 2),
                    round(12.0 + 0.8 * math.sin(math.pi * k / 3), 2)) for k in range(6)])
    for stray in [(9.0, 8.0), (18.5, 6.5), (12.0, 17.0), (0.5, 16.5)]:
        groups.append([stray])
    return groups


def check_scene(groups):
    # Inside a group the sheep form one chain of neighbours; between groups every pair is far.
    for g in groups:
        reached, frontier = {0}, [0]
        while frontier:
            a = frontier.pop()
            for b in range(len(g)):
                if b not in reached and math.dist(g[a], g[b]) <= COMM_RANGE:
                    reached.add(b)
                    frontier.append(b)
        assert len(reached) == len(g), g
    gap = min(math.dist(p, q) for i, g in enumerate(groups) for h in groups[i + 1:]
              for p in g for q in h)
    assert gap > 2 * COMM_RANGE, gap
    return gap


def image():
    w, h = 32, 24
    px = [[0] * w for _ in range(h)]

    def put(x, y):
        px[y][x] = 1

    for y in range(2, 6):            # filled rectangle
        for x in range(2, 8):
            put(x, y)
    for i in range(7):               # hollow square ...
        put(12 + i, 2), put(12 + i, 8), put(12, 2 + i), put(18, 2 + i)
    put(15, 5)                       # ... with one pixel inside
    for i in range(6):               # diagonal line
        put(22 + i, 2 + i)
    for i in range(8):               # L
        put(2, 12 + i)
    for i in range(6):
        put(2 + i, 19)
    for x in range(12, 21, 2):       # comb: prongs joined only by the bottom row
        for y in range(13, 21):
            put(x, y)
    for x in range(12, 21):
        put(x, 21)
    for y in range(12, 15):          # two squares touching at one corner
        for x in range(24, 27):
            put(x, y)
    for y in range(15, 18):
        for x in range(27, 30):
            put(x, y)
    put(30, 22)                      # single pixel
    return w, h, px


def png_bytes(w, h, px):
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    raw = b"".join(b"\x00" + bytes(255 * v for v in row) for row in px)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main():
    groups = scene()
    gap = check_scene(groups)
    with open(os.path.join(HERE, "flocks.csv"), "w", newline="\n") as f:
        f.write("x,y\n")
        # Groups interleaved so that flock ids (ordered by smallest sheep index) are not
        # simply the file order.
        order = sorted(((k % len(g), gi, k) for gi, g in enumerate(groups) for k in range(len(g))))
        for _, gi, k in order:
            x, y = groups[gi][k]
            f.write(f"{x:g},{y:g}\n")
    w, h, px = image()
    with open(os.path.join(HERE, "flocks.png"), "wb") as f:
        f.write(png_bytes(w, h, px))
    with open(os.path.join(HERE, "flocks.pgm"), "w", newline="\n") as f:
        f.write(f"P2\n# herdsim sample: see make_samples.py\n{w} {h}\n1\n")
        for row in px:
            f.write(" ".join(str(v) for v in row) + "\n")
    print(f"{sum(map(len, groups))} sheep in {len(groups)} groups, smallest gap {gap:.2f} m")


if __name__ == "__main__":
    main()
