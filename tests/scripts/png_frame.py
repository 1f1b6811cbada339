"""Reads back a one-panel PNG that mobsh drew, for figure tests.

frame(PNG) decodes the picture (8-bit, non-interlaced, grey/RGB/RGBA: what
Cairo and gnuplot's pngcairo write) and finds the main panel's frame from
its pixels, the way tests/test_render.c's frame_from_pixels does: the
outermost rows and columns whose longest run of ink (luma < 200) is at
least 90 % of the longest such run.  It returns (left, top, right,
bottom) as fractions of the picture, pixel centres, so that the same
figure at two dpi can be compared.

Run as `python3 png_frame.py A.png B.png TOL` it exits non-zero, naming
the side, when a side of the frame moves by more than TOL between them.
"""
import struct
import sys
import zlib

CHANNELS = {0: 1, 2: 3, 6: 4}  # PNG colour type -> samples per pixel


def _chunks(blob):
    pos = 8
    while pos < len(blob):
        n, kind = struct.unpack(">I4s", blob[pos:pos + 8])
        yield kind, blob[pos + 8:pos + 8 + n]
        pos += 12 + n


def _paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else b if pb <= pc else c


def _unfilter(raw, w, h, bpp):
    """The scanlines of the decompressed stream, PNG filters undone."""
    stride, rows, prev, pos = w * bpp, [], bytearray(w * bpp), 0
    for _ in range(h):
        kind, line = raw[pos], bytearray(raw[pos + 1:pos + 1 + stride])
        pos += 1 + stride
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            line[i] = (line[i] + (0, a, b, (a + b) // 2, _paeth(a, b, c))[kind]) & 255
        rows.append(line)
        prev = line
    return rows


def decode(path):
    """(width, height, ink) with ink[y][x] true where the luma is < 200."""
    blob = open(path, "rb").read()
    assert blob[:8] == b"\x89PNG\r\n\x1a\n", path + " is not a PNG"
    idat = b""
    for kind, body in _chunks(blob):
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, lace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and ctype in CHANNELS and lace == 0, (depth, ctype, lace)
        elif kind == b"IDAT":
            idat += body
    bpp = CHANNELS[ctype]
    rows = _unfilter(zlib.decompress(idat), w, h, bpp)
    ink = []
    for line in rows:
        if bpp == 1:
            ink.append([v < 200 for v in line])
            continue
        r, g, b = line[0::bpp], line[1::bpp], line[2::bpp]
        # Transparent pixels are background; luma as test_render.c's.
        alpha = line[3::bpp] if bpp == 4 else [255] * w
        ink.append([al > 127 and (3 * rr + 6 * gg + bb) // 10 < 200
                    for rr, gg, bb, al in zip(r, g, b, alpha)])
    return w, h, ink


def _longest_run(cells):
    best = run = 0
    for c in cells:
        run = run + 1 if c else 0
        best = max(best, run)
    return best


def _sides(runs):
    top = max(runs)
    hits = [i for i, r in enumerate(runs) if r >= 0.9 * top]
    n = len(runs)
    return (hits[0] + 0.5) / n, (hits[-1] + 0.5) / n


def frame(path):
    """The frame's (left, top, right, bottom) as fractions of the picture."""
    w, h, ink = decode(path)
    top, bottom = _sides([_longest_run(row) for row in ink])
    left, right = _sides([_longest_run([ink[y][x] for y in range(h)]) for x in range(w)])
    return left, top, right, bottom


def main(a, b, tol):
    fa, fb = frame(a), frame(b)
    bad = [(name, x, y) for name, x, y in zip(("left", "top", "right", "bottom"), fa, fb)
           if abs(x - y) > float(tol)]
    for name, x, y in bad:
        print("frame %s at %.4f of %s, %.4f of %s" % (name, x, a, y, b))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
