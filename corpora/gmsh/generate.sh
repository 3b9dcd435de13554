#!/usr/bin/env bash
# Regenerates the gmsh .msh files of this folder from the .geo files beside them with Debian's
# gmsh (4.8.4); see README.md. The bad/ files are written by hand-editing copies (below).
set -euo pipefail
cd "$(dirname "$0")"
g() { gmsh "$@" -v 0 >/dev/null; }
g -3 box.geo -format msh22 -o box_v22.msh
g -3 box.geo -format msh22 -bin -o box_v22_bin.msh
g -3 box.geo -format msh41 -o box_v41.msh
g -3 box.geo -format msh41 -bin -o box_v41_bin.msh
g -2 sphere.geo -format msh41 -o sphere_surface_v41.msh
g -2 sphere.geo -format msh22 -bin -o sphere_surface_v22_bin.msh
g -3 two_boxes.geo -format msh41 -bin -o two_boxes_v41_bin.msh
g -2 quad_box.geo -format msh41 -o quad_box_v41.msh
g -3 -order 2 order2.geo -format msh41 -o order2_v41.msh
g -2 -order 2 sphere.geo -format msh22 -o sphere_order2_v22.msh

# bad/: copies edited to be refused (each a one-line Error{Input} naming the file and line/byte).
mkdir -p bad
g -3 hex_box.geo -format msh41 -o bad/hex_box_v41.msh
head -c 6000 box_v41_bin.msh >bad/truncated_v41_bin.msh
awk '/^\$Elements/ {e = 1} e && NF == 9 && $2 == 4 && !done {$9 = 999; done = 1} {print}' \
  box_v22.msh >bad/undefined_node_v22.msh
sed '2s/^2\.2 /3.0 /' box_v22.msh >bad/unknown_version.msh
cp box_v41_bin.msh bad/bad_endianness_v41_bin.msh
printf '\007' | dd of=bad/bad_endianness_v41_bin.msh bs=1 seek=20 conv=notrunc status=none
awk '/^\$Nodes/ {n = 1} n == 1 && /^[0-9]+$/ && !done {$1 = $1 + 5; done = 1} {print}' \
  box_v22.msh >bad/node_count_v22.msh
