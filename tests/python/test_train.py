"""Training from Python: psd.envs, psd.GaussianMlpPolicy, psd.train, the demonstration files."""
import csv
import json

import numpy as np
import pytest

import psd
from conftest import SOURCE

POINTBOT_DEMOS = SOURCE / "data" / "pointbot" / "demos.csv"


def read_log(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def test_stepping_the_env_replays_a_cpp_rollout_exactly():
    env = psd.envs.PointBot()
    policy = psd.GaussianMlpPolicy(4, 2, seed=1)
    for t in env.rollout(policy, 3, seed=5):  # sampled actions: the replay takes them as given
        obs, info = env.reset(seed=t.seed)
        assert info["seed"] == t.seed
        done = False
        for k in range(t.steps):
            np.testing.assert_array_equal(obs, t.observations[k])
            obs, reward, terminated, truncated, info = env.step(t.actions[k])
            assert reward == -info["features"].sum()
            done = terminated or truncated
        assert done and terminated == t.terminated
        np.testing.assert_array_equal(info["episode_features"], t.features)
        np.testing.assert_array_equal(env.features(t), t.features)


def test_the_env_has_gymnasiums_interface_and_refuses_misuse():
    env = psd.envs.PointBot(horizon=7)
    assert env.observation_space.shape == (4,) and env.action_space.shape == (2,)
    assert env.action_space.contains(env.action_space.sample())
    with pytest.raises(ValueError, match="call reset"):
        env.step([0.0, 0.0])
    env.reset(seed=1)
    with pytest.raises(ValueError, match="action: expected 2 values, got 3"):
        env.step([0.0, 0.0, 0.0])
    steps = 0
    while True:
        _, _, terminated, truncated, _ = env.step([0.0, 0.0])
        steps += 1
        if terminated or truncated:
            break
    assert steps == 7 and truncated
    with pytest.raises(ValueError, match="the episode has ended"):
        env.step([0.0, 0.0])
    with pytest.raises(ValueError, match="unknown option colour"):
        psd.envs.PointBot(colour="red")
    # unseeded resets continue the stream of the last seeded one
    a = [env.reset()[1]["seed"] for _ in range(2)]
    env.reset(seed=4)
    b = [env.reset()[1]["seed"] for _ in range(2)]
    env.reset(seed=4)
    assert [env.reset()[1]["seed"] for _ in range(2)] == b and a != b


def test_psd_rollout_on_the_cli_gives_the_same_episodes(tmp_path, cli):
    policy = psd.GaussianMlpPolicy(4, 2, seed=2)
    policy.save(tmp_path / "policy.json")
    cli("rollout", "--policy", tmp_path / "policy.json", "-n", 4, "--seed", 9, "--out", tmp_path / "f.csv")
    features = np.loadtxt(tmp_path / "f.csv", delimiter=",", skiprows=1, usecols=(0, 1, 2))
    trajectories = psd.envs.PointBot().rollout(psd.GaussianMlpPolicy.load(tmp_path / "policy.json"), 4, seed=9)
    np.testing.assert_array_equal(np.array([t.features for t in trajectories]), features)


def test_train_gives_the_policy_and_log_of_psd_train(tmp_path, cli):
    args = dict(iterations=6, bc_iterations=60, rollouts=12, seed=3, learning_rate=1e-3)
    cli("train", "--demos", POINTBOT_DEMOS, "--iterations", 6, "--bc-iterations", 60, "--rollouts", 12, "--seed", 3,
        "--learning-rate", 1e-3, "--out", tmp_path / "cli.json", "--log", tmp_path / "cli.csv")
    r = psd.train(psd.envs.PointBot(), POINTBOT_DEMOS, **args)
    assert r.policy.to_json() == (tmp_path / "cli.json").read_text()
    rows = read_log(tmp_path / "cli.csv")
    assert len(r.log) == len(rows) == 6
    for mine, theirs in zip(r.log, rows):
        assert list(mine) == list(theirs)  # the same columns in the same order
        assert mine["iteration"] == int(theirs["iteration"])
        for key in ("train/objective", "train/matched", "train/best_objective"):
            assert f"{mine[key]:.8g}" == theirs[key], key
    assert r.best_iteration == min(range(6), key=lambda i: r.log[i]["train/selection_objective"])
    # a policy trained in Python is a file the CLI reads
    r.policy.save(tmp_path / "py.json")
    out = cli("rollout", "--policy", tmp_path / "py.json", "-n", 2, "--out", tmp_path / "f.csv")
    assert out.returncode == 0
    # and demonstrations given as trajectories train the same policy as their files
    demos = psd.envs.PointBot().read_steps_csv(POINTBOT_DEMOS)
    assert psd.train(psd.envs.PointBot(), demos, **args).policy.to_json() == r.policy.to_json()


def test_a_callback_sees_each_row_and_can_stop_the_run(tmp_path):
    seen = []

    def callback(iteration, row):
        seen.append((iteration, row["train/objective"]))
        return iteration < 1  # stop after the second iteration

    ckpt = tmp_path / "ckpt.json"
    env = psd.envs.PointBot()
    r = psd.train(env, POINTBOT_DEMOS, iterations=5, bc_iterations=40, rollouts=8, seed=1, checkpoint=ckpt,
                  callback=callback)
    assert [i for i, _ in seen] == [0, 1] and len(r.log) == 2
    assert [row["train/objective"] for row in r.log] == [o for _, o in seen]
    # resumed from where it stopped, it ends where an unstopped run ends
    rest = psd.train(env, POINTBOT_DEMOS, iterations=5, bc_iterations=40, rollouts=8, seed=1, checkpoint=ckpt, resume=True)
    whole = psd.train(env, POINTBOT_DEMOS, iterations=5, bc_iterations=40, rollouts=8, seed=1)
    assert rest.final_policy.to_json() == whole.final_policy.to_json() and len(rest.log) == 5

    def broken(iteration, row):
        raise RuntimeError("from the callback")

    with pytest.raises(RuntimeError, match="from the callback"):
        psd.train(env, POINTBOT_DEMOS, iterations=3, bc_iterations=20, rollouts=4, callback=broken)


def test_train_refuses_bad_options_before_training():
    env = psd.envs.PointBot()
    with pytest.raises(ValueError, match="rollouts >= 1"):
        psd.train(env, POINTBOT_DEMOS, rollouts=0)
    with pytest.raises(ValueError, match="bc_iterations must be >= 1"):
        psd.train(env, POINTBOT_DEMOS, bc_iterations=0)
    with pytest.raises(ValueError, match="alpha: expected 'fixed' or 'learned'"):
        psd.train(env, POINTBOT_DEMOS, alpha="sometimes")
    with pytest.raises(ValueError, match="signal"):
        psd.train(env, POINTBOT_DEMOS, signal="louder", iterations=1)
    with pytest.raises(ValueError, match="resume=True needs checkpoint"):
        psd.train(env, POINTBOT_DEMOS, resume=True)
    with pytest.raises(psd.InputError, match="missing.csv"):
        psd.train(env, POINTBOT_DEMOS.parent / "missing.csv", iterations=1)
    with pytest.raises(ValueError, match="reset, step, observation_space and action_space"):
        psd.train(object(), POINTBOT_DEMOS)
    with pytest.raises(ValueError, match="features=callable"):
        psd.train(HiddenPointBot(), [])


def test_policy_files_torch_modules_and_log_probs_agree():
    torch = pytest.importorskip("torch")
    policy = psd.GaussianMlpPolicy(4, 2, hidden=[16, 8], seed=4, initial_std=0.3)
    obs = np.random.default_rng(0).normal(size=(9, 4)).astype(np.float32)
    module = policy.to_torch()
    mean, log_std = module(torch.from_numpy(obs))
    np.testing.assert_allclose(mean.detach().numpy(), policy.mean(obs), rtol=1e-5, atol=1e-6)
    np.testing.assert_array_equal(log_std.detach().numpy(), policy.log_std)
    np.testing.assert_array_equal(policy.mean(obs[0]), policy.mean(obs[:1])[0])
    # back from torch: the same file
    assert psd.GaussianMlpPolicy.from_torch(module).to_json() == policy.to_json()
    assert psd.from_torch(module, log_std=torch.zeros(2)).log_std.tolist() == [0.0, 0.0]
    # log-likelihoods as torch.distributions computes them
    actions = policy.act(obs, seed=3)
    expected = torch.distributions.Normal(mean, log_std.exp()).log_prob(torch.from_numpy(actions)).sum(-1)
    np.testing.assert_allclose(policy.log_prob(obs, actions), expected.detach().numpy(), rtol=1e-5, atol=1e-5)
    # seeded actions repeat, the policy's own stream moves on, deterministic is the mean
    np.testing.assert_array_equal(policy.act(obs, seed=3), actions)
    assert not np.array_equal(policy.act(obs), policy.act(obs))
    np.testing.assert_array_equal(policy.act(obs, deterministic=True), policy.mean(obs))
    with pytest.raises(ValueError, match="observations: expected 4 columns, got 3"):
        policy.mean(np.zeros((2, 3)))


def test_policy_files_round_trip_and_bad_files_name_themselves(tmp_path):
    policy = psd.GaussianMlpPolicy(4, 2, seed=6)
    policy.save(tmp_path / "p.json")
    assert psd.GaussianMlpPolicy.load(tmp_path / "p.json").to_json() == policy.to_json()
    spec = json.loads(policy.to_json())
    spec["log_std"] = [0.0]
    (tmp_path / "bad.json").write_text(json.dumps(spec))
    with pytest.raises(psd.InputError, match="bad.json"):
        psd.GaussianMlpPolicy.load(tmp_path / "bad.json")


def test_steps_csv_round_trip(tmp_path):
    env = psd.envs.PointBot()
    demos = env.read_steps_csv(POINTBOT_DEMOS)
    assert len(demos) > 0 and all(t.label for t in demos)
    psd.write_steps_csv(tmp_path / "copy.csv", demos, env)
    assert (tmp_path / "copy_steps.csv").read_text() == (POINTBOT_DEMOS.parent / "demos_steps.csv").read_text()
    again = psd.read_steps_csv(tmp_path / "copy.csv", env)
    for a, b in zip(demos, again):
        np.testing.assert_array_equal(a.actions, b.actions)
        np.testing.assert_array_equal(a.features, b.features)
        assert a.label == b.label


def test_the_reacher_steps_as_its_cpp_rollouts():
    try:
        env = psd.envs.Reacher()
    except ValueError as e:
        pytest.skip(str(e))  # a psd built without MuJoCo
    assert env.observation_space.shape == (10,) and env.feature_names == ["red_distance", "yellow_distance"]
    t = env.rollout(psd.GaussianMlpPolicy(10, 2, seed=3), 1, seed=2)[0]
    obs, _ = env.reset(seed=t.seed)
    for k in range(t.steps):
        np.testing.assert_array_equal(obs, t.observations[k])
        obs, _, terminated, truncated, info = env.step(t.actions[k])
    assert truncated and t.steps == 50
    np.testing.assert_array_equal(info["episode_features"], t.features)


class ImitationTrajectory:  # imitation's Trajectory: one more observation than actions
    def __init__(self, obs, acts):
        self.obs, self.acts = obs, acts


def test_sample_sets_from_trajectories_of_every_shape():
    rng = np.random.default_rng(1)
    imitation = [ImitationTrajectory(rng.random((4, 2)), rng.random((3, 1))) for _ in range(3)]
    minari = [{"observations": t.obs, "actions": t.acts} for t in imitation]
    total = lambda t: [np.sum(t.obs if hasattr(t, "obs") else t["observations"]), 1.0]  # noqa: E731
    a = psd.SampleSet.from_trajectories(imitation, total, labels=["x", "y", "x"], names=["sum", "one"])
    b = psd.from_trajectories(minari, total, weights=[1, 1, 2])
    np.testing.assert_array_equal(a.features, b.features)
    assert a.names == ["sum", "one"] and a.labels == ["x", "y", "x"] and b.names == ["f0", "f1"]
    np.testing.assert_allclose(b.weights, [0.25, 0.25, 0.5])
    # psd's own trajectories carry the built-in features
    env = psd.envs.PointBot()
    rollouts = env.rollout(psd.GaussianMlpPolicy(4, 2), 2, seed=0)
    s = psd.SampleSet.from_trajectories(rollouts, "pointbot")
    assert s.names == env.feature_names
    np.testing.assert_array_equal(s.features, np.array([t.features for t in rollouts]))
    with pytest.raises(ValueError, match="needs .obs/.acts"):
        psd.from_trajectories([object()], total)
    with pytest.raises(ValueError, match="carry them|psd.Trajectory"):
        psd.from_trajectories(imitation, "pointbot")
    with pytest.raises(ValueError, match="not a registered environment"):
        psd.from_trajectories(imitation, "lava")


def test_psd_train_jsonl_log_rows_are_psd_trains_rows(tmp_path, cli):
    cli("train", "--demos", POINTBOT_DEMOS, "--iterations", 4, "--bc-iterations", 30, "--rollouts", 6, "--seed", 2,
        "--log", tmp_path / "log.jsonl", "--log-format", "jsonl", "--out", tmp_path / "p.json")
    rows = [json.loads(line) for line in (tmp_path / "log.jsonl").read_text().splitlines()]
    r = psd.train(psd.envs.PointBot(), POINTBOT_DEMOS, iterations=4, bc_iterations=30, rollouts=6, seed=2)
    assert len(rows) == 4
    for theirs, mine in zip(rows, r.log):
        assert list(theirs) == list(mine)
        assert {k: v for k, v in theirs.items() if not k.startswith("time/")} == \
               {k: v for k, v in mine.items() if not k.startswith("time/")}
    bad = cli("train", "--log-format", "yaml", "--log", tmp_path / "x", check=False)
    assert bad.returncode == 2 and "--log-format" in bad.stderr and not (tmp_path / "x").exists()


class HiddenPointBot:
    """psd.envs.PointBot seen as any Gymnasium environment: psd.train cannot tell it is built in."""

    def __init__(self):
        self._env = psd.envs.PointBot()
        self.observation_space, self.action_space = self._env.observation_space, self._env.action_space
        self.max_episode_steps = 100
        self.feature_names = self._env.feature_names

    def reset(self, seed=None, options=None):
        return self._env.reset(seed=seed)

    def step(self, action):
        return self._env.step(action)


def pointbot_features(trajectory):
    if isinstance(trajectory, dict):  # an episode psd.train stepped
        return trajectory["infos"][-1]["episode_features"]
    return trajectory.features        # a demonstration read from the shipped files


def test_train_on_your_own_environment_steps_it_in_python_and_gives_the_built_in_result():
    demos = psd.envs.PointBot().read_steps_csv(POINTBOT_DEMOS)
    args = dict(iterations=4, bc_iterations=50, rollouts=6, seed=5, learning_rate=1e-3)
    built_in = psd.train(psd.envs.PointBot(), demos, **args)
    rows = []
    mine = psd.train(HiddenPointBot(), demos, features=pointbot_features,
                     callback=lambda i, row: rows.append(row["train/objective"]), **args)
    # the same episodes (seeds, noise), matching, signal and Adam steps: the same policy, bit for bit
    assert mine.policy.to_json() == built_in.policy.to_json()
    assert [r["train/objective"] for r in mine.log] == [r["train/objective"] for r in built_in.log] == rows
    assert list(mine.log[0]) == list(built_in.log[0])  # the feature names came from the env

    class Endless(HiddenPointBot):  # never terminates nor truncates
        def reset(self, seed=None, options=None):
            return np.zeros(4, dtype=np.float32), {}

        def step(self, action):
            return np.zeros(4, dtype=np.float32), 0.0, False, False, {}

    with pytest.raises(RuntimeError, match="did not end within 100 steps"):
        psd.train(Endless(), demos, features=pointbot_features, **args)


class UserVectorEnv:
    """n HiddenPointBots behind Gymnasium's vector interface, autoresetting as Gymnasium 0.29 does (same
    step: the new episode's first observation, the finished one's in final_observation / final_info) or,
    with next_step, as Gymnasium 1.0 does (the final observation returned, the copy reset on the next step)."""

    def __init__(self, n, next_step=False):
        self.envs = [HiddenPointBot() for _ in range(n)]
        self.num_envs, self.next_step = n, next_step
        self.single_observation_space = self.envs[0].observation_space
        self.single_action_space = self.envs[0].action_space
        self.pending = [False] * n
        self.calls = 0

    def reset(self, seed=None, options=None):
        seeds = seed if isinstance(seed, list) else [seed] * self.num_envs
        self.pending = [False] * self.num_envs
        return np.stack([e.reset(seed=s)[0] for e, s in zip(self.envs, seeds)]), {}

    def step(self, actions):
        self.calls += 1
        obs, rewards, terminated, truncated = [], [], [], []
        infos = {"episode_features": [None] * self.num_envs, "_episode_features": np.zeros(self.num_envs, bool),
                 "final_observation": [None] * self.num_envs, "final_info": [None] * self.num_envs,
                 "_final_observation": np.zeros(self.num_envs, bool)}
        for c, env in enumerate(self.envs):
            if self.next_step and self.pending[c]:
                o, _ = env.reset()
                self.pending[c] = False
                obs.append(o), rewards.append(0.0), terminated.append(False), truncated.append(False)
                continue
            o, r, term, trunc, info = env.step(actions[c])
            if "episode_features" in info:
                infos["episode_features"][c], infos["_episode_features"][c] = info["episode_features"], True
            if (term or trunc) and not self.next_step:
                infos["final_observation"][c], infos["final_info"][c] = o, info
                infos["_final_observation"][c] = True
                o, _ = env.reset()
            elif term or trunc:
                self.pending[c] = True
            obs.append(o), rewards.append(r), terminated.append(term), truncated.append(trunc)
        return np.stack(obs), np.array(rewards), np.array(terminated), np.array(truncated), infos


@pytest.mark.parametrize("n, next_step", [(4, False), (5, True), (1, False)])
def test_train_on_your_own_vector_environment_steps_n_episodes_per_call_with_the_same_result(n, next_step):
    demos = psd.envs.PointBot().read_steps_csv(POINTBOT_DEMOS)
    args = dict(iterations=3, bc_iterations=50, rollouts=6, seed=5, learning_rate=1e-3)
    one = psd.train(HiddenPointBot(), demos, features=pointbot_features, **args)
    vec = UserVectorEnv(n, next_step)
    mine = psd.train(vec, demos, features=pointbot_features, **args)
    # the same episodes (each copy reset with its episode's seed, acting with its noise): the same policy
    assert mine.policy.to_json() == one.policy.to_json()
    assert [r["train/objective"] for r in mine.log] == [r["train/objective"] for r in one.log]
    # about ceil(6 / n) groups of at most 100 steps per rollout batch, not 6 episodes one by one
    assert vec.calls <= 4 * -(-6 // n) * 100


def test_train_on_psds_vector_environment_is_the_built_in_run():
    args = dict(iterations=3, bc_iterations=50, rollouts=6, seed=5, learning_rate=1e-3)
    assert psd.train(psd.envs.make_vec("psd/PointBot-v0", 3), POINTBOT_DEMOS, **args).policy.to_json() == \
        psd.train(psd.envs.PointBot(), POINTBOT_DEMOS, **args).policy.to_json()


def test_a_train_config_is_the_json_psd_train_reads_and_writes(tmp_path, cli):
    config = psd.TrainConfig(iterations=4, bc_iterations=50, rollouts=10, seed=7, learning_rate=1e-3, reg=2e-3)
    # psd train --config with psd.TrainConfig's JSON trains psd.train's policy
    (tmp_path / "run.json").write_text(config.to_json())
    cli("train", "--config", tmp_path / "run.json", "--out", tmp_path / "cli.json")
    r = psd.train(psd.envs.PointBot(), POINTBOT_DEMOS, config=config)
    assert r.policy.to_json() == (tmp_path / "cli.json").read_text()
    # the CLI's own description of the run reads back into the same config
    written = json.loads((tmp_path / "cli.config.json").read_text())
    assert written["command"] == "train" and len(written["psd"]["build_fingerprint"]) == 64
    assert [d["path"].rsplit("/", 1)[-1] for d in written["data"]] == ["demos.csv", "demos_steps.csv"]
    back = psd.TrainConfig.from_json(tmp_path / "cli.config.json")
    assert back.replace(demos="") == config
    assert psd.TrainConfig.from_json(config.to_json()) == config
    # keywords override the config's fields
    assert psd.train(psd.envs.PointBot(), POINTBOT_DEMOS, config=config.replace(seed=8)).policy.to_json() == \
        psd.train(psd.envs.PointBot(), POINTBOT_DEMOS, config=config, seed=8).policy.to_json()
    # a flag beside --config overrides the file too
    cli("train", "--config", tmp_path / "run.json", "--seed", 8, "--out", tmp_path / "cli8.json")
    assert psd.train(psd.envs.PointBot(), POINTBOT_DEMOS, config=config, seed=8).policy.to_json() == \
        (tmp_path / "cli8.json").read_text()


def test_a_train_config_refuses_what_the_library_refuses():
    with pytest.raises(ValueError, match="signal: expected one of demo-normalization"):
        psd.TrainConfig(signal="louder").to_json()
    with pytest.raises(ValueError, match="options.train.trainer.iterations: expected number"):
        psd.TrainConfig.from_json({"train": {"trainer": {"iterations": "many"}}})
    with pytest.raises(ValueError, match="options.speed: not an option of this run"):
        psd.TrainConfig.from_json({"speed": 3})
    with pytest.raises(ValueError, match="not the config of a train run"):
        psd.TrainConfig.from_json({"format": "psd-run-config-1", "command": "reproduce pointbot", "options": {}})
    with pytest.raises(TypeError, match="psd.TrainConfig"):
        psd.train(psd.envs.PointBot(), POINTBOT_DEMOS, config={"iterations": 3})


def test_environments_are_looked_up_by_their_registered_ids():
    assert psd.envs.names()[0] == "pointbot"
    bot = psd.envs.make("pointbot", horizon=7, noise=0.0)
    assert isinstance(bot, psd.envs.PointBot) and bot.max_episode_steps == 7
    assert bot.feature_names == psd.envs.PointBot().feature_names
    with pytest.raises(ValueError, match=r"no environment 'nowhere' \(registered: pointbot"):
        psd.envs.make("nowhere")
    with pytest.raises(ValueError, match="PointBot: unknown option colour"):
        psd.envs.make("pointbot", colour="red")
    with pytest.raises(ValueError, match="horizon = \"long\" is not a whole number"):
        psd.envs.make("pointbot", horizon="long")


def test_demonstrations_narrower_or_wider_than_the_spaces_are_refused_not_read_past_their_end():
    demos = psd.envs.PointBot().read_steps_csv(POINTBOT_DEMOS)  # four observation columns

    class Wide(HiddenPointBot):  # declares six observation columns
        def __init__(self):
            super().__init__()
            self.observation_space = psd.envs.Box(np.full(6, -np.inf), np.full(6, np.inf))

    class Narrow(HiddenPointBot):  # declares two
        def __init__(self):
            super().__init__()
            self.observation_space = psd.envs.Box(np.full(2, -np.inf), np.full(2, np.inf))

    for env in (Wide(), Narrow()):
        with pytest.raises(ValueError, match="trajectory 0: .* observation values"):
            psd.train(env, demos, features=pointbot_features, iterations=1, bc_iterations=5, rollouts=2)
    bad = [dict(obs=np.full((3, 4), np.nan), acts=np.zeros((3, 2)), features=np.zeros(3))]
    with pytest.raises(ValueError, match="demonstration 0: its observations or actions are not all finite"):
        psd.train(HiddenPointBot(), bad, features=lambda t: np.zeros(3) if isinstance(t, dict) and "infos" in t else t["features"],
                  iterations=1, bc_iterations=5, rollouts=2)


def test_a_callback_stops_on_false_only_and_any_other_answer_is_a_type_error():
    env = psd.envs.PointBot()
    for answer in ([], 0, "stop"):
        with pytest.raises(TypeError, match="the callback must return None, True or False"):
            psd.train(env, POINTBOT_DEMOS, iterations=3, bc_iterations=20, rollouts=4, callback=lambda i, row, a=answer: a)
    r = psd.train(env, POINTBOT_DEMOS, iterations=3, bc_iterations=20, rollouts=4, callback=lambda i, row: True)
    assert len(r.log) == 3
    r = psd.train(env, POINTBOT_DEMOS, iterations=3, bc_iterations=20, rollouts=4, callback=lambda i, row: i < 0 and None)
    assert len(r.log) == 1  # False after the first iteration


def test_policies_predict_as_stable_baselines3_does():
    policy = psd.GaussianMlpPolicy(4, 2, seed=1)
    obs = np.array([0.1, -0.2, 0.3, 0.0])
    action, state = policy.predict(obs, deterministic=True)
    assert state is None
    np.testing.assert_array_equal(action, policy.act(obs, deterministic=True))
    batch, _ = policy.predict(np.stack([obs, obs]), deterministic=True)
    assert batch.shape == (2, 2)


def test_the_network_and_its_std_are_keywords_and_progress_is_printed(capsys):
    result = psd.train(psd.envs.PointBot(), POINTBOT_DEMOS, iterations=3, bc_iterations=20, rollouts=4,
                       hidden=(8, 8), initial_std=0.3, policy_std="global", progress=True)
    assert result.policy.layer_sizes == [4, 8, 8, 2]  # the means; the log stds are parameters of their own
    assert result.policy.policy_std == "global"
    # the defaults are Table 2's headline (docs/readings.md): the std a head of the network, C.2's model selection
    assert (psd.TrainConfig().policy_std, psd.TrainConfig().selection) == ("state", "current")
    headline = psd.train(psd.envs.PointBot(), POINTBOT_DEMOS, iterations=1, bc_iterations=20, rollouts=4, hidden=(8, 8))
    assert headline.policy.layer_sizes == [4, 8, 8, 4] and headline.policy.policy_std == "state"
    err = capsys.readouterr().err
    assert "iteration 3/3" in err and "ETA" in err
    # the config round-trips them, and the library refuses what it cannot build
    config = psd.TrainConfig(hidden=(16,), initial_std=0.2, policy_std="global", selection="uniform")
    again = psd.TrainConfig.from_json(config.to_json())
    assert again.hidden == (16,) and again.policy_std == "global" and abs(again.initial_std - 0.2) < 1e-6
    assert again.selection == "uniform"
    # the environment's keyword options travel with it (psd train --env-option layout=60 writes the same key)
    reacher = psd.TrainConfig(env="reacher", env_options={"layout": 60})
    assert json.loads(reacher.to_json())["options"]["env_options"] == {"layout": 60}
    assert psd.TrainConfig.from_json(reacher.to_json()).env_options == {"layout": 60}
    assert psd.TrainConfig().env_options == {} and psd.TrainConfig().env_options is not psd.TrainConfig().env_options
    with pytest.raises(ValueError, match="env_options"):
        psd.TrainConfig.from_json({"env_options": 60})
    with pytest.raises(ValueError, match="policy_std"):
        psd.train(psd.envs.PointBot(), POINTBOT_DEMOS, iterations=1, bc_iterations=5, policy_std="sometimes")
    with pytest.raises(ValueError, match="hidden"):
        psd.train(psd.envs.PointBot(), POINTBOT_DEMOS, iterations=1, bc_iterations=5, hidden=(0,))


def test_from_torch_refuses_what_a_psd_policy_cannot_compute():
    torch = pytest.importorskip("torch")
    torch.manual_seed(0)
    relu = torch.nn.Sequential(torch.nn.Linear(4, 8), torch.nn.ReLU(), torch.nn.Linear(8, 2))
    with pytest.raises(ValueError, match="ReLU"):
        psd.from_torch(relu, log_std=torch.zeros(2))
    tanh = torch.nn.Sequential(torch.nn.Linear(4, 8), torch.nn.Tanh(), torch.nn.Linear(8, 2))
    policy = psd.from_torch(tanh, log_std=torch.zeros(2))  # exactly representable: accepted, and the same means
    x = torch.randn(5, 4)
    np.testing.assert_allclose(policy.mean(x.numpy()), tanh(x).detach().numpy(), rtol=1e-5, atol=1e-6)

    class HiddenRelu(torch.nn.Module):  # the activation is in forward(), invisible among the modules
        def __init__(self):
            super().__init__()
            self.a, self.b = torch.nn.Linear(4, 8), torch.nn.Linear(8, 2)
            self.log_std = torch.nn.Parameter(torch.zeros(2))

        def forward(self, obs):
            return self.b(torch.relu(self.a(obs))), self.log_std

    with pytest.raises(ValueError, match="differs from nn.Linear layers with tanh"):
        psd.from_torch(HiddenRelu())
    no_bias = torch.nn.Sequential(torch.nn.Linear(4, 2, bias=False))
    with pytest.raises(ValueError, match="bias"):
        psd.from_torch(no_bias, log_std=torch.zeros(2))
    with torch.no_grad():
        tanh[0].weight[0, 0] = float("nan")
    with pytest.raises(ValueError, match="not all finite"):
        psd.from_torch(tanh, log_std=torch.zeros(2))


def test_save_refuses_non_finite_parameters(tmp_path):
    policy = psd.GaussianMlpPolicy(4, 2, hidden=[8], seed=1)
    values = policy.parameters
    values[3] = np.nan
    policy.parameters = values
    with pytest.raises(ValueError, match="not all finite"):
        policy.save(tmp_path / "p.json")
    assert not (tmp_path / "p.json").exists()


def test_gymnasium_style_ids_register_and_make(tmp_path):
    env = psd.envs.make("psd/PointBot-v0", horizon=7)
    assert isinstance(env, psd.envs.PointBot) and env.spec.id == "psd/PointBot-v0"
    obs, _ = env.reset(seed=0)
    assert obs.shape == env.observation_space.shape
    with pytest.raises(ValueError, match="registered: .*psd/PointBot-v0"):
        psd.envs.make("psd/Nowhere-v0")

    class Line:
        def __init__(self, length=3):
            self.length = length

    psd.envs.register("mine/Line-v0", Line, length=5)
    try:
        assert psd.envs.make("mine/Line-v0").length == 5
        assert psd.envs.make("mine/Line-v0", length=2).length == 2
        assert psd.envs.spec("mine/Line-v0").kwargs == {"length": 5}
        with pytest.raises(ValueError, match="already registered"):
            psd.envs.register("mine/Line-v0", Line)
    finally:
        del psd.envs.registry["mine/Line-v0"]
    psd.envs.register("mine/Point-v1", "psd.envs:PointBot", horizon=9)  # Gymnasium's "module:attribute" form
    try:
        assert psd.envs.make("mine/Point-v1")._core.max_steps == 9
    finally:
        del psd.envs.registry["mine/Point-v1"]


def test_psd_environments_join_gymnasiums_registry_when_it_is_installed(tmp_path):
    # Debian has no gymnasium: a stub package stands in for it and records the registrations
    stub = tmp_path / "gymnasium"
    stub.mkdir()
    (stub / "__init__.py").write_text("registered = []\n"
                                      "def register(id, entry_point=None, **kwargs):\n"
                                      "    registered.append((id, entry_point, kwargs.get('max_episode_steps')))\n")
    import subprocess
    import sys
    import os
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(tmp_path), os.environ.get("PYTHONPATH", "")]))
    out = subprocess.run([sys.executable, "-c", "import psd, gymnasium; print(gymnasium.registered)"],
                         capture_output=True, text=True, env=env, check=True).stdout
    assert "('psd/PointBot-v0', 'psd.envs:PointBot', 100)" in out


