#!/usr/bin/env python3
"""Writes the height map and the tangent-space normal map of gallery scene 36 (no dependencies).

The height is h(u, v) = 1/2 + 1/2 cos(2 pi 16 u) cos(2 pi 8 v), 512 x 256 texels, 8-bit grey:
dimples in rows, as on a golf ball. The normal map holds the same surface's normals in tangent
space, n = normalize(-g dh/du, -g dh/dv, 1) with g = 0.005, as (n + 1) / 2 in RGB (+x toward +u,
+y toward +v, the image's top row at v = 1).
Usage: tools/bump-textures.py scenes/models
"""
import math
import struct
import sys
import zlib


def png(path, width, height, channels, rows):
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff))
    colour = {1: 0, 3: 2}[channels]
    raw = b"".join(b"\0" + bytes(row) for row in rows)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, colour, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


W, H, G = 512, 256, 0.005


def h(u, v):
    return 0.5 + 0.5 * math.cos(2 * math.pi * 16 * u) * math.cos(2 * math.pi * 8 * v)


def gradient(u, v):
    du = -0.5 * 2 * math.pi * 16 * math.sin(2 * math.pi * 16 * u) * math.cos(2 * math.pi * 8 * v)
    dv = -0.5 * 2 * math.pi * 8 * math.cos(2 * math.pi * 16 * u) * math.sin(2 * math.pi * 8 * v)
    return du, dv


def main(folder):
    heights, normals = [], []
    for y in range(H):
        v = 1 - (y + 0.5) / H
        hrow, nrow = [], []
        for x in range(W):
            u = (x + 0.5) / W
            hrow.append(round(255 * h(u, v)))
            du, dv = gradient(u, v)
            n = (-G * du, -G * dv, 1.0)
            length = math.sqrt(sum(c * c for c in n))
            nrow.extend(round(255 * (c / length + 1) / 2) for c in n)
        heights.append(hrow)
        normals.append(nrow)
    png(folder + "/dimples-height.png", W, H, 1, heights)
    png(folder + "/dimples-normal.png", W, H, 3, normals)


if __name__ == "__main__":
    main(sys.argv[1])
