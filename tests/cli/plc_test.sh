# -p (constrained Delaunay of a PLC) and -pd (intersection detection) through the CLI: output
# naming, the switches that select outputs, region attributes, facet markers, error exits that
# write nothing, the -S budget.
source "$(dirname "$0")/lib.sh" "$@"
set -e
cp "$SRC"/corpora/manual/{cube,bar,bar2}.poly "$WORK/"
PUB="$SRC/corpora/public"

header() { head -1 "$1"; }
# Data lines (no comments) of a TetGen file, header excluded.
body() { awk 'NR > 1 && $1 !~ /^#/ && NF > 0' "$1"; }
# Number of columns of the first data line.
columns() { body "$1" | head -1 | awk '{print NF}'; }

# --- -p on the manual's PLCs: xxx.1.node/.ele/.face, exit 0 ---------------------------------
for m in cube bar bar2; do
  run "$TETMESH" -pQ "$WORK/$m.poly"
  expect_rc 0 "-p $m.poly"
  for ext in node ele face; do expect_file "$WORK/$m.1.$ext" "-p $m.poly"; done
  for ext in edge neigh mesh msh off; do expect_no_file "$WORK/$m.1.$ext" "-p $m.poly"; done
  header "$WORK/$m.1.ele" | grep -qE '^ *[1-9][0-9]* +4 +0 *$' ||
    fail "-p $m: .ele header '$(header "$WORK/$m.1.ele")'"
done
# "tetmesh -p xxx" reads xxx.poly (manual 3.2.1).
rm -f "$WORK"/bar.1.*
run "$TETMESH" -pQ "$WORK/bar"
expect_rc 0 "-p without extension"
expect_file "$WORK/bar.1.ele" "-p without extension"
run "$TETMESH" -p "$WORK/bar.poly"
expect_out "Mesh tetrahedra:" "-p statistics"

