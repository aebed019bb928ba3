"""The nested sections of a config block (``policy_kwargs``, ``normalize``, ``replay_buffer_kwargs``,
``shaping``, ``randomize``, ``stop_when``, ``demos``, a tabular ``exploration``) as pydantic models, and the
field types the blocks share. ``zoo.config.schema`` puts them together into the blocks."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from zoo.config.algos import ACTIVATIONS

PositiveInt = Annotated[int, Field(gt=0)]
NonNegInt = Annotated[int, Field(ge=0)]
UnitFloat = Annotated[float, Field(ge=0.0, le=1.0)]
PositiveFloat = Annotated[float, Field(gt=0.0)]


class Strict(BaseModel):
    """Every config model: an unknown key is an error (``extra="forbid"``), and a block never changes."""

    model_config = ConfigDict(extra="forbid", frozen=True)


class PolicyKwargs(Strict):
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


class HerKwargs(Strict):
    """``replay_buffer_kwargs`` of SB3's ``HerReplayBuffer``."""

    n_sampled_goal: PositiveInt = 4
    goal_selection_strategy: Literal["future", "final", "episode"] = "future"
    copy_info_dict: bool | None = None


class NormalizeKwargs(Strict):
    """Options of SB3's ``VecNormalize``."""

    norm_obs: bool = True
    norm_reward: bool = True
    clip_obs: Annotated[float, Field(gt=0)] = 10.0
    clip_reward: Annotated[float, Field(gt=0)] = 10.0


class ShapingConfig(Strict):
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


class FactorConfig(Strict):
    """One physical parameter of ``randomize:``: a factor around the model's own value."""

    range: tuple[Annotated[float, Field(gt=0)], Annotated[float, Field(gt=0)]]
    dist: Literal["uniform", "log-uniform"] = "uniform"
    match: str = "*"

    @model_validator(mode="after")
    def _ordered(self) -> FactorConfig:
        if self.range[0] > self.range[1]:
            raise ValueError(f"range {list(self.range)}: give [low, high] with low <= high")
        return self


class RandomizeConfig(Strict):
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


class StopWhen(Strict):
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


class DemosConfig(Strict):
    """``demos:`` of an off-policy config: every batch draws ``share`` of its transitions from the
    local Minari dataset ``dataset`` (written by ``zoo demos``) and the rest from the run's own
    replay buffer; 0.5 is RLPD's symmetric sampling. The dataset must be of the task's env (its id,
    observation and action shapes), checked before training starts."""

    dataset: str
    share: Annotated[float, Field(gt=0.0, le=1.0)] = 0.5
    # before the first env step of a new run, this many gradient steps of the actor alone on the
    # dataset, maximising the likelihood of its actions (behaviour cloning; SAC and TQC)
    bc_steps: NonNegInt = 0
    # for the first this many env steps of a new run, the actor is held at its cloned weights while
    # the critics learn (SAC and TQC); 0: the actor learns from the first update
    critic_warmup_steps: NonNegInt = 0
    # throughout training, after each of the learner's gradient updates, this many behaviour-cloning
    # steps of the actor on the dataset (SAC and TQC): a demonstration term beside the RL loss, as
    # Nair et al. 2018 add one, so the actor stays near the demonstrations while the critics learn
    bc_steps_per_update: NonNegInt = 0
    # those cloning steps clone only the demonstrated actions the critics value above the actor's own
    # (Nair et al. 2018's Q-filter; SAC): where RL has found better than the demonstrations, it may keep it
    # (None is off, as false is: a config without the key keeps the hash its record was made with)
    q_filter: bool | None = None
    # the actor's own loss: SAC's (None, "sac": follow the critics' gradient through sampled actions)
    # or "awac" (advantage-weighted regression onto the batch's actions, Nair et al. 2020; SBX SAC),
    # whose weights exp(A / awac_lambda) are normalised over each batch (awac_lambda: 1.0 unless set)
    actor_loss: Literal["sac", "awac"] | None = None
    awac_lambda: Annotated[float, Field(gt=0.0)] | None = None
    # "standardised": each batch's advantages divided by their standard deviation before the weights,
    # so awac_lambda is in standard deviations and means the same whatever the reward's scale and
    # however the critics' values grow (None: as they are, AWAC's own; lambda in the reward's units)
    awac_advantage: Literal["raw", "standardised"] | None = None
    # each transition's exp(A / awac_lambda) capped at this before the batch's normalisation (AWR and
    # CRR cap theirs at 20), so one outlying critic value cannot take a batch's weight (None: no cap)
    awac_max_weight: Annotated[float, Field(gt=1.0)] | None = None

    @model_validator(mode="after")
    def _filter_needs_cloning(self) -> DemosConfig:
        if self.q_filter and not self.bc_steps_per_update:
            raise ValueError("q_filter filters the cloning steps of bc_steps_per_update: set that too, "
                             "or drop q_filter")
        for key in ("awac_lambda", "awac_advantage", "awac_max_weight"):
            if getattr(self, key) is not None and self.actor_loss != "awac":
                raise ValueError(f"{key} shapes the weights of actor_loss: awac; set that too, or drop {key}")
        return self


class ExplorationConfig(Strict):
    kind: Literal["epsilon", "decay", "softmax"] = "decay"
    epsilon: Annotated[float, Field(ge=0, le=1)] = 1.0
    epsilon_final: Annotated[float, Field(ge=0, le=1)] = 0.0
    decay_fraction: Annotated[float, Field(gt=0, le=1)] = 0.7
    temperature: Annotated[float, Field(gt=0)] = 1.0
