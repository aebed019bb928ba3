"""The config schema: typed, validated blocks (pydantic, chosen for typed fields, ``extra="forbid"``
and readable errors), one model per kind of algorithm, and the checks that need the algorithm.

Names resolve through the lookup tables in ``zoo.config.algos``; nothing is evaluated. Reading and
locating ``hyperparams/`` files is ``zoo.config.loading``'s job.
"""

from __future__ import annotations

import inspect
import re
from collections.abc import Iterable
from fractions import Fraction
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from zoo.config.algos import ACTIVATIONS, NOISE_TYPES, REPLAY_BUFFERS, Algo
from zoo.core.errors import ZooError, nearest

PositiveInt = Annotated[int, Field(gt=0)]
NonNegInt = Annotated[int, Field(ge=0)]
UnitFloat = Annotated[float, Field(ge=0.0, le=1.0)]
PositiveFloat = Annotated[float, Field(gt=0.0)]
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
    layer_norm: bool | None = None  # SBX SAC/TQC: LayerNorm in the critics (as DroQ and mrl use)
    dropout_rate: Annotated[float, Field(ge=0, lt=1)] | None = None  # SBX SAC/TQC critics (DroQ)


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


class FactorConfig(_Strict):
    """One physical parameter of ``randomize:``: a factor around the model's own value."""

    range: tuple[Annotated[float, Field(gt=0)], Annotated[float, Field(gt=0)]]
    dist: Literal["uniform", "log-uniform"] = "uniform"
    match: str = "*"

    @model_validator(mode="after")
    def _ordered(self) -> FactorConfig:
        if self.range[0] > self.range[1]:
            raise ValueError(f"range {list(self.range)}: give [low, high] with low <= high")
        return self


class RandomizeConfig(_Strict):
    """``randomize:`` of a config (training envs and recordings; evaluations stay nominal): see
    ``tasks.randomize``."""

    mass: FactorConfig | None = None
    friction: FactorConfig | None = None
    damping: FactorConfig | None = None
    actuator_gain: FactorConfig | None = None
    gravity: FactorConfig | None = None
    obs_noise: Annotated[float, Field(ge=0)] = 0.0
    action_noise: Annotated[float, Field(ge=0)] = 0.0
    action_delay: Annotated[int, Field(ge=0, le=50)] = 0
    obs_delay: Annotated[int, Field(ge=0, le=50)] = 0

    def to_randomization(self):
        from tasks.randomize import PHYSICAL, Factor, Randomization

        factors = {name: Factor(f.range[0], f.range[1], f.dist, f.match)
                   for name in PHYSICAL if (f := getattr(self, name)) is not None}
        return Randomization(**factors, obs_noise=self.obs_noise, action_noise=self.action_noise,
                             action_delay=self.action_delay, obs_delay=self.obs_delay)


class StopWhen(_Strict):
    """``stop_when:``: end training once ``evaluations`` periodic evaluations in a row reach the
    threshold, on the same fresh deterministic episodes that ``evaluations.csv`` records (the
    threshold is named by its column there: ``mean_return`` or ``success_rate``), once the run
    has trained for ``minutes`` of wall-clock, or at ``steps`` env steps, whichever comes first.
    ``steps`` ends a run early while its schedules (``lin_`` learning rates and clip ranges,
    exploration) still run over ``n_timesteps``: 2M steps of a 10M config are the first 2M of
    that config's run, as a published curve read at 2M is. At either limit the run evaluates once
    more, so its last row is what it reached within the limit."""

    mean_return: float | None = None
    success_rate: UnitFloat | None = None
    evaluations: PositiveInt = 3
    minutes: PositiveFloat | None = None
    steps: PositiveInt | None = None

    @model_validator(mode="after")
    def _one_threshold(self) -> StopWhen:
        if (self.mean_return is None and self.success_rate is None and self.minutes is None
                and self.steps is None):
            raise ValueError("give a threshold: mean_return or success_rate (and optionally evaluations), "
                             "or a limit: minutes or steps")
        if self.mean_return is not None and self.success_rate is not None:
            raise ValueError("give one threshold, mean_return or success_rate, not both (to replace the "
                             "config's, set the other to null: --set stop_when.mean_return=null)")
        return self

    @property
    def column(self) -> str:
        return "mean_return" if self.mean_return is not None else "success_rate"

    @property
    def threshold(self) -> float | None:
        return self.mean_return if self.mean_return is not None else self.success_rate

    def reached(self, rows: list[dict[str, Any]]) -> bool:
        """Whether the latest ``evaluations`` rows of ``evaluations.csv`` all reach the threshold."""
        if self.threshold is None:
            return False
        recent = rows[-self.evaluations:]
        return len(recent) == self.evaluations and all(
            r.get(self.column) not in ("", None) and float(r[self.column]) >= self.threshold for r in recent)

    def out_of_time(self, trained_s: float) -> bool:
        return self.minutes is not None and trained_s >= 60.0 * self.minutes

    def out_of_steps(self, steps: int) -> bool:
        return self.steps is not None and steps >= self.steps

    def describe(self) -> str:
        return f"{self.column} >= {self.threshold:g} in {self.evaluations} evaluations in a row"

    def describe_limit(self, steps: int | None = None) -> str:
        """The limit that ended a run that has trained ``steps``: the step limit where it reached
        it, else the time limit."""
        if steps is not None and self.out_of_steps(steps):
            return f"step limit: {self.steps:,d} env steps (stop_when.steps)"
        return f"time limit: {self.minutes:g} min of wall-clock (stop_when.minutes)"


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
    randomize: RandomizeConfig | None = None  # domain randomisation of the training envs (MuJoCo tasks)
    stop_when: StopWhen | None = None  # end training early once the evaluations say it is solved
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

    def as_data(self) -> dict[str, Any]:
        """The config as data: every suite setting with its value, and the algorithm keys the config
        set (the rest are the SB3 defaults of the recorded package versions)."""
        data = self.model_dump(mode="json", exclude_none=True)
        return {k: v for k, v in data.items() if k in SUITE_KEYS or k in self.model_fields_set}


