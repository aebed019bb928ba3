"""Domain randomisation for every MuJoCo-based task: one wrapper that, at each reset, scales the
physics model's own values (body masses, geom friction, joint damping, actuator gains, gravity) by
factors drawn from named distributions, and adds observation noise, action noise, action latency and
observation delay. The model's nominal arrays are copied once and written back before every draw
and on ``close``, so nothing drifts; the factors of the episode are in ``info["randomize"]``.

It reaches the ``mujoco.MjModel`` of Gymnasium MuJoCo, Gymnasium-Robotics (Fetch, Shadow hand,
Adroit) and dm_control (through its physics) alike. Each physical parameter gets one factor per
episode, applied to every element whose name matches its pattern (``match``, fnmatch), as the
robustness sweep varies it."""

from __future__ import annotations

import fnmatch
from collections import deque
from dataclasses import dataclass
from typing import Any

import gymnasium as gym
import numpy as np

from tasks.registry import TaskError

PHYSICAL = ("mass", "friction", "damping", "actuator_gain", "gravity")
PLURAL = {"body": "bodies", "geom": "geoms", "joint": "joints", "actuator": "actuators"}


@dataclass(frozen=True)
class Factor:
    """A multiplicative factor around the model's own value, drawn once per episode."""

    low: float
    high: float
    dist: str = "uniform"
    match: str = "*"  # names of the bodies, geoms, joints or actuators it scales

    def sample(self, rng: np.random.Generator) -> float:
        if self.low == self.high:
            return float(self.low)
        if self.dist == "log-uniform":
            return float(np.exp(rng.uniform(np.log(self.low), np.log(self.high))))
        return float(rng.uniform(self.low, self.high))


@dataclass(frozen=True)
class Randomization:
    mass: Factor | None = None
    friction: Factor | None = None
    damping: Factor | None = None
    actuator_gain: Factor | None = None
    gravity: Factor | None = None
    obs_noise: float = 0.0  # std of Gaussian noise added to the observation (its own units)
    action_noise: float = 0.0  # std of Gaussian noise, as a fraction of half the action range
    action_delay: int = 0  # steps between the policy's action and the one applied
    obs_delay: int = 0  # steps by which the observation the policy sees is late


def mujoco_model(env: gym.Env, task: str) -> Any:
    """The ``mujoco.MjModel`` under ``env``, or a TaskError for a task that has none."""
    import mujoco

    inner = env.unwrapped
    model = getattr(inner, "model", None)
    if isinstance(model, mujoco.MjModel):
        return model
    physics = getattr(getattr(inner, "_env", None), "physics", None)  # dm_control through shimmy
    if physics is not None:
        return physics.model.ptr
    raise TaskError(f"randomize: {task} does not run on MuJoCo, so its physics cannot be randomised; "
                    f"remove the randomize block (it applies to the MuJoCo, Fetch, hand, Adroit and "
                    f"dm_control tasks)")


def _names(model: Any, kind: int, count: int) -> list[str]:
    import mujoco

    return [mujoco.mj_id2name(model, kind, i) or "" for i in range(count)]


def _select(names: list[str], pattern: str, what: str, task: str, skip_first: bool = False) -> np.ndarray:
    idx = [i for i, n in enumerate(names) if fnmatch.fnmatch(n, pattern) and not (skip_first and i == 0)]
    if not idx:
        shown = ", ".join(n for n in names[1 if skip_first else 0:][:12] if n)
        if not shown:
            raise TaskError(f"randomize: {task} has no named {PLURAL[what]} to scale (Fetch moves its arm by "
                            f"mocap, not actuators); remove that parameter")
        raise TaskError(f"randomize: no {what} of {task} matches {pattern!r}; its {PLURAL[what]}: {shown}")
    return np.asarray(idx)


class _Target:
    """One array slice of the model that a factor scales, with its nominal values."""

    def __init__(self, array: np.ndarray, index: Any) -> None:
        self.array, self.index = array, index
        self.nominal = array[index].copy()

    def scale(self, factor: float) -> None:
        self.array[self.index] = self.nominal * factor

    def restore(self) -> None:
        self.array[self.index] = self.nominal


