#!/usr/bin/env bash
# Install every Debian package psd needs to build, test and benchmark.
# Idempotent: packages already present are skipped; apt-get update runs once,
# and only when something is missing. Uses sudo only when not root.
#   scripts/deps.sh   what building, testing and benchmarking need, the Python
#                     module and its tests included (numpy, pytest, PyTorch for
#                     the training example, POT to check psd.emd against ot.emd)
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev            # linear algebra (psd_core)
  coinor-libclp-dev        # LP / convex QP solver (cross-checks, eq. 9 QP)
  nlohmann-json3-dev       # JSON output
  libcli11-dev             # command-line parsing
  libfmt-dev               # formatting
  libgtest-dev libgmock-dev  # unit tests
  libbenchmark-dev         # micro benchmarks
  libplplot-dev plplot-driver-cairo  # figures (PNG and SVG through cairo)
  libmujoco-dev            # MuJoCo 2.2: the two-target Reacher
  python3 python3-dev pybind11-dev python3-numpy  # the psd Python module
  python3-pytest           # its tests
  python3-setuptools python3-wheel python3-venv python3-pip  # pip install --no-build-isolation . into a venv (pyproject.toml)
  python3-mypy             # stubgen for the module's .pyi stubs and mypy --strict on the examples
  python3-torch            # the PyTorch training example (examples/python)
  python3-pot python3-scipy  # POT: psd.emd checked and timed against ot.emd
  clang-14 libfuzzer-14-dev  # make fuzz: libFuzzer over the CSV reader and evaluate
  libopenmpi-dev openmpi-bin  # MPI: sweeps and data-parallel Algorithm 1 over ranks (docs/scaling.md)
)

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
