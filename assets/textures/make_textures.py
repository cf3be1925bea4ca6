#!/usr/bin/env python3
"""Writes the project's textures (assets/textures/*.png) from code, with nothing but Python's
standard library, so that every texel can be explained. The PNGs are committed beside this file;
`make_textures.py --check` regenerates them in memory and fails if a committed file's texels
differ (the `textures` test runs it), `make_textures.py` rewrites them.

Colour images (albedo, emission) hold sRGB-encoded bytes (IEC 61966-2-1), as every image editor
and camera writes them; data images (specular strength) hold linear values, byte / 255. The README
lists which is which: the chapter must upload each with the matching internal format.
"""
import argparse
import pathlib
import struct
import sys
import zlib

HERE = pathlib.Path(__file__).resolve().parent


def png_bytes(width, height, rows):
    """An 8-bit RGBA PNG (filter 0 on every row) of `rows`: height lists of width (r, g, b, a)."""
    raw = bytearray()
    for row in rows:
        raw.append(0)
        for texel in row:
            raw.extend(texel)

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b""))


def png_texels(data):
    """The raw scanlines (filter bytes included) of a PNG written by png_bytes."""
    offset, idat = 8, b""
    while offset < len(data):
        (length,) = struct.unpack(">I", data[offset:offset + 4])
        kind = data[offset + 4:offset + 8]
        if kind == b"IDAT":
            idat += data[offset + 8:offset + 8 + length]
        offset += 12 + length
    return zlib.decompress(idat)


# The tile layout shared by the albedo, specular and emissive maps of the tiled material, so that
# the three line up: 8 x 8 tiles of 32 texels, 3 texels of grout on the low side of each.
TILE, GROUT = 32, 3


def tile_of(x, y):
    """(column, row, inside): which tile a texel belongs to and whether it is tile, not grout."""
    return x // TILE, y // TILE, (x % TILE) >= GROUT and (y % TILE) >= GROUT


def tiles_albedo(x, y):
    # Terracotta and teal glazes on a checker, each tile a little lighter towards its middle, so
    # that the gamma mistakes show on mid-tones, not only on black and white.
    column, row, inside = tile_of(x, y)
    if not inside:
        return (92, 88, 80, 255)  # grout: a mid grey in sRGB (about 0.10 linear)
    base = (196, 98, 62) if (column + row) % 2 == 0 else (52, 140, 150)
    cx, cy = (x % TILE) - (GROUT + TILE) / 2, (y % TILE) - (GROUT + TILE) / 2
    lift = max(0.0, 1.0 - (cx * cx + cy * cy) / 200.0) * 24
    return tuple(min(255, round(c + lift)) for c in base) + (255,)


def tiles_specular(x, y):
    # Linear specular strength: glazed tiles shine (teal 0.9, terracotta 0.5), grout is matte.
    column, row, inside = tile_of(x, y)
    if not inside:
        return (8, 8, 8, 255)
    s = 128 if (column + row) % 2 == 0 else 230
    return (s, s, s, 255)


def tiles_emissive(x, y):
    # sRGB emission: a warm glowing disc in every fourth tile (light no light source gave); black
    # elsewhere adds nothing.
    column, row, inside = tile_of(x, y)
    if not inside or (column % 2, row % 2) != (1, 0):
        return (0, 0, 0, 255)
    cx, cy = (x % TILE) - (GROUT + TILE) / 2, (y % TILE) - (GROUT + TILE) / 2
    if cx * cx + cy * cy > 36:
        return (0, 0, 0, 255)
    return (255, 170, 60, 255)


def checker_fine(x, y):
    # 4-texel black and white checks: the finest pattern that still reads as a checker when
    # magnified, and the one that aliases worst when minified (its mip average is mid grey).
    return (255, 255, 255, 255) if ((x // 4) + (y // 4)) % 2 == 0 else (0, 0, 0, 255)


def gray_ramp(x, y):
    # 16 steps of sRGB grey, 0, 17, ..., 255: under a light of 1 the right pipeline gives back
    # exactly these bytes, and each wrong one moves them by a known curve (the book's figure).
    return (17 * (x // 16),) * 3 + (255,)


TEXTURES = {
    # name: (width, height, texel function)
    "tiles_albedo.png": (256, 256, tiles_albedo),
    "tiles_specular.png": (256, 256, tiles_specular),
    "tiles_emissive.png": (256, 256, tiles_emissive),
    "checker_fine.png": (256, 256, checker_fine),
    "gray_ramp.png": (256, 16, gray_ramp),
}


def render(width, height, texel):
    return png_bytes(width, height, [[texel(x, y) for x in range(width)] for y in range(height)])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="compare the committed files with what this script makes")
    parser.add_argument("--out", type=pathlib.Path, default=HERE, help="folder to write to")
    args = parser.parse_args()
    failed = False
    for name, (width, height, texel) in TEXTURES.items():
        data = render(width, height, texel)
        path = args.out / name
        if not args.check:
            path.write_bytes(data)
            continue
        if not path.exists():
            print(f"{path}: missing; run {pathlib.Path(__file__).name} to make it", file=sys.stderr)
            failed = True
        elif png_texels(path.read_bytes()) != png_texels(data):
            print(f"{path}: its texels differ from what {pathlib.Path(__file__).name} makes; "
                  "rerun it (or fix the script) and commit both", file=sys.stderr)
            failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
