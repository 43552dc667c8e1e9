#!/usr/bin/env python3
"""Resin archives of mlslice against PrusaSlicer's on the same parts: PrusaSlicer slices
the mesh (`prusa-slicer --export-sla`, the bundled printer, print and material presets
flattened by bench/prusa_profile.py, supports and pad off), mlslice the points sampled
from it (`mlslice_corpus prepare`); the table gives the layer counts, whether the entry
names and config.ini keys are the same, and the per-layer intersection over union of the
images thresholded at 50 % (min and median).

  bench/sl1_compare.sh [--parts hole_plate,chamfers,lowpoly] [--points 100000] [--printer SL1|SL1S]
"""
import argparse, os, statistics, subprocess, sys, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import prusa_profile  # noqa: E402
import sl1_archive  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "build", "bin")
BUNDLE = "/usr/share/PrusaSlicer/profiles/PrusaResearch.ini"
IOU_TARGET = 0.97  # the per-layer target
PRESETS = {
    "SL1": ["printer:Original Prusa SL1", "sla_print:0.05 Normal", "sla_material:Prusa Orange Tough @0.05"],
    "SL1S": ["printer:Original Prusa SL1S SPEED", "sla_print:0.05 Normal @SL1S",
             "sla_material:Prusa Orange Tough @0.05 SL1S"],
}


def run(cmd):
    t = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"error: {' '.join(cmd)} exited {p.returncode}:\n{p.stderr[-2000:]}")
    return time.monotonic() - t


def stl_of(part, out):
    """A mesh file as it is, or a corpus part (bench/corpus/parts.txt) exported by OpenSCAD."""
    if part.endswith(".stl"):
        return part
    stl = os.path.join(out, part + ".stl")
    if not os.path.exists(stl):
        for line in open(os.path.join(ROOT, "bench", "corpus", "parts.txt")):
            fields = line.split()
            if fields and fields[0] == part:
                scad = fields[1] if os.path.isabs(fields[1]) else os.path.join(ROOT, fields[1])
                run(["openscad", "-o", stl, scad])
                return stl
        raise SystemExit(f"error: {part}: not an .stl and not in bench/corpus/parts.txt")
    return stl


def stl_diagonal(path):
    """The diagonal of an STL's bounding box (mm), binary or ASCII."""
    data = open(path, "rb").read()
    if data[:5] == b"solid" and b"facet" in data[:1000]:
        import re
        v = [tuple(map(float, m.groups())) for m in re.finditer(rb"vertex\s+(\S+)\s+(\S+)\s+(\S+)", data)]
    else:
        import struct
        n = struct.unpack("<I", data[80:84])[0]
        v = [struct.unpack("<3f", data[96 + 50 * i + 12 * k:108 + 50 * i + 12 * k]) for i in range(n) for k in range(3)]
    return sum((max(p[i] for p in v) - min(p[i] for p in v)) ** 2 for i in range(3)) ** 0.5


def compare(part, args):
    out = os.path.join(ROOT, "out", "sl1")
    os.makedirs(out, exist_ok=True)
    stl = stl_of(part, out)
    name = os.path.splitext(os.path.basename(stl))[0]
    base = os.path.join(out, f"{name}-{args.points}")
    if not os.path.exists(base + ".ply"):
        # At the mesh's own diagonal: the samples keep PrusaSlicer's size and place.
        run([os.path.join(BIN, "mlslice_corpus"), "prepare", stl, base, "--points", str(args.points), "--layers", "4",
             "--diagonal", repr(stl_diagonal(stl))])
    profile = os.path.join(out, f"{args.printer}.ini")
    keys = prusa_profile.flatten(BUNDLE, PRESETS[args.printer], ["supports_enable=0", "pad_enable=0"])
    with open(profile, "w") as f:
        f.writelines(f"{k} = {keys[k]}\n" for k in sorted(keys))
    ext = ".sl1" if args.printer == "SL1" else ".sl1s"
    ref, ours = os.path.join(out, f"{name}-prusa{ext}"), os.path.join(out, f"{name}-mlslice{ext}")
    t_ref = run(["prusa-slicer", "--export-sla", "--load", profile, "-o", ref, stl])
    t_ours = run([os.path.join(BIN, "mlslice"), "slice", base + ".ply", "-o", ours, "--printer-model", args.printer,
                  "--quiet"])
    a, b = sl1_archive.Archive(ref), sl1_archive.Archive(ours)
    strip = lambda names, job: sorted(n.replace(job, "JOB") for n in names if not n.startswith("thumbnail/"))
    same_names = strip(a.names, a.config["jobDir"]) == strip(b.names, b.config["jobDir"])
    same_keys = sorted(a.config) == sorted(b.config)
    n = min(len(a.layers), len(b.layers))
    iou = [sl1_archive.layer_iou(a, b, i) for i in range(n)]
    worst = min(range(n), key=lambda i: iou[i]) if n else -1
    below = [i for i in range(n) if iou[i] < IOU_TARGET]
    return {"part": name, "layers": f"{len(a.layers)} / {len(b.layers)}", "names": same_names, "keys": same_keys,
            "iou_min": min(iou) if iou else 0, "below": below, "iou_median": statistics.median(iou) if iou else 0, "worst": worst,
            "t": f"{t_ref:.1f} / {t_ours:.1f}",
            "print_time": f"{a.config['printTime']} / {b.config['printTime']}",
            "material": f"{a.config['usedMaterial']} / {b.config['usedMaterial']}"}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--parts", default="hole_plate,chamfers,lowpoly")
    ap.add_argument("--points", type=int, default=100000)
    ap.add_argument("--printer", default="SL1", choices=sorted(PRESETS))
    args = ap.parse_args()
    print(f"| part ({args.printer}) | layers PrusaSlicer / mlslice | same entries | same config.ini keys | "
          f"IoU min (layer) | IoU median | layers under {IOU_TARGET} | printTime s | usedMaterial ml | time s |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for part in args.parts.split(","):
        r = compare(part, args)
        print(f"| {r['part']} | {r['layers']} | {'yes' if r['names'] else 'no'} | {'yes' if r['keys'] else 'no'} | "
              f"{r['iou_min']:.4f} ({r['worst']}) | {r['iou_median']:.4f} | "
              f"{len(r['below'])} {r['below'][:6]} | {r['print_time']} | {r['material']} | "
              f"{r['t']} |", flush=True)


if __name__ == "__main__":
    main()
