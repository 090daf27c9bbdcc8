#!/usr/bin/env python3
"""Writes the poster textures used by the indoor worlds (worlds/textures/*.png).

Standard library only: the PNG writer is zlib + struct. Every texture is a
256 x 256 8-bit RGB image with a bold pattern and a hue of its own, so that
colour-aware scan matching and the camera have distinct things to lock onto.
Patterns are deliberately asymmetric where cheap (offset blocks, one-sided
gradients) so a poster seen mirrored or rotated does not look the same.

Usage: python3 tools/make_textures.py [output_dir]   (default: worlds/textures)
Deterministic: running it twice writes byte-identical files.
"""

import math
import os
import struct
import sys
import zlib

SIZE_PX = 256


def write_png(path, width_px, height_px, pixel_fn):
    """pixel_fn(x, y) -> (r, g, b) in 0..255; y = 0 is the top row."""
    raw = bytearray()
    for y in range(height_px):
        row = bytearray()
        for x in range(width_px):
            r, g, b = pixel_fn(x, y)
            row += bytes((int(r) & 255, int(g) & 255, int(b) & 255))
        # PNG filter 1 (Sub): each byte minus the byte 3 to its left. Keeps
        # gradients small after deflate; flat patterns compress either way.
        filtered = bytearray(len(row))
        for i, value in enumerate(row):
            left = row[i - 3] if i >= 3 else 0
            filtered[i] = (value - left) & 255
        raw += b"\x01" + filtered

    def chunk(tag, data):
        body = tag + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width_px, height_px, 8, 2, 0, 0, 0)  # 8-bit RGB
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def mix(a, b, t):
    return tuple(a[i] + (b[i] - a[i]) * t for i in range(3))


def hsv(h, s, v):
    """h in [0, 1), s and v in [0, 1] -> rgb 0..255."""
    i = int(h * 6.0) % 6
    f = h * 6.0 - int(h * 6.0)
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    rgb = [(v, t, p), (q, v, p), (p, v, t), (p, q, v), (t, p, v), (v, p, q)][i]
    return tuple(255 * c for c in rgb)


RED, WHITE, BLACK = (220, 30, 30), (245, 245, 240), (20, 20, 25)
BLUE, YELLOW, GREEN = (25, 70, 200), (250, 210, 20), (30, 170, 60)
ORANGE, PURPLE, MAGENTA = (245, 130, 20), (120, 40, 160), (220, 30, 170)
CYAN, TEAL, LIME, NAVY = (20, 200, 220), (0, 128, 128), (160, 230, 30), (20, 30, 90)


def stripes_red(x, y):
    # Vertical stripes of unequal width: red, white, dark red.
    band = (x // 16) % 5
    return [RED, RED, WHITE, (120, 10, 10), WHITE][band]


def checker_blue_yellow(x, y):
    # 8 x 8 checkerboard with one odd red square marking the top-left corner.
    cx, cy = x // 32, y // 32
    if cx == 0 and cy == 0:
        return RED
    return BLUE if (cx + cy) % 2 == 0 else YELLOW


def rings_green(x, y):
    # Concentric rings around an off-centre point.
    d = math.hypot(x - 96, y - 112)
    return GREEN if int(d // 14) % 2 == 0 else (230, 250, 210)


def gradient_orange_purple(x, y):
    # Diagonal gradient orange -> purple with a white bar near the bottom.
    if 200 <= y < 216:
        return WHITE
    return mix(ORANGE, PURPLE, (x + y) / (2.0 * (SIZE_PX - 1)))


def blocks_mondrian(x, y):
    # Colour blocks separated by thick black lines, deliberately asymmetric.
    if 90 <= x < 100 or 170 <= y < 180 or (x >= 100 and 60 <= y < 70) or (x >= 200 and x < 210 and y >= 180):
        return BLACK
    if x < 90 and y < 170:
        return RED
    if x >= 100 and y < 60:
        return YELLOW
    if x >= 100 and 70 <= y < 170:
        return WHITE
    if x < 90:
        return BLUE
    return YELLOW if x >= 210 else WHITE


def dots_magenta(x, y):
    # Magenta polka dots on cyan, every other row shifted by half a period.
    row = y // 32
    ox = 16 if row % 2 else 0
    dx = (x + ox) % 32 - 16
    dy = y % 32 - 16
    return MAGENTA if dx * dx + dy * dy < 100 else CYAN


def diagonal_teal_orange(x, y):
    # 45-degree stripes teal / orange.
    return TEAL if ((x + y) // 24) % 2 == 0 else ORANGE


def chevrons_lime_navy(x, y):
    # Horizontal chevrons (V shapes pointing down).
    v = (y + abs(x - 128)) // 20
    return LIME if v % 2 == 0 else NAVY


def wheel_rainbow(x, y):
    # Hue wheel: twelve saturated sectors around the centre, black hub.
    dx, dy = x - 128, y - 128
    if dx * dx + dy * dy < 18 * 18:
        return BLACK
    angle = (math.atan2(dy, dx) / (2 * math.pi)) % 1.0
    return hsv(int(angle * 12) / 12.0, 0.9, 0.95)


def grid_cyan(x, y):
    # Thin cyan grid on dark navy with a pink horizontal bar near the top.
    if 24 <= y < 40:
        return (250, 120, 170)
    return CYAN if x % 32 < 4 or y % 32 < 4 else NAVY


TEXTURES = {
    "stripes_red": stripes_red,
    "checker_blue_yellow": checker_blue_yellow,
    "rings_green": rings_green,
    "gradient_orange_purple": gradient_orange_purple,
    "blocks_mondrian": blocks_mondrian,
    "dots_magenta": dots_magenta,
    "diagonal_teal_orange": diagonal_teal_orange,
    "chevrons_lime_navy": chevrons_lime_navy,
    "wheel_rainbow": wheel_rainbow,
    "grid_cyan": grid_cyan,
}


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "worlds", "textures")
    os.makedirs(out_dir, exist_ok=True)
    for name, fn in TEXTURES.items():
        path = os.path.join(out_dir, name + ".png")
        write_png(path, SIZE_PX, SIZE_PX, fn)
        print(f"{path}: {os.path.getsize(path)} bytes")


if __name__ == "__main__":
    main()
