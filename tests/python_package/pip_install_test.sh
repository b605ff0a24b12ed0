#!/usr/bin/env bash
# The psd package installs with pip, offline, into a fresh virtual environment
# that sees Debian's numpy, scipy and torch (--system-site-packages), and
# works from there: imported from outside the source tree, it trains PSD on
# Point Bot, converts the policy to PyTorch and evaluates it. The extension
# comes from the configured build tree (PSD_CMAKE_BUILD_DIR), so pip only
# packages it; without that variable setup.py configures and builds its own.
#   pip_install_test.sh SOURCE_DIR BUILD_DIR PYTHON
set -euo pipefail
source_dir=$1 build_dir=$2 python=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$python" -m venv --system-site-packages "$work/venv"
# installing from a clone leaves the clone as it was: a copy of the tracked
# files (the clone a user has) is installed from, and nothing may appear in it
clone=$work/clone
mkdir -p "$clone"
(cd "$source_dir" && git ls-files -z | xargs -0 cp --parents -t "$clone")
listing() { (cd "$clone" && find . -printf '%p %s %T@\n' | sort); }
before=$(listing)
PSD_CMAKE_BUILD_DIR=$build_dir "$work/venv/bin/pip" install --no-build-isolation --no-index --no-deps -q "$clone"
after=$(listing)
if [[ "$before" != "$after" ]]; then
  echo "pip install changed the clone:"; diff <(echo "$before") <(echo "$after") | head -20; exit 1
fi
installed=$("$work/venv/bin/pip" show -f psd)
grep -q "psd/_psd" <<<"$installed" || { echo "pip did not install the extension: $installed"; exit 1; }
cd "$work"
PSD_DATA=$source_dir/data/pointbot "$work/venv/bin/python" - <<'PY'
import os, pathlib, sys
import psd
where = pathlib.Path(psd.__file__).resolve()
assert "venv" in where.parts, f"psd was imported from {where}, not from the virtual environment"
assert (where.parent / "py.typed").exists() and (where.parent / "_psd.pyi").exists(), "type information missing"
data = pathlib.Path(os.environ["PSD_DATA"])
env = psd.envs.PointBot()
result = psd.train(env, data / "demos.csv", iterations=20, bc_iterations=200, seed=0)
module = result.policy.to_torch()
rollouts = env.rollout(result.policy, 50, seed=1)
withheld = psd.read_steps_csv(data / "demos_withheld.csv", env)
report = psd.evaluate(psd.SampleSet.from_trajectories(withheld, "pointbot"),
                      psd.SampleSet.from_trajectories(rollouts, "pointbot"), n_weights=50)
assert 0 <= report["pareto"]["avg"] <= 1 and len(result.log) == 20
print(f"pip-installed psd from {where.parent}: trained 20 iterations, Pareto avg {report['pareto']['avg']:.3f}")
PY
