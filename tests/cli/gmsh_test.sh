# gmsh .msh input (corpora/gmsh, written by gmsh 4.8.4): tetmesh -p meshes a surface .msh and
# tetcheck validates gmsh's own tetrahedral meshes, in both versions and encodings, and
# refuses a corrupted one.
source "$(dirname "$0")/lib.sh" "$@"
set -e
TETCHECK="$(dirname "$TETMESH")/tetcheck"
G="$SRC/corpora/gmsh"
[ -x "$TETCHECK" ] || { rc=0; out=""; err=""; fail "tetcheck is not built next to $TETMESH"; }

# -p of gmsh surfaces: triangles (ascii 4.1, binary 2.2), planar quadrangles, and second-order
# ones: 6-node triangles (with 10-node tets in order2_v41), read by their corners.
for f in sphere_surface_v41 sphere_surface_v22_bin quad_box_v41 order2_v41 sphere_order2_v22; do
  cp "$G/$f.msh" "$WORK/"
  run "$TETMESH" -pQCC "$WORK/$f.msh"
  expect_rc 0 "-pQCC $f.msh"
  for ext in node ele face; do expect_file "$WORK/$f.1.$ext" "-pQCC $f.msh"; done
  # The mesh conforms to the .msh surface (tetcheck reads it as the PLC).
  run "$TETCHECK" "$WORK/$f.1" --plc "$G/$f.msh"
  expect_rc 0 "tetcheck $f.1 --plc $f.msh"
  expect_out "PASS  conformity" "tetcheck $f.1 --plc $f.msh"
done
# The sphere's physical surface 5 is the marker of every boundary face.
markers=$(awk 'NR > 1 && !/^#/ {print $NF}' "$WORK/sphere_surface_v41.1.face" | sort -u)
[ "$markers" = 5 ] || { rc=0; fail "sphere .face markers are '$markers', expected 5"; }

# Second order: the midside nodes are not input points. order2_v41's 14 corners (8 of the cube,
# 6 face centres) are all the mesh has; the sphere's mesh has the first-order sphere's points.
[ "$(awk 'NR == 1 {print $1}' "$WORK/order2_v41.1.node")" = 14 ] ||
  { rc=0; fail "-p order2_v41.msh: expected the 14 corner nodes as points"; }
diff <(sed 1d "$WORK/sphere_order2_v22.1.node" | grep -v '^#' | awk '{print $2, $3, $4}') \
  <(sed 1d "$WORK/sphere_surface_v41.1.node" | grep -v '^#' | awk '{print $2, $3, $4}') >/dev/null ||
  { rc=0; fail "-p sphere_order2_v22.msh: not the points of the first-order sphere"; }
# Without -p, tetmesh too takes the corners: the Delaunay tetrahedralization of 14 points.
cp "$G/order2_v41.msh" "$WORK/points_order2.msh"
run "$TETMESH" -Q "$WORK/points_order2.msh"
expect_rc 0 "tetmesh order2_v41.msh (points)"
[ "$(awk 'NR == 1 {print $1}' "$WORK/points_order2.1.node")" = 14 ] ||
  { rc=0; fail "tetmesh order2_v41.msh: expected the 14 corner nodes as points"; }

# Hexahedra cannot be used: refused with the element type and the line of its block, never
# skipped into a misleading "encloses no volume".
cp "$G/bad/hex_box_v41.msh" "$WORK/"
run "$TETMESH" -pQ "$WORK/hex_box_v41.msh"
expect_rc 3 "-p of a hexahedral .msh"
expect_err "hex_box_v41.msh:202: element type 5 (8-node hexahedron) is not read" "-p hex_box_v41.msh"
run "$TETCHECK" "$WORK/hex_box_v41.msh"
expect_rc 2 "tetcheck of a hexahedral .msh"
expect_err "element type 5 (8-node hexahedron) is not read" "tetcheck hex_box_v41.msh"

# tetcheck accepts gmsh's tetrahedral meshes; their boundary triangles are checked as faces.
for f in box_v22 box_v22_bin box_v41 box_v41_bin two_boxes_v41_bin; do
  run "$TETCHECK" "$G/$f.msh"
  expect_rc 0 "tetcheck $f.msh"
  expect_out "PASS  orientation tets=" "tetcheck $f.msh"
  expect_out "PASS  trifaces" "tetcheck $f.msh"
done
run "$TETCHECK" "$G/order2_v41.msh"
expect_rc 0 "tetcheck order2_v41.msh (10-node tets)"
expect_out "PASS  orientation tets=24" "tetcheck order2_v41.msh"

# A tet with two corners swapped (ascii 2.2 and 4.1) is negative: tetcheck fails it.
awk '/^\$Elements/ {e = 1} e && NF == 9 && $2 == 4 && !done {t = $7; $7 = $8; $8 = t; done = 1}
     {print}' "$G/box_v22.msh" >"$WORK/flipped_v22.msh"
run "$TETCHECK" "$WORK/flipped_v22.msh"
expect_rc 1 "tetcheck of a flipped tet (2.2)"
expect_out "FAIL  orientation tets=100 flat=0 negative=1" "tetcheck of a flipped tet (2.2)"
awk '/^\$Elements/ {e = 1} e && /^3 1 4 / {block = 1; print; next}
     block && !done {t = $2; $2 = $3; $3 = t; done = 1} {print}' "$G/box_v41.msh" >"$WORK/flipped_v41.msh"
run "$TETCHECK" "$WORK/flipped_v41.msh"
expect_rc 1 "tetcheck of a flipped tet (4.1)"
expect_out "negative=1" "tetcheck of a flipped tet (4.1)"

# A binary file cut short is unreadable (exit 2), with the byte offset in the message.
head -c 6000 "$G/box_v41_bin.msh" >"$WORK/cut.msh"
run "$TETCHECK" "$WORK/cut.msh"
expect_rc 2 "tetcheck of a truncated binary .msh"
expect_err "cut.msh: byte " "tetcheck of a truncated binary .msh"
run "$TETMESH" -pQ "$WORK/cut.msh"
expect_rc 3 "tetmesh -p of a truncated binary .msh"
expect_err "cut.msh: byte " "tetmesh -p of a truncated binary .msh"

# tetmesh's own -GG output reads back with its markers and region attributes (bar2: -2 -1 0,
# -10 -20, kept in gmsh as physical names): it conforms to bar2.poly, regions and all.
cp "$SRC/tests/data/bar2.poly" "$WORK/"
run "$TETMESH" -pAQGG "$WORK/bar2.poly"
expect_rc 0 "-pAQGG bar2.poly"
run "$TETCHECK" "$WORK/bar2.1.msh" --plc "$WORK/bar2.poly" --regions
expect_rc 0 "tetcheck bar2.1.msh --plc bar2.poly --regions"
expect_out "PASS  face_markers" "tetcheck bar2.1.msh --plc bar2.poly --regions"
expect_out "PASS  regions" "tetcheck bar2.1.msh --plc bar2.poly --regions"

# -r reads TetGen meshes and Medit .mesh, not .msh.
cp "$G/box_v41.msh" "$WORK/box.msh"
run "$TETMESH" -rQ "$WORK/box.msh"
expect_rc 1 "-r of a .msh"
expect_err "-r reads a mesh" "-r of a .msh"
finish
