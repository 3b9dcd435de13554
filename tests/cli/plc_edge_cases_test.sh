# Valid PLCs at the edge of what -p handles, meshed and checked by tetcheck --plc:
#  * corpora/plc/nearly-planar-top-with-hole.poly: a facet of several polygons (a hole, a
#    point, a segment) planar only within -T is triangulated as a whole; beyond -T it is refused;
#  * corpora/regressions/split-point-rounds-onto-loose-vertex.poly: a loose point half an ulp
#    off a segment, where the segment's split point rounds to;
#  * from tools/switch_sweep: a PLC of points only (refused naming the file), -J with
#    duplicate input points (tetcheck).
source "$(dirname "$0")/lib.sh" "$@"
set -e
TETCHECK="$(dirname "$TETMESH")/tetcheck"
[ -x "$TETCHECK" ] || { rc=0; out=""; err=""; fail "tetcheck is not built next to $TETMESH"; }

cp "$SRC/corpora/plc/nearly-planar-top-with-hole.poly" "$WORK/np.poly"
run "$TETMESH" -pQ "$WORK/np.poly"
expect_rc 0 "-p nearly planar facet with a hole"
# The top facet's corner 7 is 2e-8 off: planar within 1e-8 x the box diagonal, not exactly.
run "$TETCHECK" "$WORK/np.1" --plc "$WORK/np.poly" --cdt --tolerance 1e-8
expect_rc 0 "tetcheck --tolerance 1e-8 on the nearly planar facet's mesh"
expect_out "facets_planar_within_tolerance=1" "tetcheck sees the nearly planar facet"
run "$TETCHECK" "$WORK/np.1" --plc "$WORK/np.poly"
expect_rc 1 "tetcheck without a tolerance (the facet is not exactly planar)"
# -CC verifies the mesh against the triangles the facet was cut into, exactly.
run "$TETMESH" -pCC "$WORK/np.poly"
expect_rc 0 "-pCC nearly planar facet with a hole"
expect_out "checked as the triangles they were cut into: facets 6;" "-pCC names the cut facet"
grep -qE "^PASS +volume .*exact comparison" <<<"$out" || fail "-pCC: exact volume not compared"
run "$TETMESH" -pQT1e-10 "$WORK/np.poly"
expect_rc 3 "-pT1e-10: the facet is beyond the tolerance"
# The message leads with the facet's line (its header, line 33 of the file).
expect_err "$WORK/np.poly:33: facet 6 is not planar: point 11 is off the plane of points 5 7 6" \
  "-pT1e-10 names the facet and its line"

# mpi.off is planar only within 1e-6: with -T1e-6 its 37 facets are cut into triangles. Ear
# clipping cut needles there (corners of nearly 180 degrees) and recovery ran past the -S
# budget; the constrained Delaunay cut meshes it.
cp "$SRC/corpora/public/TetGenTests/cgal/mpi.off" "$WORK/mpi.off"
run "$TETMESH" -pQT1e-6S20000 "$WORK/mpi.off"
expect_rc 0 "-pT1e-6 mpi.off (facets planar only within 1e-6)"
# (tetcheck --tolerance does not accept this mesh: its coverage test misses 2-3 of the bent
# facets; -CC checks the mesh exactly against the triangles the facets were cut into.)
run "$TETMESH" -pQCCT1e-6 "$WORK/mpi.off"
expect_rc 0 "-pCCT1e-6 mpi.off"

# A cube from -1.47e308 to 1.47e308: its extent overflows the double range, so recovery's
# point differences would be infinite (it ran without end). Refused up front; at 5e307 it meshes.
for h in 1.47e308 5e307; do
  printf '%s\n' OFF "8 6 0" "-$h -$h -$h" "$h -$h -$h" "$h $h -$h" "-$h $h -$h" "-$h -$h $h" \
    "$h -$h $h" "$h $h $h" "-$h $h $h" "4 0 3 2 1" "4 4 5 6 7" "4 0 1 5 4" "4 1 2 6 5" \
    "4 2 3 7 6" "4 3 0 4 7" >"$WORK/huge$h.off"
