#!/usr/bin/env python3
"""The real-part corpus run (issue "Real parts"): for every part of bench/corpus/parts.txt,
export its STL with OpenSCAD, make the truth and the samples (mlslice_corpus prepare),
run `mlslice analyze` and `mlslice slice` at the truth's 100 planes, compare the layers
with the exact mesh slices, run the Poisson route on the same points, and print one table.

    bench/corpus.sh [--points N] [--variants clean,noise1,noise2,nonormals] [--parts a,b]
                    [--timeout S] [--threads T] [--json OUT.json] [--mlslice "OPTIONS"]
                    [--bin DIR]   # mlslice and mlslice_corpus from DIR (default build/bin)

Variants: clean (face normals), noise1 / noise2 (Gaussian noise of 0.1 % / 0.2 % of the
diagonal, face normals of the clean mesh), nonormals (clean, no normals in the file:
mlslice estimates them; no Poisson run, it needs normals).
"""
import argparse, json, os, subprocess, sys, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "build", "bin")
OUT = os.path.join(ROOT, "out", "corpus")
VARIANTS = {"clean": ["--noise", "0"], "noise1": ["--noise", "0.001"], "noise2": ["--noise", "0.002"],
            "nonormals": ["--noise", "0", "--no-normals"]}


def run(cmd, timeout):
    t = time.monotonic()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        return p.returncode, p.stdout, p.stderr, time.monotonic() - t
    except subprocess.TimeoutExpired:
        return None, "", "timeout", time.monotonic() - t


def parts(path, only):
    for line in open(path):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        name, scad, cls = line.split()[:3]
        if only and name not in only:
            continue
        yield name, scad if os.path.isabs(scad) else os.path.join(ROOT, scad), cls


def export_stl(name, scad):
    stl = os.path.join(OUT, "stl", name + ".stl")
    if not os.path.exists(stl):
        os.makedirs(os.path.dirname(stl), exist_ok=True)
        rc, _, err, _ = run(["openscad", "-o", stl, scad], 600)
        if rc != 0 or not os.path.exists(stl):
            raise RuntimeError("openscad failed: " + err.strip().splitlines()[-1] if err.strip() else "openscad failed")
    return stl


def one(name, stl, variant, args):
    base = os.path.join(OUT, f"{name}-{variant}-{args.points}")
    rc, out, err, _ = run([os.path.join(BIN, "mlslice_corpus"), "prepare", stl, base, "--points", str(args.points),
                           "--seed", "1"] + VARIANTS[variant], 600)
    if rc != 0:
        return {"error": "prepare: " + err.strip()}
    truth = json.load(open(base + ".truth.json"))
    row = {"part": name, "variant": variant, "true_genus": truth["genus"], "true_components": truth["components"],
           "closed_mesh": truth["closed"]}
    planes = ",".join(repr(z) for z in truth["planes"])
    threads = ["--threads", str(args.threads)] + args.mlslice.split()
    rc, out, err, secs = run([os.path.join(BIN, "mlslice"), "analyze", base + ".ply", "--json", base + ".analysis.json"]
                             + threads, args.timeout)
    row["analyze_s"] = round(secs, 2)
    row["analyze_exit"] = rc
    if rc in (0, 3) and os.path.exists(base + ".analysis.json"):
        a = json.load(open(base + ".analysis.json"))
        row["genus"], row["components"] = a.get("genus"), a.get("components")
        row["checks_failed"] = len(a.get("checks_failed", []))
    else:
        row["analyze_error"] = "timeout" if rc is None else err.strip().splitlines()[-1] if err.strip() else str(rc)
    cli = base + ".cli"
    if os.path.exists(cli):
        os.remove(cli)
    rc, out, err, secs = run([os.path.join(BIN, "mlslice"), "slice", base + ".ply", "-o", cli, "--planes", planes,
                              "--report", base + ".report.json"] + threads, args.timeout)
    row["slice_s"] = round(secs, 2)
    row["slice_exit"] = rc
    if rc == 0:
        rep = json.load(open(base + ".report.json"))
        layers = rep["layers"]
        row["certified_ok"] = sum(1 for l in layers if l["status"] == "ok")
        row["ok_but_wrong"] = 0
        rc2, cmp_out, cmp_err, _ = run([os.path.join(BIN, "mlslice_corpus"), "compare", base + ".slices.txt", cli], 600)
        c = json.loads(cmp_out)
        row["exact_layers"], row["layers"] = c["exact_layers"], c["layers"]
        row["max"], row["median"] = c["max_over_diagonal"], c["median_over_diagonal"]
        true_counts = truth["contours"]
        for k, l in enumerate(layers):
            if l["status"] == "ok" and k < len(true_counts) and l["contours"] != true_counts[k]:
                row["ok_but_wrong"] += 1
        row["negative_zeta"] = sum(1 for l in layers if l["zeta"] < 0)
        timing = dict(rep.get("timing_s", {})) if isinstance(rep.get("timing_s"), dict) else rep.get("timing_s")
        row["timing"] = timing
    else:
        row["slice_error"] = "timeout" if rc is None else err.strip().splitlines()[-1] if err.strip() else str(rc)
    if variant != "nonormals" and not args.no_poisson:
        rc, out, err, secs = run([os.path.join(BIN, "mlslice_corpus"), "poisson", base + ".ply", base + ".slices.txt"],
                                 args.timeout)
        if rc == 0:
            p = json.loads(out)
            row["poisson"] = {k: p[k] for k in ("exact_layers", "max_over_diagonal", "median_over_diagonal", "seconds",
                                                "genus", "components")}
        else:
            row["poisson"] = {"error": "timeout" if rc is None else (err.strip() or str(rc))}
    return row


