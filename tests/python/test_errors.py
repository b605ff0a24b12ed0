"""Input errors carry the CLI's one-line message; argument errors are ValueError."""
import numpy as np
import pytest

import psd

CLI_PREFIX = "psd: error: "


def write(path, text):
    path.write_text(text)
    return path


@pytest.mark.parametrize("content", ["time,risk\n1,2\n3\n", "time,risk\n1,abc\n", "time,risk\n"])
def test_input_error_matches_the_cli(tmp_path, cli, two_modes, content):
    bad = write(tmp_path / "bad.csv", content)
    with pytest.raises(psd.InputError) as info:
        psd.evaluate(imitator=two_modes / "imitator.csv", demos=bad)
    run = cli("evaluate", "--demos", bad, "--imitator", two_modes / "imitator.csv", check=False)
    assert run.returncode == 2
    assert run.stderr.strip() == CLI_PREFIX + str(info.value)
    assert info.value.file == str(bad) and info.value.line >= 1
    assert str(info.value).startswith(f"{bad}:{info.value.line}:")


def test_input_error_is_a_value_error(tmp_path):
    with pytest.raises(ValueError):
        psd.read_csv(tmp_path / "missing.csv")
    assert issubclass(psd.InputError, ValueError)


def test_missing_file_names_it(tmp_path):
    with pytest.raises(psd.InputError, match="missing.csv"):
        psd.read_csv(tmp_path / "missing.csv")


def test_weights_file_errors_are_input_errors(tmp_path, two_modes):
    bad = write(tmp_path / "w.csv", "time,risk\n1,-1\n")
    with pytest.raises(psd.InputError, match="w.csv:2"):
        psd.evaluate(imitator=two_modes / "imitator.csv", demos=two_modes / "demos.csv", weights=bad)


