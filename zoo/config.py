"""YAML -> validated, typed config. The only module that reads ``hyperparams/``.

Configs follow the RL Zoo layout (one file per algorithm, keyed by task name) and are validated
with pydantic (chosen for typed fields, ``extra="forbid"`` and readable errors). Names resolve
through the lookup tables in ``zoo.algos``; nothing is evaluated.
"""

from __future__ import annotations

import inspect
import re
from fractions import Fraction
from pathlib import Path
from typing import Annotated, Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from zoo.algos import ACTIVATIONS, NOISE_TYPES, REPLAY_BUFFERS, Algo, get_algo
from zoo.errors import ZooError, nearest

HYPERPARAMS_DIR = Path(__file__).resolve().parent.parent / "hyperparams"
# Configs not yet run on this suite (RL Zoo's or CleanRL's settings, adapted): they train, with a note
# saying so; a config moves up to hyperparams/ with its validation record (hyperparams/records/).
UNVALIDATED = "unvalidated"

PositiveInt = Annotated[int, Field(gt=0)]
NonNegInt = Annotated[int, Field(ge=0)]
UnitFloat = Annotated[float, Field(ge=0.0, le=1.0)]
_LINEAR = re.compile(r"^lin_([0-9.]+(?:[eE][-+]?[0-9]+)?)$")
_AUTO = re.compile(r"^auto(_[0-9.]+(?:[eE][-+]?[0-9]+)?)?$")


def _schedule(value: Any) -> float | str:
    """A constant, or ``lin_<start>``: linear decay from ``start`` to 0 over training (RL Zoo)."""
    if isinstance(value, bool):
        raise ValueError("expected a number or 'lin_<number>'")
    if isinstance(value, (int, float)):
        return float(value)
    if isinstance(value, str):
        if _LINEAR.match(value):
            return value
        try:
            return float(value)
        except ValueError:
            pass
    raise ValueError(f"expected a number or 'lin_<number>', got {value!r}")


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class PolicyKwargs(_Strict):
    """The ``policy_kwargs`` an SB3 policy accepts, with names instead of classes."""

    net_arch: list[PositiveInt] | dict[Literal["pi", "vf", "qf"], list[PositiveInt]] | None = None
    activation_fn: Literal[ACTIVATIONS] | None = None  # type: ignore[valid-type]
    log_std_init: float | None = None
    ortho_init: bool | None = None
    squash_output: bool | None = None
    full_std: bool | None = None
    use_expln: bool | None = None
    n_critics: PositiveInt | None = None
    n_quantiles: PositiveInt | None = None
    share_features_extractor: bool | None = None
    normalize_images: bool | None = None


class HerKwargs(_Strict):
    """``replay_buffer_kwargs`` of SB3's ``HerReplayBuffer``."""

    n_sampled_goal: PositiveInt = 4
    goal_selection_strategy: Literal["future", "final", "episode"] = "future"
    copy_info_dict: bool | None = None


class NormalizeKwargs(_Strict):
    """Options of SB3's ``VecNormalize``."""

    norm_obs: bool = True
    norm_reward: bool = True
    clip_obs: Annotated[float, Field(gt=0)] = 10.0
    clip_reward: Annotated[float, Field(gt=0)] = 10.0


class ShapingConfig(_Strict):
    """``shaping:`` of a config: see ``tasks.shaping``. Evaluation always uses the true reward."""

    weights: dict[str, float] = {}
    bonuses: dict[str, float] = {}
    success_bonus: float = 0.0
    action_penalty: Annotated[float, Field(ge=0)] = 0.0
    time_penalty: Annotated[float, Field(ge=0)] = 0.0
    potential: Literal["goal-distance", "grid-distance"] | None = None
    alarm_window: Annotated[int, Field(ge=3)] = 5  # evaluations the reward-hacking alarm looks back

    def to_shaping(self):
        from tasks.shaping import Shaping

        return Shaping(weights=self.weights, bonuses=self.bonuses, success_bonus=self.success_bonus,
                       action_penalty=self.action_penalty, time_penalty=self.time_penalty,
                       potential=self.potential)


