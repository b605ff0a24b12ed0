#!/usr/bin/env bash
# cmake --install the build tree into a temporary prefix, then configure,
# build and run a tiny consumer project against it with find_package(psd).
set -euo pipefail
build="$1"
src="$(cd "$(dirname "$0")" && pwd)/consumer"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log"
test -x "$tmp/prefix/bin/psd" || { echo "psd not installed"; exit 1; }
test -f "$tmp/prefix/include/psd/core/sample_set.hpp" || { echo "headers not installed"; exit 1; }
cmake -S "$src" -B "$tmp/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$tmp/prefix" >"$tmp/configure.log" ||
  { cat "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/consumer" >"$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }
"$tmp/consumer/consumer"
"$tmp/prefix/bin/psd" bound --n 24 --k 2 --epsilon 0.3 >/dev/null
echo "install test: passed"