def test_behavior_cloning_on_its_own():
    env = psd.envs.PointBot()
    demos = env.read_steps_csv(POINTBOT_DEMOS)
    obs = np.concatenate([t.observations for t in demos])
    acts = np.concatenate([t.actions for t in demos])
    untrained = psd.GaussianMlpPolicy(4, 2, seed=1)
    policy = psd.behavior_cloning(env, POINTBOT_DEMOS, iterations=300, seed=1)
    # the same arguments, the same policy; more likely demonstrated actions than at the start
    assert policy.to_json() == psd.behavior_cloning(env, demos, iterations=300, seed=1).to_json()
    assert policy.log_prob(obs, acts).mean() > untrained.log_prob(obs, acts).mean() + 1.0
    # the std a head of the network by default (Table 2's headline); from plain (obs, acts) trajectories of one's own
    # environment, and with one std per action dimension
    assert policy.policy_std == "state" and policy.layer_sizes[-1] == 4
    plain = [{"obs": np.vstack([t.observations, t.observations[-1:]]), "acts": t.actions} for t in demos]
    single = psd.behavior_cloning(HiddenPointBot(), plain, iterations=50, hidden=(16,), policy_std="global")
    assert single.layer_sizes == [4, 16, 2] and single.policy_std == "global"
    with pytest.raises(ValueError, match="hidden"):
        psd.behavior_cloning(env, demos, hidden=(0,))
    with pytest.raises(TypeError, match="iterations"):
        psd.behavior_cloning(env, demos, iterations=2.5)
    with pytest.raises(ValueError, match="no demonstrations"):
        psd.behavior_cloning(env, [])