@pytest.mark.parametrize("args, call", [
    # the bad inputs of tests/cli/cli_test.sh that psd.evaluate and psd.match also take
    (["evaluate", "--demos", "{ex}/demos.csv", "--imitator", "{tmp}/other.csv"],
     lambda ex, tmp: psd.evaluate(imitator=f"{tmp}/other.csv", demos=f"{ex}/demos.csv")),
    (["evaluate", "--demos", "{tmp}/nope.csv", "--imitator", "{ex}/imitator.csv"],
     lambda ex, tmp: psd.evaluate(imitator=f"{ex}/imitator.csv", demos=f"{tmp}/nope.csv")),
    (["evaluate", "--demos", "{ex}/demos.csv", "--imitator", "{ex}/imitator.csv", "--alpha", "1,0"],
     lambda ex, tmp: psd.evaluate(imitator=f"{ex}/imitator.csv", demos=f"{ex}/demos.csv", alpha=[1.0, 0.0])),
    (["evaluate", "--demos", "{ex}/demos.csv", "--imitator", "{ex}/imitator.csv", "--alpha", "1"],
     lambda ex, tmp: psd.evaluate(imitator=f"{ex}/imitator.csv", demos=f"{ex}/demos.csv", alpha=[1.0])),
    (["evaluate", "--demos", "{ex}/demos.csv", "--imitator", "{ex}/imitator.csv", "--sense", "best"],
     lambda ex, tmp: psd.evaluate(imitator=f"{ex}/imitator.csv", demos=f"{ex}/demos.csv", sense="best")),
    (["evaluate", "--demos", "{ex}/demos.csv", "--imitator", "{ex}/imitator.csv", "--margin", "-1"],
     lambda ex, tmp: psd.evaluate(imitator=f"{ex}/imitator.csv", demos=f"{ex}/demos.csv", margin=-1.0)),
    (["evaluate", "--demos", "{ex}/demos.csv", "--imitator", "{ex}/imitator.csv", "--levels", "0.5,0.2"],
     lambda ex, tmp: psd.evaluate(imitator=f"{ex}/imitator.csv", demos=f"{ex}/demos.csv", levels=[0.5, 0.2])),
    (["evaluate", "--demos", "{ex}/demos.csv", "--imitator", "{ex}/imitator.csv", "--random-weights", "0"],
     lambda ex, tmp: psd.evaluate(imitator=f"{ex}/imitator.csv", demos=f"{ex}/demos.csv", n_weights=0)),
    (["match", "--demos", "{ex}/demos.csv", "--imitator", "{tmp}/other.csv", "--out", "{tmp}/m.csv"],
     lambda ex, tmp: psd.match(f"{tmp}/other.csv", f"{ex}/demos.csv")),
    (["match", "--demos", "{ex}/demos.csv", "--imitator", "{ex}/imitator.csv", "--solver", "magic", "--out", "{tmp}/m.csv"],
     lambda ex, tmp: psd.match(f"{ex}/imitator.csv", f"{ex}/demos.csv", solver="magic")),
    (["match", "--demos", "{ex}/demos.csv", "--imitator", "{ex}/imitator.csv", "--reg", "0.1", "--out", "{tmp}/m.csv"],
     lambda ex, tmp: psd.match(f"{ex}/imitator.csv", f"{ex}/demos.csv", reg=0.1)),
    (["match", "--demos", "{ex}/demos.csv", "--imitator", "{ex}/imitator.csv", "--solver", "sinkhorn", "--reg", "-1",
      "--out", "{tmp}/m.csv"],
     lambda ex, tmp: psd.match(f"{ex}/imitator.csv", f"{ex}/demos.csv", solver="sinkhorn", reg=-1.0)),
    (["match", "--demos", "{ex}/demos.csv", "--imitator", "{ex}/imitator.csv", "--margin", "-1", "--out", "{tmp}/m.csv"],
     lambda ex, tmp: psd.match(f"{ex}/imitator.csv", f"{ex}/demos.csv", margin=-1.0)),
    (["match", "--demos", "{ex}/demos.csv", "--imitator", "{ex}/imitator.csv", "--alpha", "1,-2", "--out", "{tmp}/m.csv"],
     lambda ex, tmp: psd.match(f"{ex}/imitator.csv", f"{ex}/demos.csv", alpha=[1.0, -2.0])),
    (["fit", "--candidates", "{ex}/imitator.csv", "--demos", "{ex}/demos.csv", "--reg", "0", "--out", "{tmp}/m.csv"],
     lambda ex, tmp: psd.fit(f"{ex}/imitator.csv", f"{ex}/demos.csv", reg=0.0)),
    (["bound", "--n", "100", "--k", "2"], lambda ex, tmp: psd.bound(100, 2)),
    (["bound", "--n", "100", "--k", "2", "--epsilon", "-0.1"], lambda ex, tmp: psd.bound(100, 2, epsilon=-0.1)),
    (["bound", "--n", "100", "--k", "2", "--confidence", "1"], lambda ex, tmp: psd.bound(100, 2, confidence=1.0)),
    (["certify", "--demos", "{ex}/demos.csv", "--imitator", "{ex}/imitator.csv"],
     lambda ex, tmp: psd.certify(imitator=f"{ex}/imitator.csv", demos=f"{ex}/demos.csv")),
    (["certify", "--demos", "{ex}/demos.csv", "--imitator", "{ex}/imitator.csv", "--epsilon", "0"],
     lambda ex, tmp: psd.certify(imitator=f"{ex}/imitator.csv", demos=f"{ex}/demos.csv", epsilon=0.0)),
    (["certify", "--demos", "{ex}/demos.csv", "--imitator", "{ex}/imitator.csv", "--confidence", "1"],
     lambda ex, tmp: psd.certify(imitator=f"{ex}/imitator.csv", demos=f"{ex}/demos.csv", confidence=1.0)),
    (["certify", "--demos", "{ex}/demos.csv", "--imitator", "{ex}/imitator.csv", "--confidence", "0.999999"],
     lambda ex, tmp: psd.certify(imitator=f"{ex}/imitator.csv", demos=f"{ex}/demos.csv", confidence=0.999999)),
])
def test_the_cli_and_python_give_the_same_message(tmp_path, cli, two_modes, args, call):
    write(tmp_path / "other.csv", "time,speed\n1,2\n")
    run = cli(*[a.format(ex=two_modes, tmp=tmp_path) for a in args], check=False)
    with pytest.raises(ValueError) as info:
        call(two_modes, tmp_path)
    assert run.returncode == 2, run.stderr
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1, run.stderr
    # the CLI prefixes "psd: error: " and, for a value CLI11 checks, names the flag
    # ("--solver: ") and points to --help
    message = lines[0].removeprefix(CLI_PREFIX).removesuffix(" (see --help)")
    if message.startswith("--"):
        message = message.split(": ", 1)[1]
    assert message == str(info.value)
    assert not (tmp_path / "m.csv").exists()


