# -C / -CC run the library's self-check and the independent CGAL verification.
source "$(dirname "$0")/lib.sh" "$@"
set -e
cp "$SRC/corpora/points/uniform_10k.node" "$WORK/u.node"

run "$TETMESH" -CC "$WORK/u.node"
expect_rc 0 "-CC on uniform points"
expect_out "Checking Delaunay property" "-CC self-check"
if grep -q "Verifying the mesh with exact arithmetic" <<<"$out"; then
  for check in orientation closed_boundary volume delaunay convex_hull cgal_identity; do
    grep -qE "^PASS +$check" <<<"$out" || fail "-CC: check $check did not pass"
  done
else
  fail "-CC did not run the CGAL verification"
fi
expect_file "$WORK/u.1.ele" "-CC writes the mesh"

run "$TETMESH" -CQ "$WORK/u.node"
expect_rc 0 "-CQ"
[ -z "$out" ] || fail "-CQ must print nothing"

# A cube reaching 1.5e308: the verification refuses it clearly (Debug once tripped a CGAL
# assertion there) and writes nothing; one reaching 1e30 verifies.
for size in 1.5e308 1e30; do
  { echo "8 3 0 0"
    i=1
    for z in 0 $size; do for y in 0 $size; do for x in 0 $size; do
      echo "$i $x $y $z"; i=$((i + 1))
    done; done; done
    echo "6 0"
    for q in "1 2 4 3" "5 6 8 7" "1 2 6 5" "3 4 8 7" "1 3 7 5" "2 4 8 6"; do echo 1; echo "4 $q"; done
    echo 0; echo 0
  } >"$WORK/big.poly"
  run "$TETMESH" -pQCC "$WORK/big.poly"
  if [ "$size" = 1e30 ]; then
    expect_rc 0 "-pQCC on a cube reaching 1e30"
    expect_file "$WORK/big.1.ele" "-pQCC 1e30"
    rm -f "$WORK"/big.1.*
  else
    expect_rc 3 "-pQCC on a cube reaching 1.5e308"
    expect_err "coordinates too large to verify: mesh point " "-pQCC 1.5e308"
    expect_no_file "$WORK/big.1.ele" "-pQCC 1.5e308"
  fi
done
finish