def test_the_callback_may_take_the_policy_and_only_false_stops():
    seen = []

    def watch(iteration, row, policy):
        seen.append((iteration, policy.to_json()))

    result = psd.train(psd.envs.PointBot(), POINTBOT_DEMOS, iterations=3, bc_iterations=20, rollouts=4, callback=watch)
    assert [i for i, _ in seen] == [0, 1, 2]
    assert seen[-1][1] == result.final_policy.to_json()  # the policy after the iteration's update
    assert seen[0][1] != seen[-1][1]
    stopped = psd.train(psd.envs.PointBot(), POINTBOT_DEMOS, iterations=5, bc_iterations=20, rollouts=4,
                        callback=lambda i, row: i < 1)
    assert len(stopped.log) == 2
    with pytest.raises(TypeError, match="callback"):
        psd.train(psd.envs.PointBot(), POINTBOT_DEMOS, iterations=2, bc_iterations=20, rollouts=4, callback=lambda i, r: 0)
    with pytest.raises(TypeError, match="callback must be callable"):
        psd.train(psd.envs.PointBot(), POINTBOT_DEMOS, iterations=2, bc_iterations=20, rollouts=4, callback=3)


def test_evaluate_policy_gives_each_metric_with_an_interval_over_episodes():
    env = psd.envs.PointBot()
    policy = psd.behavior_cloning(env, POINTBOT_DEMOS, iterations=200, seed=2)
    withheld = SOURCE / "data" / "pointbot" / "demos_withheld.csv"
    result = psd.evaluate_policy(policy, env, withheld, n_episodes=40, seed=3, n_weights=200, n_resamples=200)
    # the estimates are the library's numbers on the episodes psd rollout gives
    rollouts = psd.SampleSet.from_trajectories(env.rollout(policy, 40, seed=3), "pointbot")
    demos = psd.SampleSet.from_trajectories(env.read_steps_csv(withheld), "pointbot")
    direct = psd.pareto_dominance(rollouts, demos)
    assert result["pareto_avg"] == pytest.approx(direct["avg"]) and result["pareto_min"] == pytest.approx(direct["min"])
    assert result["mean_gray_steps"] == pytest.approx(rollouts.features[:, 0].mean())
    for name, m in result.metrics.items():
        assert m["ci_low"] <= m["estimate"] + 1e-12 and m["estimate"] <= m["ci_high"] + 1e-12, name
    assert result.metrics["mean_white_steps"]["ci_low"] < result.metrics["mean_white_steps"]["ci_high"]
    # the same seed, the same evaluation; to_dict is JSON
    again = psd.evaluate_policy(policy, env, withheld, n_episodes=40, seed=3, n_weights=200, n_resamples=200)
    assert json.dumps(again.to_dict()) == json.dumps(result.to_dict())
    # one's own environment, stepped in Python, with its features function
    mine = psd.evaluate_policy(policy, HiddenPointBot(), demos, n_episodes=5, seed=1, features=pointbot_features,
                               n_weights=50, n_resamples=100)
    assert set(mine.metrics) >= {"pareto_min", "pareto_avg", "pareto_max", "weak_rate", "strict_rate"}
    with pytest.raises(ValueError, match="n_episodes"):
        psd.evaluate_policy(policy, env, withheld, n_episodes=0)


