#!/usr/bin/python3
"""Reads a G-code file with an independent parser (printrun's gcoder, Debian package
printrun-common) and prints what the end-to-end test compares: the layers gcoder finds,
their heights, the filament it adds up, the extents of the extruding moves, and the
footer's own figure."""
import sys
import warnings

warnings.filterwarnings("ignore")
import logging

logging.disable(logging.WARNING)
from printrun import gcoder  # noqa: E402

path = sys.argv[1]
with open(path) as f:
    lines = f.readlines()
g = gcoder.GCode(lines)
zs = sorted(z for z in g.all_zs if z is not None)
footer = None
for line in lines[-10:]:
    if line.startswith("; filament used [mm] = "):
        footer = float(line.split("=")[1])
print("layers %d" % g.layers_count)
print("zs %s" % ",".join("%.3f" % z for z in zs))
print("filament %.4f" % g.filament_length)
print("footer %.4f" % (footer if footer is not None else -1))
print("x %.3f %.3f" % (g.xmin, g.xmax))
print("y %.3f %.3f" % (g.ymin, g.ymax))
print("z %.3f %.3f" % (g.zmin, g.zmax))
print("duration %s" % g.estimate_duration()[1])