# .face markers are the facet markers of bar.poly: -1 on the face z = 0, -2 on z = 12, 0 else.
markers=$(body "$WORK/bar.1.face" | awk '{print $5}' | sort -n | uniq | tr '\n' ' ')
[ "$markers" = "-2 -1 0 " ] || fail "bar .face markers are '$markers', not '-2 -1 0'"
misplaced=$(awk 'FNR == 1 { file++ } $1 ~ /^#/ || FNR == 1 { next }
  file == 1 { z[$1] = $4; next }
  ($5 == -1 && (z[$2] != 0 || z[$3] != 0 || z[$4] != 0)) ||
  ($5 == -2 && (z[$2] != 12 || z[$3] != 12 || z[$4] != 12)) { bad++ }
  END { print bad + 0 }' "$WORK/bar.1.node" "$WORK/bar.1.face")
[ "$misplaced" -eq 0 ] || fail "$misplaced marked faces of bar are off their facet"

# --- -A / -AA on bar2 (regions -10 and -20) ---------------------------------------------------
run "$TETMESH" -pAQ "$WORK/bar2.poly"
expect_rc 0 "-pA bar2"
header "$WORK/bar2.1.ele" | grep -qE '^ *[0-9]+ +4 +1 *$' || fail "-pA: .ele header has 1 attribute"
regions=$(body "$WORK/bar2.1.ele" | awk '{print $6 + 0}' | sort -n | uniq | tr '\n' ' ')
[ "$regions" = "-20 -10 " ] || fail "-pA bar2 region values '$regions', not '-20 -10'"
# Without region points, -AA numbers the two regions itself, each nonzero and distinct.
sed '/^# Part 4/,$d' "$WORK/bar2.poly" >"$WORK/bar2n.poly"
echo 0 >>"$WORK/bar2n.poly"
run "$TETMESH" -pAAQ "$WORK/bar2n.poly"
expect_rc 0 "-pAA"
regions=$(body "$WORK/bar2n.1.ele" | awk '{print $6 + 0}' | sort -n | uniq)
[ "$(wc -l <<<"$regions")" -eq 2 ] || fail "-pAA gives $(wc -l <<<"$regions") regions, not 2"
grep -qx 0 <<<"$regions" && fail "-pAA left a region at 0"
run "$TETMESH" -pAQ "$WORK/bar2n.poly"
regions=$(body "$WORK/bar2n.1.ele" | awk '{print $6 + 0}' | sort -n | uniq | tr '\n' ' ')
[ "$regions" = "0 " ] || fail "-pA without region points gives '$regions', not 0"

# --- -CC ----------------------------------------------------------------------------------------
run "$TETMESH" -pCC "$WORK/bar2.poly"
expect_rc 0 "-pCC bar2"
expect_out "Checking constrained Delaunay property" "-pCC"

# --- output switches on a PLC mesh -------------------------------------------------------------
rm -f "$WORK"/bar.1.*
run "$TETMESH" -pQ "$WORK/bar.poly"
tets=$(header "$WORK/bar.1.ele" | awk '{print $1}')
hull=$(header "$WORK/bar.1.face" | awk '{print $1}')
points=$(header "$WORK/bar.1.node" | awk '{print $1}')
run "$TETMESH" -pfQ "$WORK/bar.poly"
faces=$(header "$WORK/bar.1.face" | awk '{print $1}')
[ $((4 * tets + hull)) -eq $((2 * faces)) ] || fail "-pf lists every face once (4T + H = 2F)"
[ "$(body "$WORK/bar.1.face" | awk '$5 == 0' | wc -l)" -ge $((faces - hull)) ] ||
  fail "-pf: interior faces have marker 0"

run "$TETMESH" -peQ "$WORK/bar.poly"
expect_file "$WORK/bar.1.edge" "-pe"
header "$WORK/bar.1.edge" | grep -qE '^ *[1-9][0-9]* +1 *$' || fail "-pe .edge header"
[ "$(columns "$WORK/bar.1.edge")" -eq 4 ] || fail "-pe: .edge lines are 'i a b marker'"

run "$TETMESH" -pnQ "$WORK/bar.poly"
expect_file "$WORK/bar.1.neigh" "-pn"
header "$WORK/bar.1.neigh" | grep -qE "^ *$tets +4 *\$" || fail "-pn .neigh header"

run "$TETMESH" -po2Q "$WORK/bar.poly"
header "$WORK/bar.1.ele" | grep -qE "^ *$tets +10 +0 *\$" || fail "-po2 writes 10-node tets"
[ "$(columns "$WORK/bar.1.ele")" -eq 11 ] || fail "-po2: .ele lines have 11 columns"
[ "$(header "$WORK/bar.1.node" | awk '{print $1}')" -gt "$points" ] || fail "-po2 adds nodes"

rm -f "$WORK"/bar.1.*
run "$TETMESH" -pgGOQ "$WORK/bar.poly"
expect_rc 0 "-pgGO"
expect_file "$WORK/bar.1.mesh" "-pg"
grep -q '^Tetrahedra' "$WORK/bar.1.mesh" || fail "-pg: .mesh has no Tetrahedra section"
expect_file "$WORK/bar.1.msh" "-pG"
expect_file "$WORK/bar.1.off" "-pO"
head -1 "$WORK/bar.1.off" | grep -q '^OFF' || fail "-pO: .off starts with OFF"

run "$TETMESH" -pzQ "$WORK/bar.poly"
for ext in node ele face; do
  body "$WORK/bar.1.$ext" | head -1 | grep -qE '^ *0 ' || fail "-pz numbers .$ext from 0"
done
[ "$(body "$WORK/bar.1.face" | awk '{print $2; print $3; print $4}' | sort -n | head -1)" = 0 ] ||
  fail "-pz: .face corners from 0"

run "$TETMESH" -pBQ "$WORK/bar.poly"
[ "$(columns "$WORK/bar.1.face")" -eq 4 ] || fail "-pB: .face lines have no marker"
header "$WORK/bar.1.node" | grep -qE '^ *[0-9]+ +3 +0 +0 *$' || fail "-pB: .node has no markers"
run "$TETMESH" -pQ "$WORK/bar.poly"
[ "$(columns "$WORK/bar.1.face")" -eq 5 ] || fail "-p: .face lines carry a marker"

for s in N E F; do
  rm -f "$WORK"/bar.1.*
  run "$TETMESH" -p${s}Q "$WORK/bar.poly"
  expect_rc 0 "-p$s"
  case $s in N) gone=node ;; E) gone=ele ;; F) gone=face ;; esac
  expect_no_file "$WORK/bar.1.$gone" "-p$s"
  for ext in node ele face; do [ $ext = $gone ] || expect_file "$WORK/bar.1.$ext" "-p$s"; done
