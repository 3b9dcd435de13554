# Progress line and Ctrl-C: shown on a terminal only, never in pipes, files or with -Q; a SIGINT
# ends the run with exit 7 and leaves no output files.
source "$(dirname "$0")/lib.sh"
set -e
command -v script >/dev/null || { echo "FAIL: util-linux 'script' is needed for a pseudo-terminal" >&2; exit 1; }
PY=/usr/bin/python3
$PY "$SRC/tools/gen_points" uniform 200000 "$WORK/big.node" >/dev/null

# On a pseudo-terminal, with the delay set to 0, the line appears and counts up to 100%.
cd "$WORK"
TETMESH_PROGRESS_AFTER=0 script -qec "'$TETMESH' big.node" /dev/null >"$WORK/tty.txt" || true
rc=0; out=$(cat -v "$WORK/tty.txt"); err=""
expect_out "tetmesh: delaunay 0%" "terminal shows the phase"
expect_out "tetmesh: delaunay 100%" "terminal reaches 100%"
expect_out "^[[K" "line is erased in place"
expect_out "Total running seconds" "run completes under a terminal"
for f in big.1.node big.1.ele big.1.face; do
  grep -q "delaunay" "$f" && fail "$f contains the progress line"
done
rm -f big.1.*

# -Q on a terminal: nothing at all.
TETMESH_PROGRESS_AFTER=0 script -qec "'$TETMESH' -Q big.node" /dev/null >"$WORK/tty.txt" || true
out=$(cat -v "$WORK/tty.txt")
[ -z "$out" ] || fail "-Q on a terminal printed: $(head -c 200 <<<"$out")"
rm -f big.1.*

# Piped: no progress line on stderr, even with the delay at 0.
TETMESH_PROGRESS_AFTER=0 run "$TETMESH" big.node
expect_rc 0 "piped run"
grep -q "delaunay [0-9]*%" <<<"$err" && fail "piped stderr has the progress line"
grep -q "delaunay [0-9]*%" <<<"$out" && fail "piped stdout has the progress line"
rm -f big.1.*

# A terminal run shorter than the default 2 s delay draws nothing.
cp "$SRC/tests/data/cube.node" "$WORK/cube.node"
run script -qec "'$TETMESH' cube.node" /dev/null
expect_out "Writing cube.1.node" "short terminal run"
grep -q "tetmesh: delaunay" <<<"$out" && fail "a short run drew the progress line" 

# SIGINT once the Delaunay phase has started: exit 7, a clear message, no output files.
# (The child gets SIGINT back at its default: a background job of a script starts ignoring it.)
run $PY - "$TETMESH" "$WORK" <<'PYEOF'
import os, signal, subprocess, sys, time
tetmesh, work = sys.argv[1], sys.argv[2]
p = subprocess.Popen([tetmesh, "big.node"], cwd=work, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                     text=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
line = p.stdout.readline()
while line and "Delaunizing" not in line:
    line = p.stdout.readline()
time.sleep(0.2)
p.send_signal(signal.SIGINT)
out, err = p.communicate()
print("rc=%d" % p.returncode)
print("err=" + err.strip())
print("files=" + " ".join(sorted(f for f in os.listdir(work) if f.startswith("big.1."))))
PYEOF
expect_rc 0 "the SIGINT driver ran"
expect_out "rc=7" "SIGINT gives exit 7"
expect_out "err=tetmesh: error: interrupted; no files written" "SIGINT message"
expect_out "files=" "file list printed"
grep -q "^files=$" <<<"$out" || fail "SIGINT left output files"
finish
