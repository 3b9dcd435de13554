#!/usr/bin/env bash
# `cpack -G DEB` in the build tree: the package's control fields, and its programs, headers and
# CMake package extracted into a scratch root (dpkg-deb -x): usr/bin/tetmesh -v prints the
# version and meshes a .node; the consumer project builds against usr/ there.
# Usage: deb_test.sh BUILD_DIR SOURCE_DIR CXX GENERATOR LIBDIR VERSION PROGRAM...
set -euo pipefail
build=$1 source=$2 cxx=$3 generator=$4 libdir=$5 version=$6
shift 6
programs=("$@")
here=$source/tests/install
. "$here/lib.sh"
make_scratch "$build"

(cd "$build" && cpack -G DEB -B "$scratch/pkg") >"$scratch/cpack.log" 2>&1 ||
  { cat "$scratch/cpack.log" >&2; fail "cpack -G DEB failed"; }
arch=$(dpkg --print-architecture)
deb=$scratch/pkg/tetmesh_${version}_$arch.deb
[ -f "$deb" ] || { ls "$scratch/pkg" >&2; fail "no $(basename "$deb")"; }

field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = tetmesh ] || fail "Package is $(field Package)"
[ "$(field Version)" = "$version" ] || fail "Version is $(field Version)"
[ "$(field Architecture)" = "$arch" ] || fail "Architecture is $(field Architecture)"
field Maintainer | grep -q '<.*@.*>' || fail "Maintainer '$(field Maintainer)' has no address"
field Description | grep TetGen >/dev/null || fail "no Description"
depends=$(field Depends)

root=$scratch/root
dpkg-deb -x "$deb" "$root"
# Dynamically linked programs need the C and C++ runtimes in Depends (dpkg-shlibdeps); the
# default build links them statically (cmake/static_programs.cmake), which needs nothing.
if readelf -l "$root/usr/bin/tetmesh" | grep "Requesting program interpreter" >/dev/null; then
  for d in libc6 libstdc++6 libgcc-s1; do
    echo "$depends" | grep -q "\b$d\b" || fail "Depends ($depends) lacks $d"
  done
fi
for p in "${programs[@]}"; do
  [ -x "$root/usr/bin/$p" ] || fail "usr/bin/$p is not in the package"
done
for f in usr/include/tetmesh/tetrahedralize.h \
         usr/include/tetmesh/compat/tetgen.h "usr/$libdir/libtetmesh.a" \
         "usr/$libdir/cmake/tetmesh/tetmeshConfig.cmake" usr/share/doc/tetmesh/copyright; do
  [ -e "$root/$f" ] || fail "$f is not in the package"
done
"$root/usr/bin/tetmesh" -v | grep -qx "tetmesh $version.*" || fail "usr/bin/tetmesh -v is not $version"
cp "$source/tests/data/cube.node" "$scratch/cube.node"
"$root/usr/bin/tetmesh" -Q "$scratch/cube.node" || fail "usr/bin/tetmesh cannot mesh cube.node"
tets=$(head -1 "$scratch/cube.1.ele" | awk '{print $1}')
[ "${tets:-0}" -gt 0 ] || fail "cube.1.ele holds no tets"

# The package's CMake files are relocatable: a consumer finds them under the scratch root.
build_consumer "$here/consumer" "$scratch/consumer" "$root/usr" "$cxx" "$generator"
"$scratch/consumer/consumer" || fail "the consumer built from the package failed its checks"
echo "install.deb: ok ($(basename "$deb"), Depends: $depends)"
