#!/usr/bin/env python3
"""Sparse infill against PrusaSlicer's, pattern by pattern: PrusaSlicer 2.5 (Debian's
prusa-slicer) slices the exact mesh of a fixture (`mlslice sample SHAPE --mesh`), mlslice a
point sample of it, both with the same settings (0.2 mm layers, 0.45 mm widths everywhere,
2 perimeters, 3 top and 3 bottom solid layers, the density asked for); for each pattern the
extruded XY length of the `;TYPE:Internal infill` blocks, summed over the layers, and
mlslice's over PrusaSlicer's. Rectilinear is the reference: its ratio is the areas' (the
point sample's rounded edges), the others' ratios over it are the patterns' own.

  bench/infill_compare.py [--shape box | --stl MESH.stl] [--points 50000] [--density 20%]
                          [--patterns rectilinear,gyroid,cubic] [--prusa-extra "--infill-anchor-max 0"]

With --stl, PrusaSlicer slices that mesh and mlslice a sample of it (bench/corpus_tool.cpp's
`mlslice_corpus prepare`, at the mesh's own size).
"""
import argparse, math, os, shlex, struct, subprocess, sys, tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from role_length import extruding_moves  # noqa: E402  (the same G-code reading)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MLSLICE = os.path.join(ROOT, "build", "bin", "mlslice")
CORPUS = os.path.join(ROOT, "build", "bin", "mlslice_corpus")
COMMON = ["--layer-height", "0.2", "--first-layer-height", "0.2", "--perimeters", "2", "--top-solid-layers", "3",
          "--bottom-solid-layers", "3", "--fill-angle", "45", "--skirts", "1", "--center", "100,100",
          "--nozzle-diameter", "0.4", "--filament-diameter", "1.75"]
PRUSA_WIDTHS = ["--infill-overlap", "25%", "--extrusion-width", "0.45", "--first-layer-extrusion-width", "0.45",
                "--perimeter-extrusion-width", "0.45", "--external-perimeter-extrusion-width", "0.45",
                "--infill-extrusion-width", "0.45", "--solid-infill-extrusion-width", "0.45",
                "--top-infill-extrusion-width", "0.45"]


def infill_per_layer(path):
    """{z: XY length (mm) of the extruding moves of ;TYPE:Internal infill} of a G-code file."""
    out = {}
    for z, role, length in extruding_moves(path):
        if role == "Internal infill" and length is not None:
            out[z] = out.get(z, 0.0) + length
    return out


def stl_diagonal(path):
    """The diagonal (mm) of an STL's bounding box, ASCII or binary."""
    data = open(path, "rb").read()
    pts = []
    if data[:5] == b"solid" and b"vertex" in data[:1000]:
        pts = [tuple(map(float, l.split()[1:4])) for l in data.decode().splitlines() if l.strip().startswith("vertex")]
    else:
        (n,) = struct.unpack_from("<I", data, 80)
        for i in range(n):
            v = struct.unpack_from("<12f", data, 84 + 50 * i)
            pts += [v[3:6], v[6:9], v[9:12]]
    return math.dist([min(p[k] for p in pts) for k in range(3)], [max(p[k] for p in pts) for k in range(3)])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--shape", default="box")
    ap.add_argument("--stl", help="a mesh to slice instead of a fixture")
    ap.add_argument("--points", default="50000")
    ap.add_argument("--density", default="20%")
    ap.add_argument("--patterns", default="rectilinear,gyroid,cubic")
    ap.add_argument("--prusa-extra", default="", help="options added to PrusaSlicer's run only")
    a = ap.parse_args()
    tmp = tempfile.mkdtemp()
    ply, stl = os.path.join(tmp, "part.ply"), os.path.join(tmp, "part.stl")
    if a.stl:
        stl = a.stl
        subprocess.run([CORPUS, "prepare", stl, os.path.join(tmp, "part"), "--points", a.points,
                        "--diagonal", repr(stl_diagonal(stl))], check=True, capture_output=True)
    else:
        subprocess.run([MLSLICE, "sample", a.shape, "-n", a.points, "-o", ply, "--mesh", stl], check=True,
                       capture_output=True)
    rows = []
    for pattern in a.patterns.split(","):
        settings = COMMON + ["--fill-density", a.density, "--fill-pattern", pattern]
        pg, mg = os.path.join(tmp, pattern + ".prusa.gcode"), os.path.join(tmp, pattern + ".mlslice.gcode")
        subprocess.run(["prusa-slicer", "--export-gcode", stl, "--output", pg] + settings + PRUSA_WIDTHS
                       + shlex.split(a.prusa_extra), check=True, capture_output=True)
        subprocess.run([MLSLICE, "slice", ply, "-o", mg, "--quiet", "--extrusion-width", "0.45", "--infill-overlap", "0.25"] + settings,
                       check=True, capture_output=True)
        p, m = infill_per_layer(pg), infill_per_layer(mg)
        # The layers both have sparse infill on (the solid ones have none).
        zs = sorted(set(p) & set(m))
        lp, lm = sum(p[z] for z in zs), sum(m[z] for z in zs)
        per_layer = [m[z] / p[z] for z in zs if p[z] > 0]
        rows.append((pattern, len(zs), lp, lm, lm / lp if lp else float("nan"),
                     min(per_layer) if per_layer else float("nan"), max(per_layer) if per_layer else float("nan")))
    ref = next((r[4] for r in rows if r[0] == "rectilinear"), None)
    print(f"{a.stl or a.shape}, {a.points} points, density {a.density}{', PrusaSlicer ' + a.prusa_extra if a.prusa_extra else ''}")
    print("| pattern | layers | PrusaSlicer mm | mlslice mm | mlslice / PrusaSlicer | per layer | over rectilinear's ratio |")
    print("|---|---|---|---|---|---|---|")
    for pattern, n, lp, lm, r, lo, hi in rows:
        rel = f"{r / ref:.3f}" if ref else "-"
        print(f"| {pattern} | {n} | {lp:.1f} | {lm:.1f} | {r:.3f} | {lo:.2f}-{hi:.2f} | {rel} |")


if __name__ == "__main__":
    sys.exit(main())
