#!/usr/bin/python3
"""Reads a resin archive (.sl1/.sl1s) with Python's zipfile and the PNG reader of
bench/sl1_archive.py, and prints what the end-to-end test compares: the entries, the
config.ini keys, the layer count and image size, the thumbnails' sizes and colour types,
and, given PrusaSlicer's archive of the same part (any subset of its layers), the
intersection over union of each of its layers with ours thresholded at 50 %.

  check_sl1.py OURS.sl1 [PRUSASLICER.sl1]
"""
import os, struct, sys, zlib  # noqa: E401

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench"))
import sl1_archive  # noqa: E402

ours = sl1_archive.Archive(sys.argv[1])
job = ours.config["jobDir"]
print("first", " ".join(ours.names[:2]))
print("keys", " ".join(sorted(ours.config)))
print("layers", len(ours.layers))
expected = [f"{job}{i:05d}.png" for i in range(len(ours.layers))]
print("names_in_order", "yes" if ours.layers == expected and ours.names[2:2 + len(expected)] == expected else "no")
sizes = {ours.layer(i)[:2] for i in (0, len(ours.layers) // 2, len(ours.layers) - 1)}
print("image", " ".join(f"{w}x{h}" for w, h in sorted(sizes)))
for name in ours.names:
    if name.startswith("thumbnail/"):
        data = ours.zip.read(name)
        w, h, depth, colour = struct.unpack(">IIBB", data[16:26])
        crc_ok = struct.unpack(">I", data[29:33])[0] == zlib.crc32(data[12:29])
        print("thumbnail", name, f"{w}x{h}", depth, colour, "crc" if crc_ok else "bad-crc")
if len(sys.argv) > 2:
    ref = sl1_archive.Archive(sys.argv[2])
    print("ref_layers", int(ref.config["numFast"]) + int(ref.config["numSlow"]))
    print("ref_keys", " ".join(sorted(ref.config)))
    for i, name in enumerate(ref.layers):
        index = int(name[len(ref.config["jobDir"]):-4])  # the reference holds a subset of the layers
        print("iou", index, "%.5f" % sl1_archive.layer_iou(ref, ours, i, index))