done
run "$TETMESH" -pQ "$WORK/huge1.47e308.off"
expect_rc 3 "-p on a cube whose extent overflows"
expect_err "the PLC's x coordinates span -1.47e+308 to 1.47e+308, wider than the largest double" \
  "-p names the overflowing extent"
run "$TETMESH" -pQ "$WORK/huge5e307.off"
expect_rc 0 "-p on a cube from -5e307 to 5e307"

# An .off box whose top face (line 12, facet 1 from 0) has a corner 1e-3 off: refused at its line.
printf '%s\n' OFF "8 6 0" "0 0 0" "1 0 0" "1 1 0" "0 1 0" "0 0 1" "1 0 1" "1 1 1" "0 1 1.001" \
  "4 0 3 2 1" "4 4 5 6 7" "4 0 1 5 4" "4 1 2 6 5" "4 2 3 7 6" "4 3 0 4 7" >"$WORK/lifted.off"
run "$TETMESH" -pQ "$WORK/lifted.off"
expect_rc 3 "-p non-planar .off face"
expect_err "$WORK/lifted.off:12: facet 1 is not planar: point " "-p .off names the face's line"

cp "$SRC/corpora/regressions/split-point-rounds-onto-loose-vertex.poly" "$WORK/r.poly"
run "$TETMESH" -pCCQ "$WORK/r.poly"
expect_rc 0 "-pCC with a loose point within an ulp of a segment"
run "$TETCHECK" "$WORK/r.1" --plc "$WORK/r.poly" --cdt
expect_rc 0 "tetcheck --plc --cdt on the loose-point regression"

# tools/switch_sweep finds: a PLC of points only is refused with a message naming the file
# (the library's own says "the PLC encloses no volume: every tetrahedron is outside it...").
cp "$SRC/corpora/public/trimesh/models/points_ascii.ply" "$WORK/points.ply"
run "$TETMESH" -pQ "$WORK/points.ply"
expect_rc 4 "-p on a PLY of points only"
expect_err "tetmesh: error: $WORK/points.ply: the PLC encloses no volume" "the refusal names the file"
[ "$(grep -c . <<<"$err")" -eq 1 ] || fail "the refusal is one line"
# -J keeps boeing.off's duplicate points in the .node, used by no tet: tetcheck matches the
# input points to the vertices the tets use (it took unused duplicates: 3314 segments lost).
cp "$SRC/corpora/public/TetGenTests/cgal/boeing.off" "$WORK/boeing.off"
run "$TETMESH" -pJQ "$WORK/boeing.off"
expect_rc 0 "-pJ boeing.off"
run "$TETCHECK" "$WORK/boeing.1" --plc "$WORK/boeing.off" --cdt
expect_rc 0 "tetcheck --plc on the -J mesh with unused duplicate points"

# A region point outside the domain gives its attribute to no region: with -A/-AA it is
# refused by name (exit 3; tetgen 1.5 crashes on it; -pAAC failed the region check with exit 6
# before); without -A region points do nothing and the PLC meshes. The twisted prism
# regression's region point lies outside the prism.
zcat "$SRC/corpora/regressions/twisted-prism-steiner-blowup.poly.gz" >"$WORK/prism.poly"
run "$TETMESH" -pAAC "$WORK/prism.poly"
expect_rc 3 "-pAAC with a region point outside the domain"
expect_err "region point 0 (2.5, 6, 6) lies outside the domain or in a hole" \
  "the refusal names the region point"
[ "$(grep -c . <<<"$err")" -eq 1 ] || fail "the refusal is one line"
[ ! -e "$WORK/prism.1.ele" ] || fail "no mesh written for the refused -pAA run"
run "$TETMESH" -pCQ "$WORK/prism.poly"
expect_rc 0 "-pC without -A ignores the region point"

finish
