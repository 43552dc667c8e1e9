#!/usr/bin/env bash
# Installs what is missing, builds build/bin/mlslice and runs the main job on the bundled
# examples: validate the clouds and report their MLS surface, then the Morse analysis of
# the double torus, then layers of the standing torus as CLI, SLC and SVG, then G-code of
# the box with a hole (a scan of a printable part), all into out/.
source "$(dirname "$0")/common.sh"
install_packages
build
echo
echo "== mlslice info examples/torus-standing.ply (normals from the file)"
build/bin/mlslice info examples/torus-standing.ply
echo
echo "== mlslice info examples/trefoil-noisy.ply (no normals: estimated and oriented)"
build/bin/mlslice info examples/trefoil-noisy.ply
echo
echo "== mlslice analyze examples/double-torus.ply (critical points and Reeb graph)"
mkdir -p out
build/bin/mlslice analyze examples/double-torus.ply --json out/double-torus.analysis.json --ply out/double-torus.arcs.ply
echo "written: out/double-torus.analysis.json, out/double-torus.arcs.ply"
echo
echo "== mlslice slice examples/torus-standing.ply into out/ (CLI, SLC, SVG, JSON report)"
build/bin/mlslice slice examples/torus-standing.ply -o out/torus-standing.cli -o out/torus-standing.slc \
  -o out/torus-standing.svg --layer-height 0.2 --report out/torus-standing.report.json
build/bin/mlslice inspect out/torus-standing.cli
echo "written: out/torus-standing.cli, .slc, .svg, .report.json"
echo
echo "== mlslice slice examples/box-hole.ply into out/box-hole.gcode (FDM, 0.2 mm layers)"
build/bin/mlslice slice examples/box-hole.ply -o out/box-hole.gcode -o out/box-hole.preview.svg \
  --preview-layers 1,4,30 --layer-height 0.2 --fill-density 20%
echo "written: out/box-hole.gcode, out/box-hole.preview.svg (toolpaths of layers 1, 4, 30)"