class Hyperparams(_Strict):
    """One task's block in ``hyperparams/<algo>.yml``.

    The first group is read by the suite; every other key is passed to the algorithm's constructor
    and must be one of its parameters.
    """

    # --- read by the suite -------------------------------------------------------------------
    n_timesteps: PositiveInt
    policy: str
    n_envs: PositiveInt = 1
    normalize: bool | NormalizeKwargs = False
    policy_kwargs: PolicyKwargs = PolicyKwargs()
    env_kwargs: dict[str, Any] = {}
    noise_type: Literal[NOISE_TYPES] | None = None  # type: ignore[valid-type]
    noise_std: Annotated[float, Field(gt=0)] = 0.1
    vec_env: Literal["dummy", "subproc"] = "dummy"
    eval_freq: PositiveInt = 10_000
    eval_episodes: PositiveInt = 10
    checkpoint_freq: PositiveInt = 100_000
    checkpoint_minutes: Annotated[float, Field(ge=0)] = 10.0  # also checkpoint this often; 0: off
    record_every: NonNegInt = 0  # record an evaluation episode to Rerun every N steps; 0: never
    torch_threads: PositiveInt | None = None
    device: Literal["auto", "cpu", "cuda"] = "auto"
    backend: Literal["sb3", "sbx"] = "sb3"  # sbx: the JAX re-implementation (pip install -e '.[sbx]')
    # Off-policy update cadence that means the same for any n_envs: gradient updates per environment
    # step, counted over all envs (the update-to-data ratio). 0.05 with n_envs 4 is SB3's
    # train_freq 5, gradient_steps 1. Set it, or train_freq and gradient_steps, not both.
    updates_per_step: Annotated[float, Field(gt=0, le=64)] | None = None
    shaping: ShapingConfig | None = None
    # --- passed to the algorithm -------------------------------------------------------------
    learning_rate: float | str | None = None
    n_steps: PositiveInt | None = None
    batch_size: PositiveInt | None = None
    n_epochs: PositiveInt | None = None
    gamma: Annotated[float, Field(gt=0.0, le=1.0)] | None = None
    gae_lambda: UnitFloat | None = None
    clip_range: float | str | None = None
    clip_range_vf: float | str | None = None
    normalize_advantage: bool | None = None
    ent_coef: float | str | None = None
    vf_coef: Annotated[float, Field(ge=0)] | None = None
    max_grad_norm: Annotated[float, Field(gt=0)] | None = None
    use_sde: bool | None = None
    sde_sample_freq: int | None = None
    use_sde_at_warmup: bool | None = None
    target_kl: Annotated[float, Field(gt=0)] | None = None
    use_rms_prop: bool | None = None
    rms_prop_eps: Annotated[float, Field(gt=0)] | None = None
    buffer_size: PositiveInt | None = None
    learning_starts: NonNegInt | None = None
    tau: UnitFloat | None = None
    train_freq: PositiveInt | tuple[PositiveInt, Literal["step", "episode"]] | None = None
    gradient_steps: int | None = None
    target_update_interval: PositiveInt | None = None
    target_entropy: float | Literal["auto"] | None = None
    exploration_fraction: UnitFloat | None = None
    exploration_initial_eps: UnitFloat | None = None
    exploration_final_eps: UnitFloat | None = None
    policy_delay: PositiveInt | None = None
    target_policy_noise: Annotated[float, Field(ge=0)] | None = None
    target_noise_clip: Annotated[float, Field(ge=0)] | None = None
    top_quantiles_to_drop_per_net: NonNegInt | None = None
    optimize_memory_usage: bool | None = None
    replay_buffer_class: Literal[REPLAY_BUFFERS] | None = None  # type: ignore[valid-type]
    replay_buffer_kwargs: HerKwargs | None = None
    cg_max_steps: PositiveInt | None = None
    cg_damping: Annotated[float, Field(gt=0)] | None = None
    line_search_shrinking_factor: Annotated[float, Field(gt=0, lt=1)] | None = None
    line_search_max_iter: PositiveInt | None = None
    n_critic_updates: PositiveInt | None = None
    sub_sampling_factor: PositiveInt | None = None

    _schedules = field_validator("learning_rate", "clip_range", "clip_range_vf", mode="before")(
        lambda v: None if v is None else _schedule(v))

    @field_validator("ent_coef", mode="before")
    @classmethod
    def _ent_coef(cls, value: Any) -> Any:
        if value is None or (isinstance(value, str) and _AUTO.match(value)):
            return value
        try:
            if not isinstance(value, bool):
                return float(value)
        except (TypeError, ValueError):
            pass
        raise ValueError(f"expected a number, 'auto' or 'auto_<initial value>', got {value!r}")