def pct(a, b):
    return f"{100.0 * a / b:.0f} %" if b else "—"


def table(rows):
    head = ("| part | variant | genus found / true | components found / true | checks failed | exact layers | "
            "certified ok | ok but wrong | max / diag | median / diag | analyze s | slice s | "
            "Poisson exact | Poisson max / diag | Poisson s |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in rows:
        if "error" in r:
            lines.append(f"| {r.get('part')} | {r.get('variant')} | {r['error']} |")
            continue
        p = r.get("poisson", {})
        sl = r.get("slice_error")
        lines.append("| " + " | ".join(str(x) for x in [
            r["part"], r["variant"],
            f"{r.get('genus', r.get('analyze_error', '?'))} / {r['true_genus']}",
            f"{r.get('components', '?')} / {r['true_components']}",
            r.get("checks_failed", "—"),
            sl if sl else pct(r["exact_layers"], r["layers"]),
            "—" if sl else pct(r["certified_ok"], r["layers"]),
            "—" if sl else r["ok_but_wrong"],
            "—" if sl else f"{100 * r['max']:.2f} %",
            "—" if sl else f"{100 * r['median']:.3f} %",
            r.get("analyze_s", "—"), r.get("slice_s", "—"),
            pct(p["exact_layers"], 100) if "exact_layers" in p else p.get("error", "—"),
            f"{100 * p['max_over_diagonal']:.2f} %" if "max_over_diagonal" in p else "—",
            p.get("seconds", "—")]) + " |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=100000)
    ap.add_argument("--variants", default="clean,noise2")
    ap.add_argument("--parts", default="")
    ap.add_argument("--list", default=os.path.join(ROOT, "bench", "corpus", "parts.txt"))
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--no-poisson", action="store_true")
    ap.add_argument("--json", default="")
    ap.add_argument("--mlslice", default="", help="options added to every mlslice analyze and slice, e.g. '--normal-fit pca'")
    ap.add_argument("--bin", default="", help="where mlslice and mlslice_corpus are (default build/bin): a copy of them "
                    "keeps a long run unchanged while the build moves on")
    args = ap.parse_args()
    global BIN
    if args.bin:
        BIN = os.path.abspath(args.bin)
    for tool in ("mlslice", "mlslice_corpus"):
        if not os.access(os.path.join(BIN, tool), os.X_OK):
            sys.exit(f"error: {os.path.join(BIN, tool)} is missing: build it (bench/corpus.sh does) or give --bin DIR")
    os.makedirs(OUT, exist_ok=True)
    rows = []
    only = set(filter(None, args.parts.split(",")))
    for name, scad, cls in parts(args.list, only):
        try:
            stl = export_stl(name, scad)
        except RuntimeError as e:
            rows.append({"part": name, "variant": "-", "error": str(e)})
            continue
        for v in args.variants.split(","):
            row = one(name, stl, v, args)
            row.setdefault("part", name)
            row.setdefault("variant", v)
            row["class"] = cls
            rows.append(row)
            print(json.dumps(row), file=sys.stderr, flush=True)
    print(table(rows))
    if args.json:
        json.dump(rows, open(args.json, "w"), indent=1)


if __name__ == "__main__":
    main()
