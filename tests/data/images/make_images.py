#!/usr/bin/env python3
"""Writes the procedural texture images of the tests: wood.png and marble.png (128 x 128 RGB).

Both tile seamlessly (their noise is periodic over the image), as GL_REPEAT shows them, and
are small enough to commit (< 64 KiB). Pure Python: zlib and struct only, so any Python 3
regenerates them; the noise is an integer hash, so the bytes depend on nothing but this file
(apart from math.sin/cos/sqrt, correctly rounded on every platform Facet builds on).

    python3 tests/data/images/make_images.py [OUTPUT_DIR]   (default: this script's folder)
"""
import math
import os
import struct
import sys
import zlib

SIZE = 128


def lattice(ix, iy, period, seed):
    """A value in [0, 1) per lattice point, periodic with `period` in both directions."""
    ix %= period
    iy %= period
    h = (ix * 374761393 + iy * 668265263 + seed * 2147483647) & 0xFFFFFFFF
    h = ((h ^ (h >> 13)) * 1274126177) & 0xFFFFFFFF
    h ^= h >> 16
    return (h & 0xFFFFFF) / float(1 << 24)


def value_noise(x, y, period, seed):
    """Smoothly interpolated lattice noise at (x, y) in lattice units, periodic."""
    ix, iy = math.floor(x), math.floor(y)
    fx, fy = x - ix, y - iy
    fx = fx * fx * (3 - 2 * fx)
    fy = fy * fy * (3 - 2 * fy)
    a = lattice(ix, iy, period, seed)
    b = lattice(ix + 1, iy, period, seed)
    c = lattice(ix, iy + 1, period, seed)
    d = lattice(ix + 1, iy + 1, period, seed)
    return (a + (b - a) * fx) * (1 - fy) + (c + (d - c) * fx) * fy


def fbm(u, v, octaves, seed):
    """Fractal noise at (u, v) in [0, 1)^2, periodic over the unit square, in about [0, 1)."""
    total, amplitude, norm = 0.0, 1.0, 0.0
    for octave in range(octaves):
        period = 4 << octave
        total += amplitude * value_noise(u * period, v * period, period, seed + octave)
        norm += amplitude
        amplitude *= 0.5
    return total / norm


def lerp(a, b, f):
    return tuple(x + (y - x) * f for x, y in zip(a, b))


def wood(u, v):
    # Rings across v, warped by noise and a gentle wave along u: a flat-sawn plank.
    warp = 0.9 * fbm(u, v, 4, 11) + 0.15 * math.sin(2 * math.pi * u)
    rings = 9 * v + warp
    f = rings - math.floor(rings)
    # Early wood light and soft, late wood a dark band near the ring's end.
    band = max(0.0, 1 - abs(f - 0.85) / 0.12)
    band = band * band * (3 - 2 * band)
    streak = fbm(u, v * 0.25, 3, 29)  # long fibres along u
    light, dark = (0.88, 0.68, 0.44), (0.42, 0.24, 0.11)
    return lerp(light, dark, min(1.0, 0.75 * band + 0.2 * f + 0.3 * (streak - 0.3)))


def marble(u, v):
    # Veins: a sine of a diagonal, its phase disturbed by turbulence.
    turbulence = 0.0
    for octave in range(5):
        period = 4 << octave
        turbulence += abs(value_noise(u * period, v * period, period, 53 + octave) - 0.5) / (
            1 << octave)
    phase = 2 * math.pi * (2 * u + 1 * v) + 7.0 * turbulence
    vein = abs(math.sin(phase)) ** 0.35
    base, veins = (0.94, 0.93, 0.90), (0.36, 0.39, 0.47)
    cloud = 0.06 * (fbm(u, v, 3, 71) - 0.5)
    c = lerp(veins, base, vein)
    return tuple(min(1.0, max(0.0, x + cloud)) for x in c)


def png(width, height, rows):
    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    raw = bytearray()
    for row in rows:  # filter 1 (Sub): each byte minus the one 3 bytes before it
        raw.append(1)
        for i, b in enumerate(row):
            raw.append((b - (row[i - 3] if i >= 3 else 0)) & 0xFF)
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b""))


def image(shade):
    rows = []
    for y in range(SIZE):
        row = bytearray()
        for x in range(SIZE):
            for c in shade((x + 0.5) / SIZE, (y + 0.5) / SIZE):
                row.append(int(round(255 * c)))
        rows.append(row)
    return png(SIZE, SIZE, rows)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    for name, shade in (("wood.png", wood), ("marble.png", marble)):
        data = image(shade)
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)
        print("wrote %s (%d bytes)" % (os.path.join(out, name), len(data)))


if __name__ == "__main__":
    main()
