#!/usr/bin/python3
"""Reads what printer screens and print hosts take from a G-code file, with the standard
library alone, and prints what the end-to-end test compares:
- thumbnail W H LEN COLOUR OPAQUE: each `; thumbnail begin` block, its base64 decoded, the
  PNG's IHDR size and colour type, every chunk's CRC checked, the opaque pixels counted
  (an error if the block's LEN or the PNG is wrong);
- progress N FIRST LAST MONOTONE: the M73 P<percent> R<minutes> lines, whether P never
  falls and R never rises;
- objects N / object NAME PATHS INSIDE: the objects defined (Klipper's
  EXCLUDE_OBJECT_DEFINE or M486 T), and per object the extrusions inside its blocks and
  how many of their points lie inside its POLYGON (Klipper);
- outside K: extrusions of the layers outside any object block that are not the skirt.
"""
import base64, json, re, struct, sys, zlib


def png_info(data):
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit("error: thumbnail is not a PNG")
    pos, idat = 8, b""
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])[0] != zlib.crc32(kind + body):
            raise SystemExit(f"error: thumbnail chunk {kind} has a bad CRC")
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = 4 * w + 1
    opaque = sum(1 for r in range(h) for x in range(w) if raw[r * stride + 1 + 4 * x + 3] > 0)
    return w, h, colour, opaque


def on_edge(poly, x, y, tol=1e-3):
    for i in range(len(poly)):
        (x1, y1), (x2, y2) = poly[i], poly[i - 1]
        dx, dy = x2 - x1, y2 - y1
        t = max(0.0, min(1.0, ((x - x1) * dx + (y - y1) * dy) / (dx * dx + dy * dy or 1)))
        if ((x1 + t * dx - x) ** 2 + (y1 + t * dy - y) ** 2) ** 0.5 < tol:
            return True
    return False


def inside(poly, x, y):
    """Inside the polygon, or on its boundary (the hull's vertices are path points, written
    to 1 µm)."""
    if on_edge(poly, x, y):
        return True
    c = False
    for i in range(len(poly)):
        (x1, y1), (x2, y2) = poly[i], poly[i - 1]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            c = not c
    return c


lines = open(sys.argv[1]).read().splitlines()
i = 0
while i < len(lines):
    m = re.match(r"^; thumbnail begin (\d+)x(\d+) (\d+)$", lines[i])
    if m:
        text = ""
        i += 1
        while lines[i] != "; thumbnail end":
            if not lines[i].startswith("; ") or len(lines[i]) > 80:
                raise SystemExit(f"error: line {i + 1}: not a base64 line of at most 78 characters")
            text += lines[i][2:]
            i += 1
        if len(text) != int(m.group(3)):
            raise SystemExit(f"error: thumbnail {m.group(1)}x{m.group(2)}: {len(text)} characters, header says {m.group(3)}")
        w, h, colour, opaque = png_info(base64.b64decode(text))
        print("thumbnail", w, h, m.group(3), colour, opaque)
    i += 1

progress = [(int(a), int(b)) for a, b in re.findall(r"^M73 P(\d+) R(\d+)$", "\n".join(lines), re.M)]
monotone = all(p1 <= p2 and r1 >= r2 for (p1, r1), (p2, r2) in zip(progress, progress[1:]))
if progress:
    print("progress", len(progress), "P%dR%d" % progress[0], "P%dR%d" % progress[-1], "yes" if monotone else "no")

polygons, count = {}, None
for line in lines:
    m = re.match(r"^EXCLUDE_OBJECT_DEFINE NAME=(\S+) CENTER=\S+ POLYGON=(\S+)$", line)
    if m:
        polygons[m.group(1)] = json.loads(m.group(2))
    m = re.match(r"^M486 T(\d+)$", line)
    if m:
        count = int(m.group(1))
print("objects", len(polygons) if polygons else count or 0)

current, kind, stats, outside = None, None, {}, 0
first_layer = next((k for k, line in enumerate(lines) if line == ";LAYER_CHANGE"), len(lines))
for line in lines[first_layer:]:  # the start template's prime line is no object's
    m = re.match(r"^(?:EXCLUDE_OBJECT_START NAME=|; printing object )(\S+)$", line)
    if m:
        current = m.group(1)
        continue
    if re.match(r"^(?:EXCLUDE_OBJECT_END NAME=|; stop printing object )", line):
        current = None
        continue
    if line.startswith(";TYPE:"):
        kind = line[6:]
    m = re.match(r"^G1 X(\S+) Y(\S+) E", line)
    if m:
        x, y = float(m.group(1)), float(m.group(2))
        if current is None:
            outside += kind != "Skirt"
            continue
        s = stats.setdefault(current, [0, 0])
        s[0] += 1
        s[1] += current not in polygons or inside(polygons[current], x, y)
for name in sorted(stats):
    print("object", name, stats[name][0], stats[name][1])
print("outside", outside)
