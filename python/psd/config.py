"""psd.TrainConfig: one Algorithm 1 run described as the JSON that `psd train
--config` reads and writes (docs/configuration.md)."""

import dataclasses
import json
import numbers
import os
from typing import Any, Dict, Mapping, Sequence, Tuple, Union

from ._psd import _train_run_options
from .envs import PointBot

_FORMAT = "psd-run-config-1"


@dataclasses.dataclass
class TrainConfig:
    """The options of one Algorithm 1 run (psd.train, psd train).

    Each field is the JSON key of config.json's options, with the defaults of
    Appendix C.2: iterations (2000), rollouts per iteration (30), the policy's
    Adam learning_rate (3e-5), the subdominance margin beta (1e-3), reg, the
    matching's quadratic weight lambda (1e-3; JSON key "lambda"), the signal
    (demo-normalization: eq. 10; weighted-best-match: eq. 11;
    average-subdominance), alpha ("fixed", or "learned": PSD-alpha*, JSON key
    "learn_alpha") with its alpha_update (ascent or descent),
    alpha_learning_rate (5e-4), alpha_floor (0.1) and the model selection
    (current: the objective at the iteration's own alpha, C.2; uniform: at
    the uniform alpha), feature_scale (per-feature factor of alpha; empty: the
    raw features), seed, checkpoint_every (iterations between checkpoints),
    bc_iterations (behaviour cloning's Adam steps when no policy is given),
    the policy behaviour cloning makes: hidden (its tanh layers, Appendix C:
    (64, 64, 64, 64)), initial_std (0.5) and policy_std ("state": a head of the
    network, as Appendix C describes it; "global": one log std per action
    dimension),
    and for `psd train` the environment (env) with its keyword options
    (env_options, a dict such as {"layout": 60} for the Reacher headline's
    data; `psd train --env-option layout=60`), the demonstrations' CSV
    (demos; empty: the shipped set) and the initial policy file (init).

    to_json() gives the whole config.json that `psd train --config` reads;
    from_json() takes such a file (its text, a dict or a path) or its
    "options" object. The values are checked by the library, with the
    messages the CLI prints.
    """

    iterations: int = 2000
    rollouts: int = 30
    learning_rate: float = 3e-5
    margin: float = 1e-3
    reg: float = 1e-3
    signal: str = "demo-normalization"
    alpha: str = "fixed"
    alpha_update: str = "ascent"
    alpha_learning_rate: float = 5e-4
    alpha_floor: float = 0.1
    selection: str = "current"
    feature_scale: Tuple[float, ...] = ()
    seed: int = 0
    checkpoint_every: int = 100
    bc_iterations: int = 3000
    hidden: Tuple[int, ...] = (64, 64, 64, 64)
    initial_std: float = 0.5
    policy_std: str = "state"
    env: str = PointBot.id
    env_options: Dict[str, Any] = dataclasses.field(default_factory=dict)
    demos: str = ""
    init: str = ""

    def __post_init__(self) -> None:
        # the types here, the values by the library (checked_options), so that a
        # mistake is reported when the config is made, naming its field
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            if field.type in (int, "int"):
                if isinstance(value, bool) or not isinstance(value, numbers.Integral):
                    raise TypeError(f"TrainConfig.{field.name}: expected an integer, got {type(value).__name__}")
                setattr(self, field.name, int(value))
            elif field.type in (float, "float"):
                if isinstance(value, bool) or not isinstance(value, numbers.Real):
                    raise TypeError(f"TrainConfig.{field.name}: expected a number, got {type(value).__name__}")
                setattr(self, field.name, float(value))
            elif field.type in (str, "str"):
                if not isinstance(value, str):
                    raise TypeError(f"TrainConfig.{field.name}: expected a string, got {type(value).__name__}")
            elif field.name == "env_options":  # the environment checks its keys and values when it is made
                if not isinstance(value, Mapping) or not all(isinstance(k, str) for k in value):
                    raise TypeError(f"TrainConfig.env_options: expected a dict of keyword options, got {value!r}")
                setattr(self, field.name, dict(value))
            else:  # feature_scale (numbers) and hidden (integers)
                kind = numbers.Integral if field.name == "hidden" else numbers.Real
                if isinstance(value, (str, bytes)) or not isinstance(value, Sequence) or \
                        any(isinstance(v, bool) or not isinstance(v, kind) for v in value):
                    raise TypeError(f"TrainConfig.{field.name}: expected a sequence of "
                                    f"{'integers' if kind is numbers.Integral else 'numbers'}, got {value!r}")
                setattr(self, field.name, tuple(int(v) if kind is numbers.Integral else float(v) for v in value))
        self.checked_options()

    def options(self) -> Dict[str, Any]:
        """config.json's "options" object: what the library reads."""
        if self.alpha not in ("fixed", "learned"):
            raise ValueError(f"alpha: expected 'fixed' or 'learned', got {self.alpha!r}")
        trainer = {
            "iterations": self.iterations, "rollouts": self.rollouts, "learning_rate": self.learning_rate,
            "margin": self.margin, "lambda": self.reg, "signal": self.signal, "learn_alpha": self.alpha == "learned",
            "alpha_learning_rate": self.alpha_learning_rate, "alpha_floor": self.alpha_floor,
            "alpha_update": self.alpha_update, "selection": self.selection,
            "feature_scale": list(self.feature_scale), "seed": self.seed, "checkpoint_every": self.checkpoint_every,
        }
        return {"env": self.env, "env_options": dict(self.env_options), "demos": self.demos, "init": self.init,
                "train": {"trainer": trainer, "bc_iterations": self.bc_iterations, "hidden": list(self.hidden),
                          "initial_std": self.initial_std, "policy_std": self.policy_std}}

    def checked_options(self) -> Dict[str, Any]:
        """options(), read and written back by the library (ValueError naming the key when a value is refused)."""
        checked: Dict[str, Any] = json.loads(_train_run_options(json.dumps(self.options())))
        return checked

    def to_json(self) -> str:
        """The config.json of this run, as `psd train --config` reads it."""
        return json.dumps({"format": _FORMAT, "command": "train", "options": self.checked_options()}, indent=2) + "\n"

    def replace(self, **changes: Any) -> "TrainConfig":
        """A copy with some fields changed (dataclasses.replace)."""
        return dataclasses.replace(self, **changes)

    @classmethod
    def from_json(cls, source: Union[str, "os.PathLike[str]", Mapping[str, Any]]) -> "TrainConfig":
        """A config from config.json (its text, its path or the parsed dict) or from its "options" object."""
        data: Any
        if isinstance(source, Mapping):
            data = dict(source)
        else:
            text = os.fspath(source)
            if not text.lstrip().startswith("{"):
                with open(text, encoding="utf-8") as f:
                    text = f.read()
            data = json.loads(text)
        if not isinstance(data, dict):
            raise ValueError("TrainConfig.from_json: expected a JSON object")
        if "format" in data:
            if data["format"] != _FORMAT or data.get("command") != "train":
                raise ValueError(f"TrainConfig.from_json: not the config of a train run "
                                 f"(format {data.get('format')!r}, command {data.get('command')!r})")
            data = data.get("options", {})
        o = json.loads(_train_run_options(json.dumps(data)))
        t = o["train"]["trainer"]
        return cls(iterations=t["iterations"], rollouts=t["rollouts"], learning_rate=t["learning_rate"],
                   margin=t["margin"], reg=t["lambda"], signal=t["signal"],
                   alpha="learned" if t["learn_alpha"] else "fixed", alpha_update=t["alpha_update"],
                   alpha_learning_rate=t["alpha_learning_rate"], alpha_floor=t["alpha_floor"],
                   selection=t["selection"], feature_scale=tuple(t["feature_scale"]), seed=t["seed"],
                   checkpoint_every=t["checkpoint_every"], bc_iterations=o["train"]["bc_iterations"],
                   hidden=tuple(o["train"]["hidden"]), initial_std=o["train"]["initial_std"],
                   policy_std=o["train"]["policy_std"],
                   env=o["env"], env_options=o["env_options"], demos=o["demos"], init=o["init"])
