"""The examples in examples/python run and show what they claim, on small budgets."""
import json
import subprocess
import sys

from conftest import EXAMPLES


def run(script, *args):
    return subprocess.run([sys.executable, str(EXAMPLES / "python" / script), *map(str, args)],
                          capture_output=True, text=True, check=True, cwd=EXAMPLES / "python")


def test_evaluate_numpy_example_separates_the_two_imitators():
    out = run("evaluate_numpy.py").stdout
    lines = {line.split(":")[0].strip(): line for line in out.splitlines() if "Pareto" in line}
    plural = float(lines["plural"].split("avg")[1].split()[0])
    average = float(lines["average"].split("avg")[1].split()[0])
    assert plural > 0.2 and average == 0.0
    assert out.count("PSD certified") == 1  # the plural imitator only
    assert "matched subdominance with margin 0.3" in out


def test_training_example_keeps_both_modes_and_beats_behaviour_cloning(tmp_path):
    result_path = tmp_path / "result.json"
    run("train_psd_torch.py", "--iterations", 60, "--eval-rollouts", 200, "--json", result_path)
    r = json.loads(result_path.read_text())
    assert 0.2 <= r["psd"]["share_goal_a"] <= 0.8, r["psd"]    # both modes kept
    assert r["psd"]["pareto_avg"] > r["bc"]["pareto_avg"], r   # above behaviour cloning
    assert r["psd"]["pareto_min"] > 0, r["psd"]
    assert 0 <= r["best_iteration"] < 60


def test_pointbot_example_keeps_both_modes_and_dominates_more_than_the_demonstrations(tmp_path):
    result_path = tmp_path / "result.json"
    run("train_pointbot.py", "--eval-rollouts", 300, "--json", result_path)  # the paper's 2000 iterations: ~10 s
    r = json.loads(result_path.read_text())
    assert r["psd"]["avoid"] >= 0.15 and r["psd"]["cross"] >= 0.15, r["psd"]  # both modes kept
    assert r["psd"]["avg"] > r["demonstrations"]["avg"], r
    assert r["psd"]["min"] > 0, r["psd"]


def test_own_environment_example_trains_through_psd_train_and_beats_behaviour_cloning(tmp_path):
    result_path = tmp_path / "result.json"
    run("train_own_env.py", "--json", result_path)  # 300 iterations, 300 evaluation rollouts: ~7 s
    r = json.loads(result_path.read_text())
    assert 0.2 <= r["psd"]["share_goal_a"] <= 0.8, r["psd"]  # both goals kept
    assert r["psd"]["pareto_avg"] > r["bc"]["pareto_avg"], r
