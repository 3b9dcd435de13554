# The -V quality report prints the same numbers as before the per-tet measures moved into
# src/report/tet_quality: each expected file is the report section printed by the code before
# that change (tests/data/quality_report/*.expected), compared line for line. One number was
# changed on purpose since: slab_2000's smallest dihedral angle, which acos rounded to 0, is
# 9.27838e-09 degrees (numpy's independent formula agrees), now that angles near 0 and 180
# degrees use atan2 (src/report/tet_quality.cpp).
source "$(dirname "$0")/lib.sh" "$@"
set -e
EXPECTED="$SRC/tests/data/quality_report"

# check NAME SWITCHES INPUT: the report section of `tetmesh SWITCHES INPUT` equals NAME.expected.
check() {
  cp "$SRC/$3" "$WORK/"
  local input="$WORK/$(basename "$3")"
  run "$TETMESH" "$2" "$input"
  expect_rc 0 "$1"
  sed -n '/^Mesh quality statistics:/,/^Writing/p' <<<"$out" | sed '$d' >"$WORK/$1.report"
  diff -u "$EXPECTED/$1.expected" "$WORK/$1.report" >&2 || fail "$1: the -V report changed"
}

check uniform_1000 -V corpora/points/uniform_1000.node
check slab_2000 -V corpora/points/slab_2000.node
check lattice_1000 -V corpora/points/lattice_1000.node
check bar2_pA -pAV corpora/manual/bar2.poly
check cube_p -pV corpora/manual/cube.poly
finish
