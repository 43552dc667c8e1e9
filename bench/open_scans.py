#!/usr/bin/env python3
"""Scans with no bottom (issue "Scans as they come"): corpus parts sampled as for the
corpus run, with every sample below a plane removed, as a turntable or table scan has
none there; sliced with `mlslice slice --cut auto` at the truth's planes and compared,
layer by layer above the cut, with the exact slices of the closed mesh.

    python3 bench/open_scans.py [--points N] [--parts a,b] [--threads T] [--json OUT.json]

Variants: flat (the samples below 10 % of the part's height removed) and tilted (below a
plane through the same height at the part's centre, tilted 10 degrees about x). Beside
each, the same layers of the closed part's samples sliced without a cut (the same seed:
the open cloud is a subset of the closed one), so that what the cut changes shows.
"""
import argparse, json, os, subprocess, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import corpus  # noqa: E402  (the corpus run's paths, parts list and STL export)

VARIANTS = {"flat": ["--open-below", "0.1"], "tilted": ["--open-below", "0.1", "--open-tilt", "10"]}


def one(name, stl, variant, args):
    base = os.path.join(corpus.OUT, f"{name}-open-{variant}-{args.points}")
    rc, out, err, _ = corpus.run([os.path.join(corpus.BIN, "mlslice_corpus"), "prepare", stl, base, "--points",
                                  str(args.points), "--seed", "1"] + VARIANTS[variant], 600)
    if rc != 0:
        return {"part": name, "variant": variant, "error": "prepare: " + err.strip()}
    truth = json.load(open(base + ".truth.json"))
    row = {"part": name, "variant": variant, "points": json.loads(out)["points"]}
    planes = ",".join(repr(z) for z in truth["planes"])
    cli = base + ".cli"
    if os.path.exists(cli):
        os.remove(cli)
    rc, out, err, secs = corpus.run([os.path.join(corpus.BIN, "mlslice"), "slice", base + ".ply", "-o", cli, "--planes",
                                     planes, "--cut", "auto", "--report", base + ".report.json", "--threads",
                                     str(args.threads)], args.timeout)
    row["slice_s"] = round(secs, 2)
    if rc != 0:
        row["error"] = "timeout" if rc is None else err.strip().splitlines()[-1] if err.strip() else str(rc)
        return row
    rep = json.load(open(base + ".report.json"))
    cut = rep.get("cut", {})
    if not cut.get("applied"):
        row["error"] = "no cut made"
        return row
    zmin = truth["planes"][0] - 0.5 * (truth["planes"][1] - truth["planes"][0])
    row["cut_above_bottom"] = round(cut["z"] - zmin, 2)
    rc, cmp_out, _, _ = corpus.run([os.path.join(corpus.BIN, "mlslice_corpus"), "compare", base + ".slices.txt", cli,
                                    "--from", repr(cut["z"])], 600)
    c = json.loads(cmp_out)
    row.update(layers=c["layers"], exact=c["exact_layers"], max=c["max_over_diagonal"],
               median=c["median_over_diagonal"], differing=c["differing"])
    above = [k for k, z in enumerate(truth["planes"]) if z >= cut["z"]]
    layers = rep["layers"]
    row["certified_ok"] = sum(1 for l in layers if l["status"] == "ok")
    row["ok_but_wrong"] = sum(1 for k, l in zip(above, layers)
                              if l["status"] == "ok" and l["contours"] != truth["contours"][k])
    row["closed"] = closed_baseline(name, stl, args, [truth["planes"][k] for k in above], cut["z"])
    return row


def closed_baseline(name, stl, args, planes, cut_z):
    """The closed part's samples, sliced at the same planes without a cut."""
    base = os.path.join(corpus.OUT, f"{name}-open-closed-{args.points}")
    if not os.path.exists(base + ".ply"):
        rc, _, err, _ = corpus.run([os.path.join(corpus.BIN, "mlslice_corpus"), "prepare", stl, base, "--points",
                                    str(args.points), "--seed", "1"], 600)
        if rc != 0:
            return {"error": "prepare: " + err.strip()}
    cli = base + ".cli"
    rc, _, err, _ = corpus.run([os.path.join(corpus.BIN, "mlslice"), "slice", base + ".ply", "-o", cli, "--planes",
                                ",".join(repr(z) for z in planes), "--threads", str(args.threads)], args.timeout)
    if rc != 0:
        return {"error": "timeout" if rc is None else err.strip().splitlines()[-1] if err.strip() else str(rc)}
    rc, out, _, _ = corpus.run([os.path.join(corpus.BIN, "mlslice_corpus"), "compare", base + ".slices.txt", cli,
                                "--from", repr(cut_z)], 600)
    c = json.loads(out)
    return {"exact": c["exact_layers"], "layers": c["layers"], "max": c["max_over_diagonal"]}


def table(rows):
    head = ("| part | variant | points | cut above bottom (mm) | layers above cut | exact layers | certified ok | "
            "ok but wrong | max / diag | median / diag | slice s | closed, no cut: exact | closed: max / diag |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in rows:
        if "error" in r:
            lines.append(f"| {r['part']} | {r['variant']} | {r.get('points', '—')} | {r['error']} |")
            continue
        lines.append("| " + " | ".join(str(x) for x in [
            r["part"], r["variant"], r["points"], r["cut_above_bottom"], r["layers"],
            corpus.pct(r["exact"], r["layers"]), corpus.pct(r["certified_ok"], r["layers"]), r["ok_but_wrong"],
            f"{100 * r['max']:.2f} %", f"{100 * r['median']:.3f} %", r["slice_s"],
            corpus.pct(r["closed"]["exact"], r["closed"]["layers"]) if "exact" in r["closed"] else r["closed"]["error"],
            f"{100 * r['closed']['max']:.2f} %" if "max" in r["closed"] else "—"]) + " |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=100000)
    ap.add_argument("--parts", default="chamfers,lowpoly,example001,example006,hole_plate,stairs")
    ap.add_argument("--list", default=os.path.join(corpus.ROOT, "bench", "corpus", "parts.txt"))
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--json", default="")
    args = ap.parse_args()
    rows = []
    for name, scad, _ in corpus.parts(args.list, set(args.parts.split(","))):
        stl = corpus.export_stl(name, scad)
        for variant in VARIANTS:
            rows.append(one(name, stl, variant, args))
            print(json.dumps(rows[-1]), file=sys.stderr, flush=True)
    print(table(rows))
    if args.json:
        json.dump(rows, open(args.json, "w"), indent=1)


if __name__ == "__main__":
    main()