def test_a_vector_env_steps_the_episodes_of_a_rollout_batch():
    n, seed = 3, 11
    policy = psd.behavior_cloning(psd.envs.PointBot(), POINTBOT_DEMOS, iterations=50, seed=0)
    vec = psd.envs.make_vec("psd/PointBot-v0", n)
    assert vec.num_envs == n and vec.single_observation_space.shape == (4,) and vec.observation_space.shape == (n, 4)
    obs, _ = vec.reset(seed=seed)
    # episode i of a batch seeded `seed` in each copy i, acted on with that episode's own noise stream
    actors = [psd.policy._EpisodeActor(policy, seed, i) for i in range(n)]
    finished = {}
    for _ in range(psd.envs.PointBot()._core.max_steps):
        actions = np.stack([actors[i].act(obs[i].astype(np.float64)) for i in range(n)])
        obs, rewards, terminated, truncated, infos = vec.step(actions)
        for i in np.flatnonzero(infos["_final"]):
            finished.setdefault(int(i), infos["episode_features"][i].copy())
        if len(finished) == n:
            break
    batch = psd.envs.PointBot().rollout(policy, n, seed=seed)
    for i in range(n):
        np.testing.assert_array_equal(finished[i], batch[i].features)
    assert rewards.shape == (n,)
    with pytest.raises(ValueError, match="actions"):
        vec.step(np.zeros((n + 1, 2)))
    with pytest.raises(ValueError, match="n must be"):
        psd.envs.make_vec("psd/PointBot-v0", 0)
