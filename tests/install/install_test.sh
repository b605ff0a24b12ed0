#!/usr/bin/env bash
# cmake --install the build tree into a temporary prefix, then configure,
# build and run a tiny consumer project against it with find_package(psd).
# The consumer links psd::dominance alone, and its link line must name none
# of MPI, MuJoCo, PLplot and Clp.
# With a Python interpreter and the package's install folder (relative to the
# prefix) as arguments 2 and 3, also imports the installed psd module.
set -euo pipefail
build="$1"
python="${2:-}"
python_dir="${3:-}"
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
# the consumer links psd::dominance alone: its link line names no MPI, MuJoCo, PLplot or Clp library
link="$(ninja -C "$tmp/consumer" -t commands consumer | tail -n 1)"
for dep in mpi mujoco plplot Clp; do
  if grep -qi -- "$dep" <<<"$link"; then echo "psd::dominance pulls $dep: $link"; exit 1; fi
done
grep -q "libpsd_dominance.a" <<<"$link" || { echo "the consumer does not link psd::dominance: $link"; exit 1; }
"$tmp/prefix/bin/psd" bound --n 24 --k 2 --epsilon 0.3 >/dev/null
if [ -n "$python" ]; then
  test -f "$tmp/prefix/$python_dir/psd/__init__.py" || { echo "Python package not installed in $python_dir"; exit 1; }
  # from outside the source and build trees, so only the installed package can be found
  (cd "$tmp" && PYTHONPATH="$tmp/prefix/$python_dir" "$python" -c "
import psd, sys
assert psd.__file__.startswith('$tmp/prefix/'), psd.__file__
assert psd.match([[2.0, 4.0], [4.0, 2.0]], [[1.0, 3.0], [3.0, 1.0]]).value == 2.0
print('installed psd module:', psd.__file__)
") >/dev/null
fi
echo "install test: passed"
