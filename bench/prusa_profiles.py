#!/usr/bin/env python3
"""Loads every FFF printer preset of PrusaSlicer's bundle as a user's exported
configuration would be (the printer's section with all it inherits, plus its
default_print_profile and default_filament_profile, flattened by bench/prusa_profile.py)
and slices the sampled box with a hole to G-code with `--load` of it; prints how many
work and, for the others, the reasons, counted.

  bench/prusa_profiles.py [--bundle /usr/share/PrusaSlicer/profiles/PrusaResearch.ini]
                          [--extra "--fill-pattern rectilinear"]
"""
import argparse, collections, os, re, shlex, subprocess, sys, tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import prusa_profile  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MLSLICE = os.path.join(ROOT, "build", "bin", "mlslice")


def reason(err):
    """The error line with the file's name and numbers taken out, so that equal causes count together."""
    line = next((l for l in err.splitlines() if l.startswith("error: ")), err.strip().splitlines()[-1] if err.strip() else "?")
    line = re.sub(r"/\S+\.ini(:\d+)?", "PROFILE", line)
    line = re.sub(r"line \d+", "line N", line)
    return line[:160]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bundle", default="/usr/share/PrusaSlicer/profiles/PrusaResearch.ini")
    ap.add_argument("--extra", default="", help="options added to every slice")
    a = ap.parse_args()
    sections = prusa_profile.read_sections(a.bundle)
    printers = [n for n in sections if n.startswith("printer:") and not n.startswith("printer:*")]
    tmp = tempfile.mkdtemp()
    cloud = os.path.join(tmp, "box-hole.ply")
    subprocess.run([MLSLICE, "sample", "box-hole", "-n", "20000", "-o", cloud], check=True, capture_output=True)
    works, reasons, skipped = 0, collections.Counter(), 0
    for name in printers:
        keys = prusa_profile.resolve(sections, name)
        if keys.get("printer_technology", "FFF") != "FFF":
            skipped += 1
            continue
        presets = [name]
        for kind, key in (("print", "default_print_profile"), ("filament", "default_filament_profile")):
            preset = keys.get(key, "").split(";")[0].strip().strip('"')
            if preset and f"{kind}:{preset}" in sections:
                presets.append(f"{kind}:{preset}")
        ini = os.path.join(tmp, "profile.ini")
        flat = prusa_profile.flatten(a.bundle, presets, [])
        with open(ini, "w") as f:
            f.writelines(f"{k} = {flat[k]}\n" for k in sorted(flat))
        p = subprocess.run([MLSLICE, "slice", cloud, "-o", os.path.join(tmp, "out.gcode"), "--load", ini, "--quiet"]
                           + shlex.split(a.extra), capture_output=True, text=True)
        if p.returncode == 0:
            works += 1
        else:
            reasons[reason(p.stderr)] += 1
    total = len(printers) - skipped
    print(f"{works} of {total} FFF printer presets load and slice ({skipped} SLA presets skipped){' with ' + a.extra if a.extra else ''}")
    for r, n in reasons.most_common():
        print(f"  {n:3d}  {r}")


if __name__ == "__main__":
    main()