SUITE_KEYS = frozenset({
    "n_timesteps", "policy", "n_envs", "normalize", "policy_kwargs", "env_kwargs", "noise_type",
    "noise_std", "vec_env", "eval_freq", "eval_episodes", "checkpoint_freq", "checkpoint_minutes", "record_every",
    "torch_threads", "device", "backend", "updates_per_step", "shaping",
})
MAX_TRAIN_FREQ = 1000  # updates_per_step down to 1/1000 per env step
_NESTED = {"policy_kwargs": PolicyKwargs, "replay_buffer_kwargs": HerKwargs,
           "normalize": NormalizeKwargs, "shaping": ShapingConfig}


def algo_kwargs(hp: Hyperparams) -> dict[str, Any]:
    """The keys of a block that go to the algorithm's constructor, as set in the file."""
    return {k: getattr(hp, k) for k in hp.model_fields_set if k not in SUITE_KEYS}


def cadence(updates_per_step: float, n_envs: int) -> tuple[int, int]:
    """SB3's ``(train_freq, gradient_steps)`` for ``updates_per_step`` with ``n_envs`` envs.

    SB3 counts ``train_freq`` in steps of the vectorised env (``n_envs`` env steps each) and runs
    ``gradient_steps`` updates each time, so their ratio is ``updates_per_step * n_envs``."""
    ratio = Fraction(updates_per_step * n_envs).limit_denominator(MAX_TRAIN_FREQ)
    return ratio.denominator, ratio.numerator


def config_path(algo: str, directory: Path = HYPERPARAMS_DIR) -> Path:
    return directory / f"{algo}.yml"


def find_blocks(task: str, algo: str, directory: Path = HYPERPARAMS_DIR) -> tuple[Path, Any]:
    """The file that holds ``task``'s block for ``algo`` and its blocks, each file read once:
    ``<algo>.yml`` (validated), else ``unvalidated/<algo>.yml`` if that has it, else ``<algo>.yml``
    (for the error message) with its blocks, ``{}`` when it does not exist."""
    path = config_path(algo, directory)
    blocks = read_yaml(path) if path.is_file() else {}
    if isinstance(blocks, dict) and task in blocks:
        return path, blocks
    other = config_path(algo, directory / UNVALIDATED)
    more = read_yaml(other) if other.is_file() else {}
    return (other, more) if isinstance(more, dict) and task in more else (path, blocks)


def block_path(task: str, algo: str, directory: Path = HYPERPARAMS_DIR) -> Path:
    return find_blocks(task, algo, directory)[0]


def is_validated(task: str, algo: str, directory: Path = HYPERPARAMS_DIR) -> bool:
    return block_path(task, algo, directory).parent == directory


def read_yaml(path: Path) -> Any:
    """Read a YAML file with ``yaml.safe_load``: tags that would build Python objects are refused."""
    try:
        return yaml.safe_load(path.read_text())
    except FileNotFoundError:
        raise ZooError(f"{path}: file not found") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ZooError(f"{path}: not valid YAML{where}: {problem}") from None


