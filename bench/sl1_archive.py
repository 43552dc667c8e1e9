"""Reading resin archives (.sl1/.sl1s) with the standard library alone: entry names,
config.ini keys and layer images thresholded at 50 % as bit masks, and the per-layer
intersection over union of two archives. Used by bench/sl1_compare.py and the ctest
tests/apps/check_sl1.py."""
import struct, zipfile, zlib

LAYER_THRESHOLD = 128  # 50 % of 255: PrusaSlicer's own cut for a solid pixel


def png_grey(data, name):
    """(width, height, rows bytes) of an 8-bit greyscale PNG whose rows are unfiltered."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{name}: not a PNG")
    pos, idat, width = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour != 0:
                raise ValueError(f"{name}: bit depth {depth}, colour type {colour}, expected 8-bit greyscale")
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = width + 1
    if len(raw) != stride * height:
        raise ValueError(f"{name}: {len(raw)} bytes of rows, expected {stride * height}")
    filters = set(raw[0::stride])
    if filters != {0}:
        raise ValueError(f"{name}: row filters {sorted(filters)}, expected none (0)")
    rows = b"".join(raw[r * stride + 1:(r + 1) * stride] for r in range(height))
    return width, height, rows


_THRESHOLD = bytes(1 if v >= LAYER_THRESHOLD else 0 for v in range(256))


def mask(rows):
    """The image as one integer, a byte 1 per solid pixel."""
    return int.from_bytes(rows.translate(_THRESHOLD), "little")


def popcount(x):
    return bin(x).count("1")


class Archive:
    def __init__(self, path):
        self.path = path
        self.zip = zipfile.ZipFile(path)
        self.names = self.zip.namelist()
        self.config = dict(l.split(" = ", 1) for l in self.zip.read("config.ini").decode().splitlines() if " = " in l)
        self.settings = dict(l.split(" = ", 1) for l in self.zip.read("prusaslicer.ini").decode().splitlines()
                             if " = " in l)
        job = self.config["jobDir"]
        self.layers = sorted(n for n in self.names if n.startswith(job) and n.endswith(".png") and "/" not in n)

    def layer(self, i):
        name = self.layers[i]
        return png_grey(self.zip.read(name), f"{self.path}:{name}")


def layer_iou(a, b, i, j=None):
    """Intersection over union of layer i of archive a and layer j (default i) of archive
    b, thresholded at 50 % (1.0 when both are empty)."""
    wa, ha, ra = a.layer(i)
    wb, hb, rb = b.layer(i if j is None else j)
    if (wa, ha) != (wb, hb):
        raise ValueError(f"layer {i}: {wa} x {ha} against {wb} x {hb} pixels")
    ma, mb = mask(ra), mask(rb)
    union = popcount(ma | mb)
    return 1.0 if union == 0 else popcount(ma & mb) / union
