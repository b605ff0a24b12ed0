"""Random shapes and values for every public function and class of psd.

Run as a script (tests/python/test_fuzz.py starts it in a child process, so
that a crash is seen as one): `fuzz_public.py SEED TRIALS` calls each public
callable TRIALS times with 0 to 4 arguments drawn from a pool of mistakes
(wrong types, empty and ragged arrays, NaN, infinities, negative values,
missing files, 3-D arrays, objects of other psd types) and prints one line
per call: `name(argument types) -> ok` or `-> ExceptionType: message`.
"""
import math
import sys
import warnings

import numpy as np

import psd
import psd.envs
import psd.stats

# plain records with no behaviour of their own: any values are theirs to hold
RECORDS = {"psd.stats.TestResult", "psd.stats.Interval", "psd.stats.Statistic", "psd.envs.EnvSpec",
           "psd.PolicyEvaluation"}


def pool(rng):
    values = [None, 0, -1, 1, 2, 1.5, -0.5, math.nan, math.inf, 2**70, True, "x", "", "/nonexistent/file.csv", "cost",
              "exact", [], [[]], [1, 2], [[1, "a"]], [[1.0, 2.0], [3.0]], {"a": 1}, object(), (64, 64), (0,), (-1, 3),
              b"bytes", 1 + 2j]
    for shape in [(), (0,), (1,), (3,), (0, 3), (2, 0), (1, 1), (3, 3), (4, 2), (2, 3, 4), (5, 3)]:
        values += [rng.random(shape), np.full(shape, np.nan), -rng.random(shape)]
    values += [np.full((3, 3), np.inf), rng.random((3, 3)).astype(np.float32), np.ones((3, 3), dtype=complex),
               np.array(["a", "b"]), np.arange(6).reshape(2, 3), rng.random((6, 4))[:, ::2],
               psd.SampleSet(rng.random((4, 3))), psd.envs.make("psd/PointBot-v0")]
    return values


def public_callables():
    found = {}
    for module in (psd, psd.envs, psd.stats):
        for name in getattr(module, "__all__", None) or [n for n in dir(module) if not n.startswith("_")]:
            obj = getattr(module, name)
            home = getattr(obj, "__module__", "") or ""
            exception = isinstance(obj, type) and issubclass(obj, BaseException)
            if callable(obj) and not exception and home.split(".")[0] == "psd":
                found.setdefault(f"{module.__name__}.{name}", obj)
    return sorted((k, v) for k, v in found.items() if k not in RECORDS)


def describe(a):
    text = type(a).__name__
    if isinstance(a, np.ndarray):
        text += str(a.shape) + ("nan" if a.dtype.kind == "f" and np.isnan(a).any() else "")
    return text


def main(seed, trials):
    rng = np.random.default_rng(seed)
    values = pool(rng)
    for name, function in public_callables():
        for _ in range(trials):
            args = [values[int(rng.integers(len(values)))] for _ in range(int(rng.integers(0, 5)))]
            print(f"{name}({', '.join(describe(a) for a in args)})", end=" -> ", flush=True)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                try:
                    function(*args)
                    print("ok", flush=True)
                except Exception as error:  # noqa: BLE001 (the test judges the type)
                    print(f"{type(error).__name__}: {str(error).splitlines()[0][:200] if str(error) else ''}", flush=True)


if __name__ == "__main__":
    main(int(sys.argv[1]), int(sys.argv[2]))
