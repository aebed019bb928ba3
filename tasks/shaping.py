"""Reward shaping that never hides the task's reward.

``Shaped`` changes the reward the agent learns from and reports every shaping term in ``info``
(``reward_shaping_<term>``); the true reward stays in ``info["reward_true"]`` (recorded below any
wrapper) and the ``Monitor`` underneath keeps true episode returns, so evaluation is unshaped.

Terms: re-weighting the env's own ``reward_<term>`` terms (r += (w - 1) * term), bonuses on named
terms (r += b * term, e.g. the coin of ``coin-loop``), a success bonus, an action-magnitude
penalty, a time penalty, and potential-based shaping F = gamma * phi(s') - phi(s) (Ng, Harada &
Russell 1999) with phi = 0 at termination, which leaves the optimal policy unchanged.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, SupportsFloat, cast

import gymnasium as gym
import numpy as np


def _goal_distance(env: gym.Env, obs: Any) -> float:
    """-||achieved_goal - desired_goal|| of a goal-conditioned observation."""
    return -float(np.linalg.norm(np.asarray(obs["achieved_goal"]) - np.asarray(obs["desired_goal"])))


def _grid_distance(env: gym.Env, obs: Any) -> float:
    """-(Manhattan distance to the goal cell) of a grid-world state."""
    mdp = cast(Any, env.unwrapped).mdp  # a TabularEnv
    (r, c), (gr, gc) = mdp.cells[int(obs)], mdp.goal
    return -float(abs(r - gr) + abs(c - gc))


POTENTIALS: dict[str, Callable[[gym.Env, Any], float]] = {
    "goal-distance": _goal_distance, "grid-distance": _grid_distance,
}


@dataclass(frozen=True)
class Shaping:
    """What to add to the reward; every field defaults to no change."""

    weights: Mapping[str, float] = field(default_factory=dict)
    bonuses: Mapping[str, float] = field(default_factory=dict)
    success_bonus: float = 0.0
    action_penalty: float = 0.0
    time_penalty: float = 0.0
    potential: str | None = None

    @property
    def active(self) -> bool:
        return bool(self.weights or self.bonuses or self.success_bonus or self.action_penalty
                    or self.time_penalty or self.potential)


class Shaped(gym.Wrapper):
    """Apply a ``Shaping`` with the learner's discount ``gamma``; reports each term in ``info``
    and, at the end of an episode, ``info["shaped_return"]``."""

    def __init__(self, env: gym.Env, shaping: Shaping, gamma: float) -> None:
        super().__init__(env)
        self.shaping, self.gamma = shaping, gamma
        self.phi = POTENTIALS[shaping.potential] if shaping.potential else None
        self._last_phi = 0.0
        self._return = 0.0

    def reset(self, **kwargs: Any) -> tuple[Any, dict[str, Any]]:
        obs, info = self.env.reset(**kwargs)
        self._last_phi = self.phi(self.env, obs) if self.phi else 0.0
        self._return = 0.0
        return obs, info

    def step(self, action: Any) -> tuple[Any, SupportsFloat, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = self.env.step(action)
        cfg, terms = self.shaping, {}
        for name, weight in cfg.weights.items():
            terms[f"weight_{name}"] = (weight - 1.0) * float(info.get(f"reward_{name}", 0.0))
        for name, bonus in cfg.bonuses.items():
            terms[f"bonus_{name}"] = bonus * float(info.get(f"reward_{name}", 0.0))
        if cfg.success_bonus:
            terms["success"] = cfg.success_bonus * float(info.get("is_success", 0.0))
        if cfg.action_penalty:
            terms["action"] = -cfg.action_penalty * float(np.sum(np.square(action)))
        if cfg.time_penalty:
            terms["time"] = -cfg.time_penalty
        if self.phi is not None:
            phi = 0.0 if terminated else self.phi(self.env, obs)
            terms["potential"] = self.gamma * phi - self._last_phi
            self._last_phi = phi
        shaped = float(reward) + sum(terms.values())
        info.update({f"reward_shaping_{k}": v for k, v in terms.items()})
        self._return += shaped
        if terminated or truncated:
            info["shaped_return"] = self._return
        return obs, shaped, terminated, truncated, info


def shaped_rewards(mdp: Any, shaping: Shaping, gamma: float) -> np.ndarray:
    """The same shaping applied to a grid world's R table (for exact solvers): bonuses on its
    named terms and the grid-distance potential."""
    R = mdp.R.copy()
    for name, bonus in shaping.bonuses.items():
        R = R + bonus * mdp.terms[name]
    if shaping.time_penalty:
        R = R - shaping.time_penalty
    if shaping.potential == "grid-distance":
        gr, gc = mdp.goal
        phi = np.array([-(abs(r - gr) + abs(c - gc)) for r, c in mdp.cells], dtype=float)
        phi_next = np.where(mdp.terminal, 0.0, phi)
        R = R + gamma * phi_next[None, None, :] - phi[:, None, None]
    elif shaping.potential is not None:
        raise ValueError(f"potential {shaping.potential!r} has no table form")
    return R
