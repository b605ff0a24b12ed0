"""Every public function and class of psd, fed random shapes and values: an
exception of the public kinds (ValueError, TypeError, OSError and psd's own),
never a crash, a hang or an internal error (pybind's casts, IndexError,
AttributeError, RuntimeError)."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

import psd

sys.path.insert(0, str(Path(__file__).parent))
import fuzz_public  # noqa: E402

sys.path.pop(0)

ALLOWED = {"ValueError", "TypeError", "OSError", "FileNotFoundError", "IsADirectoryError", "PermissionError",
           "InputError", "OutputError", "EmdInputError"}


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_random_arguments_raise_public_errors_and_never_crash(seed, tmp_path):
    script = Path(__file__).with_name("fuzz_public.py")
    run = subprocess.run([sys.executable, str(script), str(seed), "40"], capture_output=True, text=True, timeout=600,
                         cwd=tmp_path, env=dict(os.environ))
    lines = run.stdout.splitlines()
    assert run.returncode == 0, f"exit {run.returncode} after: {lines[-1] if lines else '(nothing)'}\n{run.stderr[-2000:]}"
    calls = [line.partition(" -> ") for line in lines]
    assert len(calls) == 40 * len(fuzz_public.public_callables())  # every public callable was reached
    unfinished = [c for c, arrow, outcome in calls if not arrow or not outcome]
    assert not unfinished, unfinished[:5]
    internal = [f"{c} -> {o}" for c, _, o in calls if o != "ok" and o.split(":")[0] not in ALLOWED]
    assert not internal, "\n".join(internal[:20])


def test_the_fuzzer_reaches_every_public_function():
    names = {name for name, _ in fuzz_public.public_callables()}
    for expected in ("psd.emd", "psd.train", "psd.behavior_cloning", "psd.evaluate_policy", "psd.SampleSet",
                     "psd.GaussianMlpPolicy", "psd.envs.make_vec", "psd.stats.paired_ci", "psd.from_torch"):
        assert expected in names
    assert len(names) >= 45
    # psd's own __all__, less the exception classes, is all there
    exceptions = {n for n in psd.__all__ if isinstance(getattr(psd, n), type) and issubclass(getattr(psd, n), BaseException)}
    public = {f"psd.{n}" for n in psd.__all__ if callable(getattr(psd, n)) and n not in exceptions}
    assert public - fuzz_public.RECORDS <= names
