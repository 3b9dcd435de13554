# -Y's promise checked by -C (boundary_steiner) and by tetcheck --no-boundary-steiner /
# --no-facet-steiner on meshes of any tool: plain -p output of a file that needs boundary
# Steiner points fails it, naming the point and the face; -Y meshes (tetmesh's, tetgen's) pass.
source "$(dirname "$0")/lib.sh" "$@"
set -e
TETCHECK="$(dirname "$TETMESH")/tetcheck"
[ -x "$TETCHECK" ] || { rc=0; out=""; err=""; fail "tetcheck is not built next to $TETMESH"; }
cp "$SRC/corpora/public/TetGenTests/cgal/hole.off" "$WORK/hole.off"

# Plain -p puts Steiner points on hole.off's boundary.
run "$TETMESH" -pQ "$WORK/hole.off"
expect_rc 0 "-p hole.off"
run "$TETCHECK" "$WORK/hole.1" --plc "$WORK/hole.off" --no-boundary-steiner
expect_rc 1 "tetcheck --no-boundary-steiner on a plain -p mesh"
grep -qE '^FAIL +boundary_steiner .*steiner_points=[1-9]' <<<"$out" ||
  fail "boundary_steiner does not fail with a count"
grep -qE '^ +face \[[0-9 ]+\]: Steiner point [0-9]+ \(.*\) is a corner of this face on facet [0-9]+, which bounds the domain' <<<"$out" ||
  fail "boundary_steiner does not name the face and the point"
grep -qE '^PASS +conformity' <<<"$out" || fail "the plain -p mesh is otherwise fine"
# Without the option the check does not run.
run "$TETCHECK" "$WORK/hole.1" --plc "$WORK/hole.off"
expect_rc 0 "tetcheck without --no-boundary-steiner"
grep -q boundary_steiner <<<"$out" && fail "boundary_steiner ran without being asked for"
# --checks names it too.
run "$TETCHECK" "$WORK/hole.1" --plc "$WORK/hole.off" --checks boundary_steiner
expect_rc 1 "tetcheck --checks boundary_steiner"
run "$TETCHECK" "$WORK/hole.1" --no-boundary-steiner
expect_rc 2 "--no-boundary-steiner without --plc"

# tetmesh -pYC checks it itself, in the library and with CGAL.
rm -f "$WORK"/hole.1.*
for y in Y YY; do
  run "$TETMESH" -p${y}C "$WORK/hole.off"
  expect_rc 0 "-p${y}C hole.off"
  expect_out "Checking -$y: " "-p${y}C library check"
  grep -qE '^PASS +boundary_steiner ' <<<"$out" || fail "-p${y}C: boundary_steiner did not pass"
  option=--no-boundary-steiner
  [ "$y" = YY ] && option=--no-facet-steiner
  run "$TETCHECK" "$WORK/hole.1" --plc "$WORK/hole.off" $option
  expect_rc 0 "tetcheck $option on the -p$y mesh"
  rm -f "$WORK"/hole.1.*
done
run "$TETMESH" -pC "$WORK/hole.off"
expect_rc 0 "-pC"
grep -q boundary_steiner <<<"$out" && fail "-pC runs boundary_steiner without -Y"
rm -f "$WORK"/hole.1.*

# Debian tetgen's -pY mesh passes; its plain -p mesh does not.
run tetgen -pYQ "$WORK/hole.off"
expect_rc 0 "tetgen -pYQ"
run "$TETCHECK" "$WORK/hole.1" --plc "$WORK/hole.off" --no-boundary-steiner
expect_rc 0 "tetcheck --no-boundary-steiner on tetgen -pY"
run tetgen -pQ "$WORK/hole.off"
run "$TETCHECK" "$WORK/hole.1" --plc "$WORK/hole.off" --no-boundary-steiner
expect_rc 1 "tetcheck --no-boundary-steiner on tetgen -p"
finish