@pytest.mark.parametrize("call, message", [
    (lambda d, i: psd.evaluate(imitator=i, demos=d, sense="better"), "sense"),
    (lambda d, i: psd.evaluate(imitator=i, demos=d, alpha=[1.0]), "alpha"),
    (lambda d, i: psd.evaluate(imitator=i, demos=d, alpha=[1.0, -1.0]), "alpha"),
    (lambda d, i: psd.evaluate(imitator=i, demos=d, margin=-1.0), "beta|margin"),
    (lambda d, i: psd.evaluate(imitator=i, demos=d, levels=[0.5, 0.2]), "levels"),
    (lambda d, i: psd.evaluate(imitator=i, demos=d, n_weights=0), "random_weights"),
    (lambda d, i: psd.evaluate(imitator=i, demos=d, weights=[[1.0, -2.0]]), ">= 0|theta"),
    (lambda d, i: psd.evaluate(imitator=np.ones((2, 3)), demos=d), "imitator has 3 features but demos has 2"),
    (lambda d, i: psd.evaluate(imitator=psd.SampleSet([[1.0, 2.0]], names=["time", "speed"]), demos=d),
     r"imitator: feature columns \[time,speed\] differ from demos's \[time,risk\]"),
    (lambda d, i: psd.match(i, d, solver="simplex"), "solver"),
    (lambda d, i: psd.match(i, d, reg=0.1), "reg"),
    (lambda d, i: psd.bound(10, 2), "exactly one"),
    (lambda d, i: psd.bound(10, 2, epsilon=-0.1), "epsilon"),
    (lambda d, i: psd.bound(10, 2, confidence=1.5), "confidence"),
    (lambda d, i: psd.signal(np.ones((3, 2)), np.ones((2, 3))), "columns"),
    (lambda d, i: psd.signal(np.ones((3, 2)), np.ones((2, 2)), signal="best"), "signal"),
    (lambda d, i: psd.emd([0.5, 0.5], [1.0], np.ones((2, 2))), "marginals"),
    (lambda d, i: psd.emd([0.5, 0.5], [0.2, 0.2], np.ones((2, 2))), "same sum"),
    (lambda d, i: psd.emd([0.5, 0.5], [0.5, 0.5], [[1.0, np.inf], [0.0, 1.0]]), "NaN or inf"),
])
def test_invalid_arguments_raise_value_error(two_modes, call, message):
    demos, imitator = psd.read_csv(two_modes / "demos.csv"), psd.read_csv(two_modes / "imitator.csv")
    with pytest.raises(ValueError, match=message) as info:
        call(demos, imitator)
    assert not isinstance(info.value, psd.InputError)


def test_renamed_keywords_warn_and_give_the_same_numbers(two_modes):
    """One vocabulary (docs/glossary.md): reg and jobs; lam and threads still work, with a DeprecationWarning."""
    d, i = two_modes / "demos.csv", two_modes / "imitator.csv"
    with pytest.warns(DeprecationWarning, match="lam is deprecated; use reg"):
        old = psd.fit(i, d, lam=0.01)
    np.testing.assert_array_equal(old, psd.fit(i, d, reg=0.01))
    # reg reaches the solver: the objective carries reg ||P||^2
    assert psd.fit(i, d, reg=10.0, full_output=True)["objective"] > psd.fit(i, d, reg=0.01, full_output=True)["objective"] + 1
    with pytest.warns(DeprecationWarning, match="threads is deprecated; use jobs"):
        assert psd.evaluate(imitator=i, demos=d, threads=1) == psd.evaluate(imitator=i, demos=d, jobs=1)
    with pytest.raises(ValueError, match="give reg only"):
        psd.signal([[1.0, 2.0]], [[1.0, 1.0]], reg=0.1, lam=0.1)


@pytest.mark.parametrize("call, error, message", [
    (lambda: psd.SampleSet(np.ones((2, 2)), names="ab"), TypeError, "^names: expected None or a sequence of strings, got str"),
    (lambda: psd.SampleSet(np.ones((2, 2)), labels=[1, 2]), TypeError, "^labels: expected None or a sequence of strings"),
    (lambda: psd.TrainConfig(iterations="10"), TypeError, "^TrainConfig.iterations: expected an integer, got str"),
    (lambda: psd.TrainConfig(iterations=True), TypeError, "^TrainConfig.iterations: expected an integer, got bool"),
    (lambda: psd.TrainConfig(learning_rate=None), TypeError, "^TrainConfig.learning_rate: expected a number"),
    (lambda: psd.TrainConfig(hidden=(64, 1.5)), TypeError, "^TrainConfig.hidden: expected a sequence of integers"),
    (lambda: psd.TrainConfig(env_options=[("layout", 60)]), TypeError, "^TrainConfig.env_options: expected a dict"),
    (lambda: psd.TrainConfig(env_options={60: "layout"}), TypeError, "^TrainConfig.env_options: expected a dict"),
    (lambda: psd.TrainConfig(signal="best"), ValueError, "^signal: expected one of"),
    (lambda: psd.TrainConfig(rollouts=0), ValueError, "rollouts"),
    (lambda: psd.envs.register("mine/X-v0", 1.5), TypeError, "^register: entry_point must be a callable"),
    (lambda: psd.envs.register("mine/X-v0", "module:Env", max_episode_steps=0), ValueError, "max_episode_steps"),
    (lambda: psd.envs.read_steps_csv("demos.csv", "pointbot"), TypeError, "^read_steps_csv: env must be"),
    (lambda: psd.envs.write_steps_csv("out", [], object()), TypeError, "^write_steps_csv: env must be"),
    (lambda: psd.to_torch(np.ones(3)), TypeError, "^to_torch: policy must be a psd.GaussianMlpPolicy, got ndarray"),
    (lambda: psd.from_torch([1, 2]), TypeError, "^from_torch: module must be a torch.nn.Module, got list"),
    (lambda: psd.stats.holm([[0.1, 0.2]]), ValueError, "^holm: p_values must be one-dimensional"),
    (lambda: psd.TrainResult([]), TypeError, "^TrainResult is made by psd.train"),
])
def test_wrong_types_and_values_name_the_argument(call, error, message):
    with pytest.raises(error, match=message):
        call()