done

rm -f "$WORK"/bar.1.*
cp "$WORK/bar.poly" "$WORK/bar.orig"
run "$TETMESH" -pIQ "$WORK/bar.poly"
expect_rc 0 "-pI"
expect_file "$WORK/bar.ele" "-pI"
expect_file "$WORK/bar.face" "-pI"
expect_no_file "$WORK/bar.node" "-pI"
expect_no_file "$WORK/bar.1.ele" "-pI"
cmp -s "$WORK/bar.poly" "$WORK/bar.orig" || fail "-pI changed the input"
rm -f "$WORK/bar.ele" "$WORK/bar.face"

# -J keeps an input point no tet uses (one outside the bar); without -J it is dropped.
awk 'NR == 3 { print "9 3 0 0"; next } { print } / 0 2 12$/ { print "9 20 20 20" }' \
  "$WORK/bar.poly" >"$WORK/barx.poly"
run "$TETMESH" -pQ "$WORK/barx.poly"
expect_rc 0 "-p with an unused point"
kept=$(header "$WORK/barx.1.node" | awk '{print $1}')
grep -qE '^ *[0-9]+ +20 +20 +20' "$WORK/barx.1.node" && fail "-p kept the unused point"
run "$TETMESH" -pJQ "$WORK/barx.poly"
[ "$(header "$WORK/barx.1.node" | awk '{print $1}')" -eq $((kept + 1)) ] ||
  fail "-pJ keeps the unused point"
grep -qE '^ *[0-9]+ +20 +20 +20' "$WORK/barx.1.node" || fail "-pJ lost the unused point"

# --- public surfaces: .off .stl .ply .smesh ----------------------------------------------------
for f in TetGenTests/cgal/step.off TetGen.jl/test/surfaceModels/cube.stl \
  TetGen.jl/test/surfaceModels/bar.ply TetGenTests/testingdrafts/wedge-2.smesh; do
  name=$(basename "$f")
  base=${name%.*}
  cp "$PUB/$f" "$WORK/$name"
  run "$TETMESH" -pQ "$WORK/$name"
  expect_rc 0 "-p $name"
  for ext in node ele face; do expect_file "$WORK/$base.1.$ext" "-p $name"; done
  [ "$(header "$WORK/$base.1.ele" | awk '{print $1}')" -gt 0 ] || fail "-p $name: no tets"
done

# --- error exits write nothing -----------------------------------------------------------------
# Two unit cubes, the second shifted by (0.5, 0.5, 0.5): their facets cross.
{
  echo "16 3 0 0"
  i=1
  for o in 0 0.5; do
    for z in 0 1; do for y in 0 1; do for x in 0 1; do
      echo "$i $(awk "BEGIN { print $x + $o, $y + $o, $z + $o }")"
      i=$((i + 1))
    done; done; done
  done
  echo "12 1"
  m=1
  for b in 0 8; do
    for q in "1 3 4 2" "5 6 8 7" "1 2 6 5" "3 7 8 4" "1 5 7 3" "2 4 8 6"; do
      echo "1 0 $m"
      echo "4 $(for c in $q; do printf '%d ' $((c + b)); done)"
      m=$((m + 1))
    done
  done
  echo 0
  echo 0
} >"$WORK/two.poly"
run "$TETMESH" -p "$WORK/two.poly"
expect_rc 4 "intersecting cubes"
expect_err "intersects itself" "intersecting cubes"
# Each facet named with its line: facet f's header is line 17 + 2f of two.poly.
pairs=$(grep -oE 'facets [0-9]+ \([^)]*two\.poly:[0-9]+\) and [0-9]+ \([^)]*two\.poly:[0-9]+\)' \
  <<<"$err" | sed -E 's/[^0-9]*([0-9]+) \([^)]*:([0-9]+)\) and ([0-9]+) \([^)]*:([0-9]+)\)/\1 \2 \3 \4/' || true)
