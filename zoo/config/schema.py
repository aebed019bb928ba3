"""The config schema: typed, validated blocks (pydantic, chosen for typed fields, ``extra="forbid"``
and readable errors), one model per kind of algorithm, and the checks that need the algorithm.

A deep-RL block is the suite's settings (``SuiteSettings``) and the algorithm's keys (``Hyperparams``);
its nested sections are ``zoo.config.sections``, its update cadence ``zoo.config.cadence``. Names
resolve through the lookup tables in ``zoo.config.algos``; nothing is evaluated. Reading and
locating ``hyperparams/`` files is ``zoo.config.loading``'s job.
"""

from __future__ import annotations

import inspect
import re
import typing
from collections.abc import Iterable
from typing import Annotated, Any, Literal

from pydantic import BaseModel, Field, ValidationError, field_validator

from zoo.config import cadence as cadences
from zoo.config.algos import NOISE_TYPES, REPLAY_BUFFERS, Algo
from zoo.config.sections import (
    DemosConfig,
    ExplorationConfig,
    HerKwargs,
    NonNegInt,
    NormalizeKwargs,
    PolicyKwargs,
    PositiveInt,
    RandomizeConfig,
    ShapingConfig,
    StopWhen,
    Strict,
    UnitFloat,
)
from zoo.core.errors import ZooError, nearest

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


class SuiteSettings(Strict):
    """The keys of a deep-RL block that the suite reads (``Hyperparams`` adds the algorithm's)."""

    n_timesteps: PositiveInt
    policy: str
    n_envs: PositiveInt = 1
    normalize: bool | NormalizeKwargs = False
    policy_kwargs: PolicyKwargs = PolicyKwargs()
    env_kwargs: dict[str, Any] = {}
    noise_type: Literal[NOISE_TYPES] | None = None  # type: ignore[valid-type]
    noise_std: Annotated[float, Field(gt=0)] = 0.1
    vec_env: Literal["dummy", "subproc"] = "dummy"
    # off-policy with vec_env subproc: the updates run while the envs step (zoo.learners.sb3.overlap);
    # None, not False, when off, so that configs from before it hash as they did
    overlap_updates: bool | None = None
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
    randomize: RandomizeConfig | None = None  # domain randomisation of the training envs (MuJoCo tasks)
    stop_when: StopWhen | None = None  # end training early once the evaluations say it is solved
    demos: DemosConfig | None = None  # off-policy: a share of every batch from a demonstrations dataset


class Hyperparams(SuiteSettings):
    """One task's block in ``hyperparams/<algo>.yml``: the suite's settings (``SuiteSettings``), and
    keys passed to the algorithm's constructor, each of which must be one of its parameters.
    """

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

    def as_data(self) -> dict[str, Any]:
        """The config as data: every suite setting with its value, and the algorithm keys the config
        set (the rest are the SB3 defaults of the recorded package versions)."""
        data = self.model_dump(mode="json", exclude_none=True)
        return {k: v for k, v in data.items() if k in SUITE_KEYS or k in self.model_fields_set}


SUITE_KEYS = frozenset(SuiteSettings.model_fields)


def _sections(model: type[BaseModel]) -> dict[str, type[BaseModel]]:
    """The fields of ``model`` whose value may be a mapping of a section model, by field name."""
    found = {}
    for name, field in model.model_fields.items():
        for kind in typing.get_args(field.annotation) or (field.annotation,):
            if isinstance(kind, type) and issubclass(kind, BaseModel):
                found[name] = kind
    return found


_NESTED = _sections(Hyperparams)


def algo_kwargs(hp: Hyperparams) -> dict[str, Any]:
    """The keys of a block that go to the algorithm's constructor, as set in the file."""
    return {k: getattr(hp, k) for k in hp.model_fields_set if k not in SUITE_KEYS}


def check_known(keys: Iterable[Any], model: type[BaseModel], where: str, prefix: str = "") -> None:
    """Fail on the first key ``model`` has no field for, in one line with the nearest field (before
    pydantic's longer message). The one unknown-key check of every config reader."""
    for key in keys:
        if key not in model.model_fields:
            name = f"{prefix}{key!s}" if prefix else repr(key)
            raise ZooError(f"{where}: unknown key {name}{nearest(str(key), model.model_fields)}")


def _check_keys(block: dict[str, Any], where: str) -> None:
    check_known(block, Hyperparams, where)
    for key, value in block.items():
        sub = _NESTED.get(key)
        if sub is not None and isinstance(value, str):
            raise ZooError(f"{where}: {key} must be a YAML mapping such as {{net_arch: [64, 64]}}, "
                           f"not the string {value!r}: configs are data and are never evaluated")
        if sub is not None and isinstance(value, dict):
            check_known(value, sub, where, prefix=f"{key}.")


