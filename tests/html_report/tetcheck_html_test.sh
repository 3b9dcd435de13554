# tetcheck --html on a passing mesh and on one with a flipped tet; then chromium renders both
# pages (no console message; the passing page's DOM has the SVG pictures and its script ran)
# and screenshots the failing one into the build tree (OUT_DIR/fail.png, beside fail.html).
# usage: bash tetcheck_html_test.sh TETCHECK TETMESH SOURCE_DIR OUT_DIR
set -u
TETCHECK=$1
TETMESH=$2
SRC=$3
OUT=$4
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$OUT"
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
has() { grep -qF -- "$2" "$1" || fail "$3: $1 lacks '$2'"; }
lacks() { ! grep -qF -- "$2" "$1" || fail "$3: $1 must not contain '$2'"; }
count() { grep -oF -- "$2" "$1" | wc -l; }
# The culprit polygons of the cut (one per line between <g class="cut-culprit"> and </g>).
culprit_polygons() { awk '/^<g class="cut-culprit">/ { on = 1; next } on && /^<\/g>/ { on = 0 } on' "$1"; }

# A Delaunay mesh of 1000 points; file numbering from 1.
cp "$SRC/corpora/points/uniform_1000.node" "$WORK/u.node"
"$TETMESH" -Q "$WORK/u.node" || fail "tetmesh could not mesh the points"

"$TETCHECK" "$WORK/u.1" --delaunay --html "$WORK/pass.html" >"$WORK/pass.out" 2>&1
rc=$?
[ "$rc" -eq 0 ] || fail "passing mesh: exit code $rc (want 0): $(head -c 400 "$WORK/pass.out")"
has "$WORK/pass.html" "<h1>PASS</h1>" "passing mesh verdict"
for check in orientation delaunay cgal_identity; do
  grep -qE "id=\"check-$check\"><td>$check</td><td class=\"status\">PASS" "$WORK/pass.html" ||
    fail "passing mesh: no PASS row for $check"
done
grep -qF '<g class="cut-culprit">' "$WORK/pass.html" || fail "passing mesh: no culprit group in the cut"
[ -z "$(culprit_polygons "$WORK/pass.html")" ] || fail "passing mesh: culprits drawn in the cut"

# Flip tet 7 (swap its first two corners): orientation and volume must fail and name it.
# The base name carries HTML metacharacters: the page must show them escaped.
bad="$WORK/b<i>&x"
cp "$WORK/u.1.node" "$bad.node"
awk 'NR == 8 { t = $2; $2 = $3; $3 = t } { print }' "$WORK/u.1.ele" >"$bad.ele"
"$TETCHECK" "$bad" --html "$WORK/fail.html" >"$WORK/fail.out" 2>&1
rc=$?
[ "$rc" -eq 1 ] || fail "flipped tet: exit code $rc (want 1): $(head -c 400 "$WORK/fail.out")"
grep -qF "tet 7 [" "$WORK/fail.out" || fail "flipped tet: the text output does not name tet 7"
has "$WORK/fail.html" "<h1>FAIL</h1>" "flipped tet verdict"
grep -qE 'id="check-orientation"><td>orientation</td><td class="status">FAIL' "$WORK/fail.html" ||
  fail "flipped tet: no FAIL row for orientation"
has "$WORK/fail.html" 'tet <a class="tet" href="#cut" data-tet="7">7</a>' "culprit id in the checks table"
has "$WORK/fail.html" 'through the centroid of tet 7' "the cut goes through the culprit"
culprit_polygons "$WORK/fail.html" | grep -qF '<polygon data-tet="7"' ||
  fail "flipped tet: tet 7 is not drawn as a culprit in the cut"
has "$WORK/fail.html" 'b&lt;i&gt;&amp;x' "escaped file name"
lacks "$WORK/fail.html" 'b<i>&x' "raw file name"

# A non-Delaunay face: two tets on triangle 1 2 3 with apexes 4 (high) and 5 (close below, so
# inside the sphere of 1 2 3 4). Only the delaunay check runs: its failing face names no tet,
# and its culprits must be both tets.
printf '5 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0.3 0.3 2\n5 0.3 0.3 -0.1\n' >"$WORK/nd.node"
printf '2 4 0\n1 1 2 3 4\n2 1 3 2 5\n' >"$WORK/nd.ele"
"$TETCHECK" "$WORK/nd" --checks delaunay --html "$WORK/nd.html" >"$WORK/nd.out" 2>&1
rc=$?
[ "$rc" -eq 1 ] || fail "non-Delaunay face: exit code $rc (want 1): $(head -c 400 "$WORK/nd.out")"
grep -qE 'id="check-delaunay"><td>delaunay</td><td class="status">FAIL' "$WORK/nd.html" ||
  fail "non-Delaunay face: no FAIL row for delaunay"
