#!/usr/bin/env bash
# tetdiff on a PLC (-p): corpora/manual/bar2.poly (two regions, attributes -10 and -20, an
# internal facet) meshed with -pA agrees, with volumes compared exactly; a mesher whose output
# lost a tet, or moved a tet to the other region (corrupting_mesher.sh drop / attr), is blamed
# by name, and the volume or region-volume difference is listed. A Medit .mesh input with a
# Tetrahedra section: tetgen 1.5 carries its refs through -p as a column of zeros, which is no
# region attribute without -A, so -p agrees (region volumes not compared) and -pA compares them.
#   usage: bash plc_test.sh TETDIFF TETMESH SOURCE_DIR
set -u
TETDIFF=$1
TETMESH=$2
SRC=$3
FAKE="$SRC/tests/differential/corrupting_mesher.sh"
INPUT="$SRC/corpora/manual/bar2.poly"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
failures=0

fail() {
  echo "FAIL: $*" >&2
  echo "  exit code: $rc" >&2
  head -c 2500 "$WORK/out" >&2
  failures=$((failures + 1))
}

# The real pair agrees, and says what it compared.
"$TETDIFF" --verbose --tetmesh "$TETMESH" --switches -pA "$INPUT" >"$WORK/out" 2>&1
rc=$?
[ "$rc" -eq 0 ] || fail "bar2 -pA: expected exit code 0"
grep -q "^agree .* -pA  tets [0-9]*/[0-9]*  steiner 0/0 " "$WORK/out" ||
  fail "bar2 -pA: no agree row with steiner 0/0"
for item in "volume exact" "region volumes 2/2 exact" "regions 2/2" "holes filled 0/0" \
            "boundary markers 3/3"; do
  grep -q "\[$item" "$WORK/out" || fail "bar2 -pA: '$item' not compared"
done
grep -q "switch -M added for tetgen" "$WORK/out" || fail "bar2 -pA: -M not noted"

# run_case NAME SIDE MODE: SIDE (tetgen|tetmesh) replaced by the fake damaging tet 5.
run_case() {
  name=$1 side=$2 mode=$3
  rm -rf "$WORK/scratch" "$WORK/log"
  local real=tetgen other=tetmesh
  [ "$side" = tetmesh ] && real=$TETMESH other=tetgen
  local args=(--"$side" "$FAKE" --scratch "$WORK/scratch" --switches -pA)
  [ "$side" = tetgen ] && args+=(--tetmesh "$TETMESH")
  CORRUPT_REAL=$real CORRUPT_MODE=$mode CORRUPT_TET=5 CORRUPT_LOG="$WORK/log" \
    "$TETDIFF" "${args[@]}" "$INPUT" >"$WORK/out" 2>"$WORK/err"
  rc=$?
  [ "$rc" -eq 1 ] || fail "$name: expected exit code 1"
  grep -q "^VERIFY-FAILED " "$WORK/out" || fail "$name: row is not VERIFY-FAILED"
  grep -q "^    $side output fails verification:" "$WORK/out" ||
    fail "$name: $side not named as the broken side"
  grep -q "^    $other output fails verification:" "$WORK/out" &&
    fail "$name: $other wrongly blamed"
  [ -s "$WORK/log" ] || fail "$name: the fake did not damage a tet"
  grep -q "^    differ on region volumes: " "$WORK/out" ||
    fail "$name: no region volume difference"
}

for side in tetgen tetmesh; do
  run_case "drop $side" "$side" drop
  grep -q "^    differ on volume: " "$WORK/out" || fail "drop $side: no volume difference"
  grep -qE "^      (FAIL  )?(closed_boundary|volume|conformity)" "$WORK/out" ||
    fail "drop $side: no boundary/volume check failed"
  run_case "attr $side" "$side" attr
  grep -qE "^      (FAIL  )?regions" "$WORK/out" ||
    fail "attr $side: the regions check did not fail"
  grep -qE "^ +tet 5 \[.*\]: attribute" "$WORK/out" || fail "attr $side: tet 5 not named"
  grep -q "^    differ on volume: " "$WORK/out" && fail "attr $side: total volume wrongly differs"
done

# The .mesh input: tetmesh's own -g output of the manual's cube (6 tets in its Tetrahedra).
cp "$SRC/corpora/manual/cube.poly" "$WORK/cube.poly"
(cd "$WORK" && "$TETMESH" -pgQ cube.poly) || fail "cube: tetmesh -pgQ failed"
grep -q "^Tetrahedra" "$WORK/cube.1.mesh" || fail "cube: no Tetrahedra section in cube.1.mesh"
"$TETDIFF" --verbose --tetmesh "$TETMESH" --switches -p "$WORK/cube.1.mesh" >"$WORK/out" 2>&1
rc=$?
[ "$rc" -eq 0 ] || fail "cube.1.mesh -p: expected exit code 0 (agree)"
grep -q "not compared: .*region volumes: no -A" "$WORK/out" ||
  fail "cube.1.mesh -p: region volumes compared without -A"
"$TETDIFF" --verbose --tetmesh "$TETMESH" --switches -pA "$WORK/cube.1.mesh" >"$WORK/out" 2>&1
rc=$?
[ "$rc" -eq 0 ] || fail "cube.1.mesh -pA: expected exit code 0 (agree)"
grep -q "\[region volumes 1/1" "$WORK/out" || fail "cube.1.mesh -pA: region volumes not compared"

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "all passed"
