#!/usr/bin/python3
"""Writes maze.png, the floor plan of bitmap-maze.yaml: 400 x 400 pixels at 0.1 m per pixel
(a 40 x 40 m arena). Black (0) pixels are walls, white (255) free floor. Three staggered
walls with gaps make the flock zig-zag from the top-right to the goal in the bottom-left.
Standard library only: python3 scenarios/maps/make_maze.py"""
import os
import struct
import zlib

W = H = 400
img = [[255] * W for _ in range(H)]  # img[row][col], row 0 = top of the image


def wall(x0, y0, x1, y1):
    """Blocks world metres [x0, x1] x [y0, y1] (y up; the image's bottom row is y = 0)."""
    for y in range(int(y0 * 10), int(y1 * 10)):
        for x in range(int(x0 * 10), int(x1 * 10)):
            img[H - 1 - y][x] = 0


wall(0, 27, 26, 28)    # upper wall, gap on the right (26..40 m)
wall(14, 17, 40, 18)   # middle wall, gap on the left (0..14 m)
wall(20, 6, 21, 17)    # a short spur below the middle wall
for cx, cy in ((32, 34), (8, 22), (30, 10)):  # square pillars, 1.2 m
    wall(cx - 0.6, cy - 0.6, cx + 0.6, cy + 0.6)


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


raw = b"".join(b"\x00" + bytes(row) for row in img)
png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 0, 0, 0, 0)) +
       chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "maze.png"), "wb") as out:
    out.write(png)
