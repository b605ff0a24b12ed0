#!/usr/bin/env bash
# Install the Debian packages psd needs. Idempotent: packages already present
# are skipped; apt-get update runs once, and only when something is missing.
# Uses sudo only when not root.
#   scripts/deps.sh run   what `make run` needs: the compiler and the libraries
#                         of the psd binary (no tests, benchmarks, Python or MPI)
#   scripts/deps.sh       everything: building, testing and benchmarking, the
#                         Python module and its tests (numpy, pytest, PyTorch for
#                         the training example, POT to check psd.emd against
#                         ot.emd), MPI, and clang with libFuzzer for the fuzzers
set -euo pipefail

run_packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev            # linear algebra (psd_core)
  coinor-libclp-dev        # LP / convex QP solver (cross-checks, eq. 9 QP)
  nlohmann-json3-dev       # JSON output
  libcli11-dev             # command-line parsing
  libfmt-dev               # formatting
  libplplot-dev plplot-driver-cairo  # figures (PNG and SVG through cairo)
  libmujoco-dev            # MuJoCo 2.2: the two-target Reacher
)
test_packages=(
  libgtest-dev libgmock-dev  # unit tests
  libbenchmark-dev         # micro benchmarks
  python3 python3-dev pybind11-dev python3-numpy  # the psd Python module
  python3-pytest           # its tests
  python3-setuptools python3-wheel python3-venv python3-pip  # pip install --no-build-isolation . into a venv (pyproject.toml)
  python3-mypy             # stubgen for the module's .pyi stubs and mypy --strict on the examples
  python3-torch            # the PyTorch training example (examples/python)
  python3-pot python3-scipy  # POT: psd.emd checked and timed against ot.emd
  clang-14 libfuzzer-14-dev  # make fuzz: libFuzzer over the CSV reader and evaluate
  libopenmpi-dev openmpi-bin  # MPI: sweeps and data-parallel Algorithm 1 over ranks (docs/scaling.md)
)

case "${1:-all}" in
  run) packages=("${run_packages[@]}") ;;
  all) packages=("${run_packages[@]}" "${test_packages[@]}") ;;
  *) echo "usage: scripts/deps.sh [run|all]" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
echo "deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
