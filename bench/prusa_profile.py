#!/usr/bin/env python3
"""Flatten presets of a PrusaSlicer vendor bundle (e.g. Debian's
/usr/share/PrusaSlicer/profiles/PrusaResearch.ini) into one INI that `prusa-slicer --load`
and `mlslice slice --load` take: each preset's section with every section it inherits
(`inherits = a; b`, recursively, parents in order, the preset's own keys last), the
bundle-only keys dropped and the three `*_settings_id` keys PrusaSlicer writes added.

  bench/prusa_profile.py BUNDLE.ini "printer:Original Prusa SL1" "sla_print:0.05 Normal" \
      "sla_material:Prusa Orange Tough @0.05" -o out.ini [key=value ...]
"""
import argparse, re, sys

BUNDLE_ONLY = ("inherits", "compatible_printers", "compatible_printers_condition", "compatible_prints",
               "compatible_prints_condition", "renamed_from", "alias")
SETTINGS_ID = {"printer": "printer_settings_id", "print": "print_settings_id", "filament": "filament_settings_id",
               "sla_print": "sla_print_settings_id", "sla_material": "sla_material_settings_id"}


def read_sections(path):
    sections, current = {}, None
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.rstrip("\n")
            m = re.match(r"^\[(.+)\]\s*$", line)
            if m:
                current = sections.setdefault(m.group(1), {})
            elif current is not None and "=" in line and not line.lstrip().startswith(("#", ";")):
                key, value = line.split("=", 1)
                current[key.strip()] = value.strip()
    return sections


def resolve(sections, name, seen=()):
    if name not in sections:
        raise SystemExit(f"error: no section [{name}] in the bundle")
    if name in seen:
        raise SystemExit(f"error: [{name}] inherits itself")
    kind = name.split(":", 1)[0]
    keys = {}
    for parent in [p.strip() for p in sections[name].get("inherits", "").split(";") if p.strip()]:
        keys.update(resolve(sections, f"{kind}:{parent}", seen + (name,)))
    keys.update(sections[name])
    return keys


def flatten(bundle, presets, overrides):
    sections = read_sections(bundle)
    out = {}
    for preset in presets:
        keys = resolve(sections, preset)
        kind, title = preset.split(":", 1)
        for k in BUNDLE_ONLY:
            keys.pop(k, None)
        keys[SETTINGS_ID[kind]] = title
        out.update(keys)
    for item in overrides:
        key, value = item.split("=", 1)
        out[key.strip()] = value.strip()
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bundle")
    ap.add_argument("presets", nargs="+", help="kind:name, e.g. 'printer:Original Prusa SL1'; key=value overrides")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    presets = [p for p in a.presets if p.split(":", 1)[0] in SETTINGS_ID]
    overrides = [p for p in a.presets if p not in presets]
    keys = flatten(a.bundle, presets, overrides)
    with open(a.output, "w", encoding="utf-8") as f:
        for k in sorted(keys):
            f.write(f"{k} = {keys[k]}\n")


if __name__ == "__main__":
    main()
