"""Ctrl-C stops psd's long calls: SIGINT to a child process running one raises
KeyboardInterrupt there, and a checkpointed run resumes afterwards."""
import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("PSD_SOURCE_DIR", Path(__file__).resolve().parents[2]))
DEMOS = SOURCE / "data" / "pointbot" / "demos.csv"

CHILD = textwrap.dedent("""
    import sys
    import numpy as np
    import psd
    what, checkpoint = sys.argv[1], sys.argv[2]
    rng = np.random.default_rng(0)
    imitator, demos = rng.random((20000, 3)), rng.random((20000, 3))  # an exact matching of many seconds
    print("started", flush=True)
    try:
        if what == "behavior-cloning":
            psd.train(psd.envs.PointBot(), sys.argv[3], iterations=1, bc_iterations=10**8)
        elif what == "train":
            psd.train(psd.envs.PointBot(), sys.argv[3], iterations=10**7, bc_iterations=20, rollouts=4,
                      checkpoint=checkpoint, checkpoint_every=5)
        elif what == "match":
            psd.match(imitator, demos)
        elif what == "emd-batch":
            # 48 problems of 1000 x 1000, about 5 s on one worker; the interrupt is seen inside a solve
            psd.emd([], [], rng.random((48, 1000, 1000)), numThreads=1)
        elif what == "dominance-rate":
            # two workers: the calling thread is one of them, and its tasks see the check
            psd.dominance_rate(imitator, demos, rng.dirichlet(np.ones(3), size=2000), jobs=2)
    except KeyboardInterrupt:
        print("interrupted", flush=True)
        sys.exit(0)
    print("finished", flush=True)
    sys.exit(1)
""")


def interrupt(tmp_path: Path, what: str) -> str:
    script = tmp_path / "child.py"
    script.write_text(CHILD)
    child = subprocess.Popen([sys.executable, str(script), what, str(tmp_path / "ck.json"), str(DEMOS)],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=os.environ.copy())
    assert child.stdout is not None
    assert child.stdout.readline().strip() == "started"
    # the call is under way once psd is imported and the line is printed; give it time to enter its loop
    try:
        child.wait(timeout=2)
        pytest.fail("the long call ended by itself: " + child.stderr.read())
    except subprocess.TimeoutExpired:
        pass
    child.send_signal(signal.SIGINT)
    try:
        out, err = child.communicate(timeout=120)  # a hang fails here, not a slow machine
    except subprocess.TimeoutExpired:
        child.kill()
        pytest.fail(f"{what}: SIGINT did not stop the call")
    assert child.returncode == 0, err
    return out


@pytest.mark.parametrize("what", ["behavior-cloning", "train", "match", "emd-batch", "dominance-rate"])
def test_ctrl_c_raises_keyboard_interrupt(tmp_path, what):
    assert "interrupted" in interrupt(tmp_path, what)


def test_an_interrupted_run_resumes_from_its_checkpoint(tmp_path):
    import psd
    interrupt(tmp_path, "train")
    checkpoint = tmp_path / "ck.json"
    assert checkpoint.exists()
    import json
    done = json.loads(checkpoint.read_text())["iteration"]
    result = psd.train(psd.envs.PointBot(), DEMOS, iterations=done + 2, bc_iterations=20, rollouts=4,
                       checkpoint=checkpoint, checkpoint_every=5, resume=True)
    # the checkpoint's iterations, then the two after them
    assert len(result.log) == done + 2
    assert result.log[-1]["iteration"] == done + 1
