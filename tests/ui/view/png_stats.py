#!/usr/bin/env python3
"""Statistics of an RGB(A) PNG with the standard library only: size, grey-level standard deviation,
and the shares of strongly red pixels (the conflict highlight), of green ones (free insertion
directions), of bright yellow ones (parts that rattle), of warm white ones (printed bodies of the
export preview) and of red-tinted, unsaturated ones (a translucent red solid over the scene: a
colliding sweep). Usage: png_stats.py FILE [x0 y0 x1 y1] prints
"width height stddev red green yellow print tint" (optionally over a crop, fractions of width/height)."""
import struct, sys, zlib

def read_png(path):
    data = open(path, 'rb').read()
    assert data[:8] == b'\x89PNG\r\n\x1a\n', 'not a PNG'
    pos, idat, w, h, ctype = 8, b'', 0, 0, 0
    while pos < len(data):
        n, = struct.unpack('>I', data[pos:pos + 4]); kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + n]; pos += 12 + n
        if kind == b'IHDR':
            w, h, depth, ctype = struct.unpack('>IIBB', body[:10])
            assert depth == 8 and ctype in (2, 6), 'only 8-bit RGB/RGBA'
        elif kind == b'IDAT':
            idat += body
    bpp = 4 if ctype == 6 else 3
    raw = zlib.decompress(idat); stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]; line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0; b = prev[i]; c = prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line); prev = line
    return w, h, bpp, rows

def main():
    w, h, bpp, rows = read_png(sys.argv[1])
    x0, y0, x1, y1 = (float(v) for v in sys.argv[2:6]) if len(sys.argv) >= 6 else (0, 0, 1, 1)
    xs, xe, ys, ye = int(x0 * w), int(x1 * w), int(y0 * h), int(y1 * h)
    n = s = s2 = red = green = yellow = printed = tint = 0
    for y in range(ys, ye, 2):
        line = rows[y]
        for x in range(xs, xe, 2):
            r, g, b = line[x * bpp], line[x * bpp + 1], line[x * bpp + 2]
            v = 0.299 * r + 0.587 * g + 0.114 * b
            n += 1; s += v; s2 += v * v
            if r > 150 and r > 1.8 * g and r > 1.8 * b: red += 1
            elif r >= 90 and r > 1.3 * g and r > 1.3 * b: tint += 1
            if g > 140 and g > 1.5 * r and g > 1.5 * b: green += 1
            if r > 170 and g > 150 and b < 0.45 * min(r, g): yellow += 1
            if r > 185 and g > 175 and b > 140 and 8 <= r - b <= 70 and abs(r - g) < 25: printed += 1
    mean = s / n
    print(w, h, round(max(0.0, s2 / n - mean * mean) ** 0.5, 2), round(red / n, 5), round(green / n, 5),
          round(yellow / n, 5), round(printed / n, 5), round(tint / n, 5))

main()
