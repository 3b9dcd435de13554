# Usage, help, version and switch errors of the tetmesh command line.
source "$(dirname "$0")/lib.sh" "$@"
set -e

run "$TETMESH"
[ "$rc" -ne 0 ] || fail "no arguments must exit non-zero"
expect_err "Usage: tetmesh" "no arguments"

run "$TETMESH" -h
expect_rc 0 "-h"
for s in p q a A r i Y M S T d z j o2 f e n g G O k J B N E F I C Q V v h; do
  grep -qE -- "^  -$s " <<<"$out" || fail "-h lists no line for -$s"
done

run "$TETMESH" -v
expect_rc 0 "-v"
expect_out "tetmesh " "-v"

run "$TETMESH" -pqx whatever.poly
expect_rc 1 "unknown switch"
expect_err "switch 'x'" "unknown switch"
expect_err "tetmesh: error:" "unknown switch"

run "$TETMESH" -o3 a.node
expect_rc 1 "-o3"
expect_err "switch 'o'" "-o3"

run "$TETMESH" "$WORK/missing.node"
expect_rc 2 "missing input"
expect_err "missing.node" "missing input"

run "$TETMESH" -p "$WORK/nothing"
expect_rc 2 "-p without .poly/.smesh"
expect_err "nothing.poly" "-p without .poly/.smesh"

run "$TETMESH" a.node b.node
expect_rc 1 "two inputs"

run "$TETMESH" -pr x
expect_rc 1 "-p with -r"
finish
