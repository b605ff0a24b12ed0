#!/usr/bin/env bash
# The build fingerprint (cmake/fingerprint.cmake) changes with any edit of a
# library source, header or CMake file, and with the build configuration, and
# with nothing else. Runs the script on a copy of the tree.
#   fingerprint_test.sh SOURCE_DIR
set -u
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAILED: $name"; fi
}
mkdir -p "$tmp/tree"
cp -r "$src/src" "$src/include" "$src/cmake" "$src/CMakeLists.txt" "$tmp/tree/"
mkdir -p "$tmp/tree/docs" && echo "a page" >"$tmp/tree/docs/page.md"
print() {  # print [CONFIG]: the fingerprint of the copy
  cmake -DSOURCE_DIR="$tmp/tree" "-DCONFIG_TEXT=${1:-gcc 12; Release}" -DPRINT=ON -P "$src/cmake/fingerprint.cmake" 2>&1
}
base=$(print)
check "a fingerprint is 64 hex digits" test "$(printf %s "$base" | grep -cE '^[0-9a-f]{64}$')" -eq 1
check "the same tree gives the same fingerprint" test "$(print)" = "$base"
echo "// a comment" >>"$tmp/tree/src/algo/gail.cpp"
edited=$(print)
check "an edit of a learner's source changes it" test "$edited" != "$base"
echo "// a comment" >>"$tmp/tree/include/psd/core/types.hpp"
check "an edit of a header changes it" test "$(print)" != "$edited"
edited=$(print)
echo "more" >>"$tmp/tree/docs/page.md"
check "docs are not part of it" test "$(print)" = "$edited"
check "the build configuration is part of it" test "$(print 'gcc 12; Debug')" != "$edited"
touch "$tmp/tree/src/algo/new_learner.cpp"
check "a new source file changes it" test "$(print)" != "$edited"
# the generated source: written, and left alone when nothing changed
out="$tmp/build_fingerprint.cpp"
cmake -DSOURCE_DIR="$tmp/tree" -DCONFIG_TEXT=x -DVERSION=0.1.0 -DOUTPUT="$out" -P "$src/cmake/fingerprint.cmake"
check "the source holds the fingerprint" grep -q "$(cmake -DSOURCE_DIR="$tmp/tree" -DCONFIG_TEXT=x -DPRINT=ON -P "$src/cmake/fingerprint.cmake" 2>&1)" "$out"
before=$(stat -c %Y.%N "$out" 2>/dev/null || stat -c %Y "$out")
sleep 1
cmake -DSOURCE_DIR="$tmp/tree" -DCONFIG_TEXT=x -DVERSION=0.1.0 -DOUTPUT="$out" -P "$src/cmake/fingerprint.cmake"
check "an unchanged tree leaves the source untouched" test "$(stat -c %Y.%N "$out" 2>/dev/null || stat -c %Y "$out")" = "$before"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