def _validate_deep(block: dict[str, Any], algo: Algo, where: str) -> Hyperparams:
    _check_keys(block, where)
    try:
        hp = Hyperparams.model_validate(block)
    except ValidationError as exc:
        raise first_error(exc, where) from None
    if hp.updates_per_step is not None:
        _check_cadence(hp, hp.updates_per_step, algo, where)
    if hp.overlap_updates and not (algo.off_policy and hp.vec_env == "subproc" and hp.n_envs > 1):
        raise ZooError(f"{where}: overlap_updates runs an off-policy learner's updates while its subprocess envs "
                       f"step; it needs an off-policy algorithm, vec_env: subproc and n_envs of 2 or more "
                       f"({algo.name}, vec_env: {hp.vec_env}, n_envs: {hp.n_envs})")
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
    accepted = inspect.signature(policies[hp.policy].__init__).parameters
    for key in hp.policy_kwargs.model_dump(exclude_none=True):
        if key not in accepted:
            owner = algo.cls if hp.backend == "sb3" else f"SBX's {algo.cls}"
            hint = " (it is SBX's: set backend: sbx)" if key in ("layer_norm", "dropout_rate") else ""
            raise ZooError(f"{where}: policy_kwargs.{key} is not an option of {owner}'s "
                           f"{hp.policy}{hint}; remove it")
    if hp.replay_buffer_kwargs is not None and hp.replay_buffer_class is None:
        raise ZooError(f"{where}: replay_buffer_kwargs needs replay_buffer_class: HerReplayBuffer")
    return hp


def _check_cadence(hp: Hyperparams, ups: float, algo: Algo, where: str) -> None:
    if not algo.off_policy:
        raise ZooError(f"{where}: updates_per_step is for off-policy algorithms; {algo.name} updates "
                       f"once per rollout (set n_steps and n_epochs instead)")
    both = sorted({"train_freq", "gradient_steps"} & hp.model_fields_set)
    if both:
        raise ZooError(f"{where}: set updates_per_step or {' and '.join(both)}, not both "
                       f"(updates_per_step is the same cadence, counted per env step)")
    if not cadences.attainable(ups, hp.n_envs):
        raise ZooError(f"{where}: updates_per_step {ups:g} is below "
                       f"1/{cadences.MAX_TRAIN_FREQ * hp.n_envs} per env step with n_envs {hp.n_envs}; raise it")


class TabularHyperparams(Strict):
    """One grid world's block in ``hyperparams/<tabular algo>.yml``."""

    n_timesteps: Annotated[int, Field(gt=0)] = 1
    alpha: Annotated[float, Field(gt=0, le=1)] = 0.5
    gamma: Annotated[float, Field(gt=0, le=1)] | None = None  # default: the task's own
    n: Annotated[int, Field(gt=0)] = 3
    lam: Annotated[float, Field(ge=0, le=1)] = 0.8
    exploration: ExplorationConfig = ExplorationConfig()
    eval_freq: Annotated[int, Field(gt=0)] = 5_000
    eval_episodes: Annotated[int, Field(gt=0)] = 10
    shaping: ShapingConfig | None = None
    stop_when: StopWhen | None = None

    def as_data(self) -> dict[str, Any]:
        """The config as data, every setting with its value."""
        return self.model_dump(mode="json", exclude_none=True)


def model_for(algo: Algo) -> type[BaseModel]:
    """The schema of ``algo``'s blocks."""
    return TabularHyperparams if algo.tabular else Hyperparams


def validate(block: Any, algo: Algo, where: str) -> Hyperparams | TabularHyperparams:
    """Validate one config block for ``algo``; ``where`` names the file and task for errors."""
    if not isinstance(block, dict):
        raise ZooError(f"{where}: expected a mapping of hyperparameters, got {type(block).__name__}")
    if algo.tabular:
        return _validate_tabular(block, where)
    return _validate_deep(block, algo, where)


def first_error(exc: ValidationError, where: str) -> ZooError:
    err = exc.errors()[0]
    loc = ".".join(str(p) for p in err["loc"] if not isinstance(p, int) or len(err["loc"]) == 1)
    return ZooError(f"{where}: {loc}: {err['msg']} (got {err.get('input')!r})")


def _validate_tabular(block: dict[str, Any], where: str) -> TabularHyperparams:
    check_known(block, TabularHyperparams, where)
    try:
        return TabularHyperparams.model_validate(block)
    except ValidationError as exc:
        raise first_error(exc, where) from None
