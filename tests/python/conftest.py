"""Shared fixtures: the built CLI (PSD_CLI) and the source tree (PSD_SOURCE_DIR), set by ctest."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("PSD_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXAMPLES = SOURCE / "examples"


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("PSD_CLI")
    if not path:
        pytest.fail("PSD_CLI is not set: run the Python tests through ctest (or set it to build/bin/psd)")

    def run(*args, check=True):
        return subprocess.run([path, *map(str, args)], capture_output=True, text=True, check=check)

    run.json = lambda *args: json.loads(run(*args).stdout)
    return run


@pytest.fixture(scope="session")
def two_modes():
    return EXAMPLES / "two_modes"