[ -n "$pairs" ] || fail "intersecting cubes: facets not named with their lines"
awk '$2 != 17 + 2 * $1 || $4 != 17 + 2 * $3 { bad = 1 } END { exit bad }' <<<"$pairs" ||
  fail "intersecting cubes: wrong facet lines in '$err'"
for ext in node ele face; do expect_no_file "$WORK/two.1.$ext" "intersecting cubes"; done

# The manual's cube without its left facet: an open surface.
printf '%s\n' "8 3 0 0" "1 0 0 0" "2 1 0 0" "3 1 1 0" "4 0 1 0" "5 0 0 1" "6 1 0 1" "7 1 1 1" \
  "8 0 1 1" "5 0" 1 "4 1 2 3 4" 1 "4 5 6 7 8" 1 "4 1 2 6 5" 1 "4 2 3 7 6" 1 "4 3 4 8 7" 0 0 \
  >"$WORK/open.poly"
run "$TETMESH" -p "$WORK/open.poly"
expect_rc 4 "open surface"
expect_err "encloses no volume" "open surface"
for ext in node ele face; do expect_no_file "$WORK/open.1.$ext" "open surface"; done

sed 's/^4 1 2 3 4 .*/4 1 2 2 3/' "$WORK/cube.poly" >"$WORK/degen.poly"
run "$TETMESH" -p "$WORK/degen.poly"
expect_rc 3 "repeated corner"
expect_err "repeats" "repeated corner"
for ext in node ele face; do expect_no_file "$WORK/degen.1.$ext" "repeated corner"; done

# Schönhardt's twisted prism has no tetrahedralization without a Steiner point: -S0 refuses.
cat >"$WORK/schoenhardt.poly" <<'EOF'
6 3 0 0
1 1 0 0
2 -0.5 0.8660254037844386 0
3 -0.5 -0.8660254037844386 0
4 0.8660254037844386 0.5 1
5 -0.8660254037844386 0.5 1
6 0 -1 1
8 0
1
3 1 3 2
1
3 4 5 6
1
3 1 2 5
1
3 1 5 4
1
3 2 3 6
1
3 2 6 5
1
3 3 1 4
1
3 3 4 6
0
0
EOF
run "$TETMESH" -pQ "$WORK/schoenhardt.poly"
expect_rc 0 "Schönhardt prism with Steiner points"
[ "$(header "$WORK/schoenhardt.1.node" | awk '{print $1}')" -gt 6 ] ||
  fail "Schönhardt prism meshed without a Steiner point"
rm -f "$WORK"/schoenhardt.1.*
run "$TETMESH" -pS0 "$WORK/schoenhardt.poly"
expect_rc 4 "-S0 Schönhardt"
expect_err "Steiner points (the -S budget)" "-S0 Schönhardt"
for ext in node ele face; do expect_no_file "$WORK/schoenhardt.1.$ext" "-S0"; done