has "$WORK/nd.html" "face [1 3 2 4 5]" "non-Delaunay face: the face and its apexes in the table"
for t in 1 2; do
  culprit_polygons "$WORK/nd.html" | grep -qF "<polygon data-tet=\"$t\"" ||
    fail "non-Delaunay face: tet $t is not drawn as a culprit in the cut"
done

# Self-contained: nothing to fetch, exactly one inline script, the three histograms.
for page in "$WORK/pass.html" "$WORK/fail.html" "$WORK/nd.html"; do
  lacks "$page" "http" "self-contained page"
  lacks "$page" "<link" "self-contained page"
  lacks "$page" "src=" "self-contained page"
  [ "$(count "$page" '<script>')" -eq 1 ] || fail "$page: want exactly one inline <script>"
  [ "$(count "$page" '<svg class="hist"')" -eq 3 ] || fail "$page: want 3 histograms"
done

"$TETCHECK" "$WORK/u.1" --html "$WORK/cut.html" --cut y=0.25 >/dev/null 2>&1 || fail "--cut y=0.25"
has "$WORK/cut.html" "<b>y = 0.25</b> (as asked (--cut))" "--cut y=0.25 on the page"
"$TETCHECK" "$WORK/u.1" --html "$WORK/cut.html" --cut w >/dev/null 2>&1
[ $? -eq 2 ] || fail "--cut w must be a usage error"
"$TETCHECK" "$WORK/u.1" --cut z >/dev/null 2>&1
[ $? -eq 2 ] || fail "--cut without --html must be a usage error"
"$TETCHECK" "$WORK/u.1" --html "$WORK/no/such/dir/r.html" >/dev/null 2>&1
[ $? -eq 2 ] || fail "an unwritable --html path must exit 2"

# Chromium: fails the test when missing (tools/setup installs it). Offline: every host name
# resolves to nothing, so a page that fetched anything would log a console error.
CHROMIUM=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$CHROMIUM" ]; then
  fail "chromium is not installed (tools/setup installs it)"
else
  chrome() {
    "$CHROMIUM" --headless=new --no-sandbox --disable-gpu --no-first-run --disable-extensions \
      --host-resolver-rules="MAP * ~NOTFOUND" --user-data-dir="$WORK/profile" \
      --enable-logging=stderr --v=0 "$@"
  }
  # The passing page: its DOM after the script ran. The failing one (which only adds culprit
  # rows and polygons): a screenshot. Both must log nothing to the console.
  chrome --dump-dom "file://$WORK/pass.html" >"$WORK/pass.dom" 2>"$WORK/pass.log"
  [ $? -eq 0 ] || fail "chromium could not load pass.html: $(tail -c 400 "$WORK/pass.log")"
  has "$WORK/pass.dom" 'data-report="ready"' "pass.html: the page script ran to its end"
  [ "$(count "$WORK/pass.dom" '<svg class="hist"')" -eq 3 ] || fail "pass.dom: want 3 histograms"
  has "$WORK/pass.dom" '<svg class="cut"' "pass.dom: the cut picture"
  has "$WORK/pass.dom" '<path class="cut-other" d="M' "pass.dom: sections in the cut"
  rm -f "$OUT/fail.png"
  chrome --screenshot="$OUT/fail.png" --window-size=1280,2000 --hide-scrollbars \
    "file://$WORK/fail.html" >"$WORK/fail.log" 2>&1
  for name in pass fail; do
    if grep -q "CONSOLE" "$WORK/$name.log"; then
      fail "$name.html logged to the console: $(grep CONSOLE "$WORK/$name.log" | head -c 600)"
    fi
  done
  cp "$WORK/fail.html" "$OUT/fail.html"
  # PNG signature, then the IHDR width and height (big-endian) at bytes 16..23.
  if [ ! -s "$OUT/fail.png" ]; then
    fail "no screenshot: $(tail -c 400 "$WORK/fail.log")"
  else
    size=$(od -An -tx1 -j16 -N8 "$OUT/fail.png" | tr -d ' \n')
    [ "$size" = "00000500000007d0" ] || fail "screenshot is not 1280x2000 (IHDR $size)"
    [ "$(stat -c %s "$OUT/fail.png")" -gt 20000 ] || fail "screenshot is nearly empty"
  fi
fi

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "all passed"