def _targets(model: Any, spec: Randomization, task: str) -> dict[str, list[_Target]]:
    import mujoco

    found: dict[str, list[_Target]] = {}
    if spec.mass is not None:
        bodies = _select(_names(model, mujoco.mjtObj.mjOBJ_BODY, model.nbody), spec.mass.match, "body", task, True)
        found["mass"] = [_Target(model.body_mass, bodies), _Target(model.body_inertia, bodies)]
    if spec.friction is not None:
        geoms = _select(_names(model, mujoco.mjtObj.mjOBJ_GEOM, model.ngeom), spec.friction.match, "geom", task)
        found["friction"] = [_Target(model.geom_friction, geoms)]
    if spec.damping is not None:
        joints = _select(_names(model, mujoco.mjtObj.mjOBJ_JOINT, model.njnt), spec.damping.match, "joint", task)
        width = {0: 6, 1: 3, 2: 1, 3: 1}  # free, ball, slide, hinge
        dofs = [d for j in joints for d in range(model.jnt_dofadr[j], model.jnt_dofadr[j] + width[model.jnt_type[j]])]
        found["damping"] = [_Target(model.dof_damping, np.asarray(dofs))]
    if spec.actuator_gain is not None:
        acts = _select(_names(model, mujoco.mjtObj.mjOBJ_ACTUATOR, model.nu), spec.actuator_gain.match,
                       "actuator", task)
        # a position servo's stiffness is both gain (kp) and bias (-kp): scale both, as its gain
        found["actuator_gain"] = [_Target(model.actuator_gainprm, (acts, 0)),
                                  _Target(model.actuator_biasprm, (acts, 1))]
    if spec.gravity is not None:
        found["gravity"] = [_Target(model.opt.gravity, slice(None))]
    return found


class Randomized(gym.Wrapper):
    """``spec`` applied to ``env`` each episode; the draws come from the wrapper's own generator
    (seeded by ``reset(seed=...)``), so the env's own randomness (goals, initial poses) is untouched."""

    def __init__(self, env: gym.Env, spec: Randomization, task: str) -> None:
        super().__init__(env)
        self.config = spec
        self.targets = _targets(mujoco_model(env, task), spec, task)  # Atari and grid worlds: refused
        self.rng = np.random.default_rng()
        self.values: dict[str, float] = {}
        self.actions: deque = deque()
        self.observations: deque = deque()
        space = env.observation_space
        self.obs_shape = (space["observation"] if isinstance(space, gym.spaces.Dict) else space).shape
        act = env.action_space
        self.noisy_actions = bool(spec.action_noise) and isinstance(act, gym.spaces.Box)
        if spec.action_noise and isinstance(act, gym.spaces.Box):
            self.action_scale = (spec.action_noise * (act.high - act.low) / 2).astype(np.float64)
            self.action_low, self.action_high = act.low, act.high

    def restore(self) -> None:
        for targets in self.targets.values():
            for target in targets:
                target.restore()

    def _noisy(self, obs: Any) -> Any:
        if not self.config.obs_noise:
            return obs
        noise = self.rng.standard_normal(self.obs_shape)
        noise *= self.config.obs_noise
        if isinstance(obs, dict):  # the goals stay exact: HER recomputes rewards from them
            return {**obs, "observation": obs["observation"] + noise}
        return obs + noise.astype(obs.dtype, copy=False)

    def _seen(self, obs: Any) -> Any:
        self.observations.append(obs)
        return self.observations[0] if len(self.observations) > self.config.obs_delay else obs

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        if seed is not None:
            self.rng = np.random.default_rng([seed, 0x5EED])
        self.restore()
        self.values = {}
        for name, targets in self.targets.items():
            factor = getattr(self.config, name)
            self.values[name] = factor.sample(self.rng)
            for target in targets:
                target.scale(self.values[name])
        obs, info = self.env.reset(seed=seed, options=options)
        space = self.env.action_space
        self.actions = deque([np.zeros(space.shape or (), space.dtype or np.float64)] * self.config.action_delay)
        self.observations = deque([obs] * self.config.obs_delay, maxlen=self.config.obs_delay + 1)
        info["randomize"] = dict(self.values)
        return self._noisy(self._seen(obs)), info

    def step(self, action: Any):
        if self.noisy_actions:
            space = self.env.action_space
            noise = self.rng.standard_normal(space.shape)
            noise *= self.action_scale
            noise += action
            np.minimum(noise, self.action_high, out=noise)  # np.clip costs several times more on small arrays
            np.maximum(noise, self.action_low, out=noise)
            action = noise.astype(space.dtype, copy=False)
        if self.config.action_delay:
            self.actions.append(action)
            action = self.actions.popleft()
        obs, reward, terminated, truncated, info = self.env.step(action)
        info["randomize"] = self.values  # a new dict each episode, never changed within one
        return self._noisy(self._seen(obs)), reward, terminated, truncated, info

    def close(self) -> None:
        self.restore()
        super().close()
