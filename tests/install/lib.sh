# Shared by the install tests: fail(), a scratch directory, and building a consumer project.
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# make_scratch BUILD: a fresh directory under the build tree, removed on exit.
make_scratch() {
  scratch=$(mktemp -d "$1/install-test.XXXXXX")
  trap 'rm -rf "$scratch"' EXIT
}

# build_consumer SOURCE BINARY PREFIX CXX GENERATOR: configure against PREFIX only and build;
# prints the log and fails when either step fails or tetmesh is found anywhere else.
build_consumer() {
  local src=$1 bin=$2 prefix=$3 cxx=$4 generator=$5
  if ! cmake -S "$src" -B "$bin" -G "$generator" -DCMAKE_BUILD_TYPE=Release \
       -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" \
       -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$bin.log" 2>&1 ||
     ! cmake --build "$bin" >>"$bin.log" 2>&1; then
    cat "$bin.log" >&2
    fail "consumer project $src does not build against $prefix"
  fi
  local found
  found=$(sed -n 's/^tetmesh_DIR:PATH=//p' "$bin/CMakeCache.txt")
  case "$found" in
    "$prefix"/*) ;;
    *) fail "find_package(tetmesh) used $found, not the package under $prefix" ;;
  esac
}