def tasks_with_config(directory: Path = HYPERPARAMS_DIR, unvalidated: bool = True) -> dict[str, list[str]]:
    """Task name -> algorithms that ship a config for it (validated first, then unvalidated ones)."""
    found: dict[str, list[str]] = {}
    folders = [directory, directory / UNVALIDATED] if unvalidated else [directory]
    for path in [p for folder in folders for p in sorted(folder.glob("*.yml"))]:
        for task in read_yaml(path) or {}:
            found.setdefault(task, []).append(path.stem)
    return found


def _check_keys(block: dict[str, Any], where: str) -> None:
    """Fail on the first unknown key with the nearest valid one, before pydantic's longer message."""
    for key, value in block.items():
        if key not in Hyperparams.model_fields:
            raise ZooError(f"{where}: unknown key {key!r}{nearest(key, Hyperparams.model_fields)}")
        sub = _NESTED.get(key)
        if sub is not None and isinstance(value, str):
            raise ZooError(f"{where}: {key} must be a YAML mapping such as {{net_arch: [64, 64]}}, "
                           f"not the string {value!r}: configs are data and are never evaluated")
        if sub is not None and isinstance(value, dict):
            for inner in value:
                if inner not in sub.model_fields:
                    raise ZooError(f"{where}: unknown key {key}.{inner!s}"
                                   f"{nearest(str(inner), sub.model_fields)}")


def validate(block: Any, algo: Algo, where: str) -> Hyperparams:
    """Validate one config block for ``algo``; ``where`` names the file and task for errors."""
    if not isinstance(block, dict):
        raise ZooError(f"{where}: expected a mapping of hyperparameters, got {type(block).__name__}")
    _check_keys(block, where)
    try:
        hp = Hyperparams.model_validate(block)
    except ValidationError as exc:
        err = exc.errors()[0]
        loc = ".".join(str(p) for p in err["loc"] if not isinstance(p, int) or len(err["loc"]) == 1)
        raise ZooError(f"{where}: {loc}: {err['msg']} (got {err.get('input')!r})") from None
    if hp.updates_per_step is not None:
        _check_cadence(hp, algo, where)
    cls = algo.load_class(hp.backend)  # SBX's PPO has no MultiInputPolicy: the policy check says so
    params = inspect.signature(cls.__init__).parameters
    for key in algo_kwargs(hp):
        if key not in params:
            owner = algo.cls if hp.backend == "sb3" else f"SBX's {algo.cls}"
            raise ZooError(f"{where}: {key!r} is not a parameter of {owner}; remove it or "
                           f"choose an algorithm that has it")
    policies = cls.policy_aliases
    if hp.policy not in policies:
        raise ZooError(f"{where}: policy {hp.policy!r} is not one of {algo.cls}'s: "
                       f"{', '.join(policies)}{nearest(hp.policy, policies)}")
    if hp.replay_buffer_kwargs is not None and hp.replay_buffer_class is None:
        raise ZooError(f"{where}: replay_buffer_kwargs needs replay_buffer_class: HerReplayBuffer")
    return hp


def _check_cadence(hp: Hyperparams, algo: Algo, where: str) -> None:
    if not algo.off_policy:
        raise ZooError(f"{where}: updates_per_step is for off-policy algorithms; {algo.name} updates "
                       f"once per rollout (set n_steps and n_epochs instead)")
    both = sorted({"train_freq", "gradient_steps"} & hp.model_fields_set)
    if both:
        raise ZooError(f"{where}: set updates_per_step or {' and '.join(both)}, not both "
                       f"(updates_per_step is the same cadence, counted per env step)")
    train_freq, gradient_steps = cadence(hp.updates_per_step, hp.n_envs)
    if abs(gradient_steps / (train_freq * hp.n_envs) - hp.updates_per_step) > 0.01 * hp.updates_per_step:
        raise ZooError(f"{where}: updates_per_step {hp.updates_per_step:g} is below "
                       f"1/{MAX_TRAIN_FREQ * hp.n_envs} per env step with n_envs {hp.n_envs}; raise it")


