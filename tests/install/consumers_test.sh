#!/usr/bin/env bash
# `cmake --install` of the build tree into a scratch prefix: the headers, libtetmesh, the
# programs and the CMake package are where docs/install.md says, and two projects build and run
# against them with find_package(tetmesh 0.1): consumer/ (tetmesh::tetmesh) and
# compat_consumer/ (the manual's tetcall.cxx on tetmesh::compat).
# Usage: consumers_test.sh BUILD_DIR SOURCE_DIR CXX GENERATOR LIBDIR VERSION PROGRAM...
set -euo pipefail
build=$1 source=$2 cxx=$3 generator=$4 libdir=$5 version=$6
shift 6
programs=("$@")
here=$source/tests/install
. "$here/lib.sh"
make_scratch "$build"
prefix=$scratch/prefix

cmake --install "$build" --prefix "$prefix" >"$scratch/install.log" 2>&1 ||
  { cat "$scratch/install.log" >&2; fail "cmake --install failed"; }

# Exactly the public headers, nothing from src/.
(cd "$source/include" && find tetmesh -name '*.h' | sort) >"$scratch/expected_headers"
(cd "$prefix/include" && find . -type f | sed 's|^\./||' | sort) >"$scratch/installed_headers"
diff -u "$scratch/expected_headers" "$scratch/installed_headers" ||
  fail "installed headers differ from include/tetmesh"
for f in "$libdir/libtetmesh.a" "$libdir/cmake/tetmesh/tetmeshConfig.cmake" \
         "$libdir/cmake/tetmesh/tetmeshConfigVersion.cmake" \
         "$libdir/cmake/tetmesh/tetmeshTargets.cmake"; do
  [ -f "$prefix/$f" ] || fail "$f is not installed"
done
for p in "${programs[@]}"; do
  [ -x "$prefix/bin/$p" ] || fail "bin/$p is not installed"
done
"$prefix/bin/tetmesh" -v | grep -qx "tetmesh $version.*" || fail "installed tetmesh -v is not $version"

# 0.x: another minor version may change the API, so the version file refuses it.
for want in 0.2 1.0; do
  answer=$(cmake -Dwant=$want -DCMAKE_PREFIX_PATH="$prefix" -P "$here/version_check.cmake" 2>&1)
  [ "$answer" = refused ] || fail "find_package(tetmesh $want) did not refuse version $version: $answer"
done

build_consumer "$here/consumer" "$scratch/consumer" "$prefix" "$cxx" "$generator"
"$scratch/consumer/consumer" || fail "the consumer's checks failed"

build_consumer "$here/compat_consumer" "$scratch/compat" "$prefix" "$cxx" "$generator"
[ -x "$scratch/compat/tetcall" ] || fail "tetcall.cxx did not build unchanged"
mkdir "$scratch/run"
(cd "$scratch/run" && "$scratch/compat/tetcall_check") || fail "tetcall's checks failed"
echo "install.consumers: ok"