SUITE_KEYS = frozenset({
    "n_timesteps", "policy", "n_envs", "normalize", "policy_kwargs", "env_kwargs", "noise_type",
    "noise_std", "vec_env", "eval_freq", "eval_episodes", "checkpoint_freq", "checkpoint_minutes", "record_every",
    "torch_threads", "device", "backend", "updates_per_step", "shaping", "stop_when",
    "randomize",
})
MAX_TRAIN_FREQ = 1000  # updates_per_step down to 1/1000 per env step
CADENCE_TOLERANCE = 0.01  # how far the SB3 cadence may be from updates_per_step, relatively
_NESTED: dict[str, type[BaseModel]] = {"policy_kwargs": PolicyKwargs, "replay_buffer_kwargs": HerKwargs,
           "normalize": NormalizeKwargs, "shaping": ShapingConfig, "stop_when": StopWhen,
           "randomize": RandomizeConfig}


def algo_kwargs(hp: Hyperparams) -> dict[str, Any]:
    """The keys of a block that go to the algorithm's constructor, as set in the file."""
    return {k: getattr(hp, k) for k in hp.model_fields_set if k not in SUITE_KEYS}


def cadence(updates_per_step: float, n_envs: int) -> tuple[int, int]:
    """SB3's ``(train_freq, gradient_steps)`` for ``updates_per_step`` with ``n_envs`` envs.

    SB3 counts ``train_freq`` in steps of the vectorised env (``n_envs`` env steps each) and runs
    ``gradient_steps`` updates each time, so their ratio is ``updates_per_step * n_envs``. Of the
    pairs within ``CADENCE_TOLERANCE`` of that ratio, the one with the shortest ``train_freq``: an
    arbitrary float (an Optuna draw of 0.278 with 4 envs) is then 10 updates every 9 vectorised
    steps, not the exact 415 every 373, a burst of hundreds of updates after 1,492 env steps on
    the same weights, which is another schedule than the ratio says."""
    target = updates_per_step * n_envs
    for train_freq in range(1, MAX_TRAIN_FREQ + 1):
        gradient_steps = round(target * train_freq)
        if gradient_steps and abs(gradient_steps / train_freq - target) <= CADENCE_TOLERANCE * target:
            return train_freq, gradient_steps
    ratio = Fraction(target).limit_denominator(MAX_TRAIN_FREQ)  # too low: _check_cadence refuses it
    return ratio.denominator, ratio.numerator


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
        raise _first_error(exc, where) from None
    if hp.updates_per_step is not None:
        _check_cadence(hp, hp.updates_per_step, algo, where)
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
    train_freq, gradient_steps = cadence(ups, hp.n_envs)
    if abs(gradient_steps / (train_freq * hp.n_envs) - ups) > CADENCE_TOLERANCE * ups:
        raise ZooError(f"{where}: updates_per_step {ups:g} is below "
                       f"1/{MAX_TRAIN_FREQ * hp.n_envs} per env step with n_envs {hp.n_envs}; raise it")


class ExplorationConfig(_Strict):
    kind: Literal["epsilon", "decay", "softmax"] = "decay"
    epsilon: Annotated[float, Field(ge=0, le=1)] = 1.0
    epsilon_final: Annotated[float, Field(ge=0, le=1)] = 0.0
    decay_fraction: Annotated[float, Field(gt=0, le=1)] = 0.7
    temperature: Annotated[float, Field(gt=0)] = 1.0


class TabularHyperparams(_Strict):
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


def _first_error(exc: ValidationError, where: str) -> ZooError:
    err = exc.errors()[0]
    loc = ".".join(str(p) for p in err["loc"] if not isinstance(p, int) or len(err["loc"]) == 1)
    return ZooError(f"{where}: {loc}: {err['msg']} (got {err.get('input')!r})")


def _validate_tabular(block: dict[str, Any], where: str) -> TabularHyperparams:
    check_known(block, TabularHyperparams, where)
    try:
        return TabularHyperparams.model_validate(block)
    except ValidationError as exc:
        raise _first_error(exc, where) from None
