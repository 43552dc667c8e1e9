#!/usr/bin/env python3
"""The extruded XY length of each ;TYPE: of a G-code file (mlslice's or PrusaSlicer's), in mm,
and the count of its blocks (how many times the ;TYPE: switches to it).

  bench/role_length.py FILE.gcode [FILE.gcode ...] [--type "Overhang perimeter"]

Moves count where they extrude: E above the last E (absolute, G92 resets it) or above 0
(relative, M83). Without --type every role is listed.
"""
import argparse, math, sys


def extruding_moves(path):
    """The extruding moves of a G-code file, in order, as (z, role, XY length in mm); a role
    switch (;TYPE:) as (z, role, None)."""
    x, y, e, z, relative, role = 0.0, 0.0, 0.0, 0.0, False, None
    with open(path) as f:
        for raw in f:
            line = raw.strip() if raw.startswith(";") else raw.split(";", 1)[0].strip()
            if line.startswith(";Z:"):
                z = round(float(line[3:]), 3)
            elif line.startswith(";TYPE:"):
                role = line[6:]
                yield z, role, None
            elif line == "M83":
                relative = True
            elif line == "M82":
                relative = False
            elif line.startswith("G92"):
                for w in line.split()[1:]:
                    if w[0] == "E":
                        e = float(w[1:])
            elif line.startswith(("G1 ", "G0 ")):
                nx, ny, ne = x, y, None
                for w in line.split()[1:]:
                    if w[0] == "X":
                        nx = float(w[1:])
                    elif w[0] == "Y":
                        ny = float(w[1:])
                    elif w[0] == "E":
                        ne = float(w[1:])
                extrudes = ne is not None and (ne > 0 if relative else ne > e)
                if ne is not None and not relative:
                    e = ne
                if extrudes and role is not None:
                    yield z, role, math.hypot(nx - x, ny - y)
                x, y = nx, ny


def role_lengths(path):
    """{type: [XY length in mm, blocks]} of the extruding moves of a G-code file."""
    out = {}
    for _, role, length in extruding_moves(path):
        entry = out.setdefault(role, [0.0, 0])
        if length is None:
            entry[1] += 1
        else:
            entry[0] += length
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="+")
    ap.add_argument("--type", help="only this ;TYPE: (e.g. 'Overhang perimeter')")
    a = ap.parse_args()
    for path in a.files:
        lengths = role_lengths(path)
        for role in sorted(lengths) if a.type is None else [a.type]:
            length, blocks = lengths.get(role, [0.0, 0])
            print(f"{path}\t{role}\t{length:.1f} mm\t{blocks} blocks")
    return 0


if __name__ == "__main__":
    sys.exit(main())