def parse_override(item: str) -> tuple[list[str], Any]:
    """``key=value`` or ``outer.inner=value``; the value is read as YAML (``[64, 64]``, ``true``)."""
    key, sep, raw = item.partition("=")
    if not sep or not key:
        raise ZooError(f"--set {item!r}: expected key=value, e.g. --set learning_rate=0.001")
    try:
        value = yaml.safe_load(raw) if raw else ""
    except yaml.YAMLError:
        raise ZooError(f"--set {item!r}: the value is not valid YAML") from None
    return key.split("."), value


def merge(block: dict[str, Any], updates: dict[str, Any], source: str = "update",
          model: type[BaseModel] | None = None) -> dict[str, Any]:
    """``block`` with ``updates`` applied; a mapping value updates the mapping under its key
    (``{"policy_kwargs": {"net_arch": [64]}}`` keeps the block's other policy kwargs)."""
    fields = (model or Hyperparams).model_fields
    merged = {k: (dict(v) if isinstance(v, dict) else v) for k, v in block.items()}
    for key, value in updates.items():
        if key not in fields:
            raise ZooError(f"{source}: unknown key {key!r}{nearest(key, fields)}")
        for other in _OTHER_CADENCE.get(key, ()):  # a cadence set one way replaces the other way
            merged.pop(other, None)
        inner = merged.get(key)
        if isinstance(value, dict) and isinstance(inner, dict):
            merged[key] = {**inner, **value}
        else:
            merged[key] = value
    return merged


_OTHER_CADENCE = {"updates_per_step": ("train_freq", "gradient_steps"),
                  "train_freq": ("updates_per_step",), "gradient_steps": ("updates_per_step",)}


def apply_overrides(block: dict[str, Any], items: list[str],
                    model: type[BaseModel] | None = None) -> dict[str, Any]:
    """Return ``block`` with each ``--set`` override applied; unknown keys fail with a hint."""
    for item in items:
        path, value = parse_override(item)
        if len(path) > 2:
            raise ZooError(f"--set {item!r}: keys nest at most one level (outer.inner=value)")
        update = {path[0]: value} if len(path) == 1 else {path[0]: {path[1]: value}}
        block = merge(block, update, f"--set {item!r}", model)
    return block


def load(task: str, algo_name: str, overrides: list[str] | None = None,
         directory: Path = HYPERPARAMS_DIR, updates: dict[str, Any] | None = None,
         file: Path | None = None) -> Hyperparams:
    """The validated config of ``task`` for ``algo_name``.

    :param overrides: ``--set key=value`` strings, applied last.
    :param updates: a mapping of keys to apply first (an Optuna trial's sample).
    :param file: a YAML file of the same layout to read instead of ``hyperparams/<algo>.yml``
        (an exported tuning result, say).
    """
    algo = get_algo(algo_name)
    if file is not None and not file.is_file():
        raise ZooError(f"config file {str(file)!r} does not exist")
    path, blocks = (file, read_yaml(file)) if file is not None else find_blocks(task, algo.name, directory)
    if not isinstance(blocks, dict) or task not in blocks:
        if file is not None:
            raise ZooError(f"{file} has no block for task {task!r}; its tasks: "
                           f"{', '.join(map(str, blocks)) if isinstance(blocks, dict) else 'none'}")
        have = tasks_with_config(directory).get(task, [])
        choice = f"algorithms with a config for it: {', '.join(have)}" if have else "no algorithm has one"
        raise ZooError(f"no {algo.name} config for task {task!r} in {path} or "
                       f"{config_path(algo.name, directory / UNVALIDATED)}; {choice}")
    block = blocks[task] or {}
    if not isinstance(block, dict):
        raise ZooError(f"{path.name}: {task}: expected a mapping of hyperparameters")
    block = apply_overrides(merge(block, updates or {}), overrides or [])
    return validate(block, algo, f"{path.name}: {task}")
