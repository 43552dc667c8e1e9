#!/usr/bin/env bash
# Installs what is missing, builds build/bin/mlslice and runs the main job on a bundled
# example: validate the cloud and report its MLS surface (slicing comes with the next
# issues and will be added here).
source "$(dirname "$0")/common.sh"
install_packages
build
echo
echo "== mlslice info examples/torus-standing.ply (normals from the file)"
build/bin/mlslice info examples/torus-standing.ply
echo
echo "== mlslice info examples/trefoil-noisy.ply (no normals: estimated and oriented)"
build/bin/mlslice info examples/trefoil-noisy.ply