# --- -d: intersection detection ----------------------------------------------------------------
run "$TETMESH" -pd "$WORK/two.poly"
expect_rc 4 "-pd intersecting cubes"
expect_out "Detecting self-intersecting facets" "-pd"
pairs=$(grep -cE '^  Facet #[0-9]+ intersects facet #[0-9]+ at triangles: \([^,]*two\.poly:[0-9]+, [^,]*two\.poly:[0-9]+\)$' <<<"$out" || true)
[ "$pairs" -gt 0 ] || fail "-pd printed no pair (with both facets' file:line)"
# The places are the facets' own lines (facet f's header is line 17 + 2f).
grep -E '^  Facet #' <<<"$out" |
  sed -E 's/^  Facet #([0-9]+) intersects facet #([0-9]+) at triangles: \([^:]*:([0-9]+), [^:]*:([0-9]+)\)$/\1 \3 \2 \4/' |
  awk '$2 != 17 + 2 * $1 || $4 != 17 + 2 * $3 { bad = 1 } END { exit bad }' ||
  fail "-pd: the facets' lines are not theirs"
[ "$(grep -cE '^    \( *[0-9]+, +[0-9]+, +[0-9]+\) and \( *[0-9]+, +[0-9]+, +[0-9]+\)$' \
  <<<"$out")" -eq "$pairs" ] || fail "-pd: one corner line per pair"
expect_out "!! Found $pairs pairs of faces are intersecting." "-pd count"
# A pair always joins the two cubes (facets 1-6 and 7-12).
grep -E '^  Facet #' <<<"$out" | grep -vqE '#[1-6] intersects facet #([7-9]|1[0-2]) ' &&
  fail "-pd: a pair within one cube"
expect_err "intersects itself" "-pd error message"
expect_file "$WORK/two.1.node" "-pd"
expect_file "$WORK/two.1.face" "-pd"
for ext in ele edge neigh; do expect_no_file "$WORK/two.1.$ext" "-pd"; done
header "$WORK/two.1.node" | grep -qE '^ *16 +3 ' || fail "-pd .node holds the 16 input points"
nf=$(header "$WORK/two.1.face" | awk '{print $1}')
header "$WORK/two.1.face" | grep -qE '^ *[1-9][0-9]* +1 *$' || fail "-pd .face header"
[ "$nf" -le $((2 * pairs)) ] || fail "-pd .face has $nf triangles for $pairs pairs"
[ "$(body "$WORK/two.1.face" | awk '{print $2, $3, $4}' | sort -u | wc -l)" -eq "$nf" ] ||
  fail "-pd lists a triangle twice"
[ "$(body "$WORK/two.1.face" | awk '$5 < 1 || $5 > 12' | wc -l)" -eq 0 ] ||
  fail "-pd .face markers are the facet markers (1-12)"
# Corners in the file's numbering: the triangles of the second cube use points 9-16.
[ "$(body "$WORK/two.1.face" | awk '$5 >= 7 && ($2 < 9 || $3 < 9 || $4 < 9)' | wc -l)" -eq 0 ] ||
  fail "-pd .face corners are not the input points"

rm -f "$WORK"/two.1.*
run "$TETMESH" -pdzQ "$WORK/two.poly"
expect_rc 4 "-pdzQ"
[ -z "$out" ] || fail "-pdQ printed to stdout"
expect_err "intersects itself" "-pdzQ"
body "$WORK/two.1.node" | head -1 | grep -qE '^ *0 ' || fail "-pdz numbers .node from 0"
[ "$(body "$WORK/two.1.face" | awk '$5 >= 7 && ($2 < 8 || $3 < 8 || $4 < 8)' | wc -l)" -eq 0 ] ||
  fail "-pdz .face corners from 0"

rm -f "$WORK"/bar.1.*
run "$TETMESH" -pd "$WORK/bar.poly"
expect_rc 0 "-pd on a clean PLC"
expect_out "No faces are intersecting." "-pd clean"
for ext in node ele face; do expect_no_file "$WORK/bar.1.$ext" "-pd clean"; done

run "$TETMESH" -pd "$WORK/degen.poly"
expect_rc 3 "-pd on a malformed PLC"

run "$TETMESH" -d "$WORK/two.poly"
[ "$rc" -eq 1 ] || fail "-d without -p is a usage error"
finish
