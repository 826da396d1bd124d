#!/usr/bin/env python3
"""Recompresses PNGs in place (stdlib only), for the screenshots kept in docs/images.

The app's PNG writer stores its pixels uncompressed (stored deflate blocks: no zlib dependency),
about 4.8 MB for a 1400x860 screenshot. This re-encodes the same pixels with the "Up" filter and
zlib level 9; the image is unchanged, which the script confirms by decoding both.

  tools/png_compact.py docs/images/*.png
"""
import struct
import sys
import zlib


def chunks(data):
    pos = 8
    while pos < len(data):
        (n,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        yield kind, data[pos + 8:pos + 8 + n]
        pos += 12 + n


def pixels(data):
    """Rows of raw bytes (8-bit RGB or RGBA, non-interlaced), filters undone."""
    ihdr = next(body for kind, body in chunks(data) if kind == b"IHDR")
    w, h, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", ihdr)
    if depth != 8 or color not in (2, 6) or interlace:
        raise ValueError("only 8-bit RGB/RGBA non-interlaced PNGs")
    bpp = 3 if color == 2 else 4
    raw = zlib.decompress(b"".join(body for kind, body in chunks(data) if kind == b"IDAT"))
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
            elif f != 0:
                raise ValueError(f"unknown filter {f}")
        rows.append(bytes(line))
        prev = line
    return ihdr, rows


def chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)


def encode(ihdr, rows):
    out, prev = bytearray(), bytes(len(rows[0]))
    for r in rows:  # "Up": flat areas and vertical gradients become runs of zeros
        out.append(2)
        out.extend(bytes((x - y) & 255 for x, y in zip(r, prev)))
        prev = r
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(bytes(out), 9)) + chunk(b"IEND", b"")


def main():
    for path in sys.argv[1:]:
        data = open(path, "rb").read()
        ihdr, rows = pixels(data)
        new = encode(ihdr, rows)
        if pixels(new)[1] != rows:
            sys.exit(f"{path}: re-encoding changed the pixels; left as it was")
        if len(new) < len(data):
            open(path + ".tmp", "wb").write(new)
            import os
            os.replace(path + ".tmp", path)
        print(f"{path}: {len(data)} -> {min(len(new), len(data))} bytes")


if __name__ == "__main__":
    main()
