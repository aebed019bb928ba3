"""A finite MDP with its tables exposed (P[s, a, s'], R[s, a, s'], terminal[s]) and a Gymnasium
env that samples from them, so exact methods and learners see the very same problem."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np

ARROWS = {"up": "↑", "right": "→", "down": "↓", "left": "←"}
MOVES = {"up": (-1, 0), "right": (0, 1), "down": (1, 0), "left": (0, -1)}


@dataclass(frozen=True)
class MDP:
    """Tabular MDP.

    :param P: transition probabilities, shape (S, A, S); rows sum to 1 for non-terminal states.
    :param R: expected reward of each transition, shape (S, A, S): the task's true reward.
    :param terminal: states where the episode ends (their value is 0).
    :param start: the start state.
    :param gamma: the task's discount.
    :param actions: action names, in index order.
    :param cells: (row, col) of each state on the board, for pictures and distance potentials.
    :param goal: the goal cell, for distance potentials.
    :param terms: named extra reward terms with R's shape (e.g. ``coin``), for shaping.
    :param max_steps: time limit of the env (not part of the MDP the solvers see).
    :param shape: board (rows, cols).
    :param walls: cells that cannot be entered, for pictures.
    """

    P: np.ndarray
    R: np.ndarray
    terminal: np.ndarray
    start: int
    gamma: float
    actions: tuple[str, ...]
    cells: tuple[tuple[int, int], ...]
    goal: tuple[int, int]
    max_steps: int
    shape: tuple[int, int]
    terms: dict[str, np.ndarray] = field(default_factory=dict)
    walls: tuple[tuple[int, int], ...] = ()
    labels: dict[tuple[int, int], str] = field(default_factory=dict)

    @property
    def n_states(self) -> int:
        return self.P.shape[0]

    @property
    def n_actions(self) -> int:
        return self.P.shape[1]


def check(mdp: MDP) -> MDP:
    """Catch table mistakes at registration: shapes agree and every row is a distribution."""
    S, A, S2 = mdp.P.shape
    assert S == S2 and mdp.R.shape == mdp.P.shape and mdp.terminal.shape == (S,)
    assert np.allclose(mdp.P.sum(axis=2), 1.0), "each P[s, a] must sum to 1"
    assert all(t.shape == mdp.R.shape for t in mdp.terms.values())
    return mdp


class TabularEnv(gym.Env):
    """Samples an MDP's tables: Discrete states, Discrete actions, reward from R, terms in info
    (``info["reward_<term>"]``), termination on terminal states, truncation at ``max_steps``."""

    metadata = {"render_modes": ["rgb_array"]}

    def __init__(self, mdp: MDP, render_mode: str | None = None) -> None:
        self.mdp = mdp
        self.observation_space = gym.spaces.Discrete(mdp.n_states)
        self.action_space = gym.spaces.Discrete(mdp.n_actions)
        self.render_mode = render_mode
        self.state = mdp.start
        self.steps = 0

    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[int, dict]:
        super().reset(seed=seed)
        self.state, self.steps = self.mdp.start, 0
        return self.state, {}

    def step(self, action: Any) -> tuple[int, SupportsFloat, bool, bool, dict[str, Any]]:
        s, a = self.state, int(action)
        s2 = int(self.np_random.choice(self.mdp.n_states, p=self.mdp.P[s, a]))
        reward = float(self.mdp.R[s, a, s2])
        info = {f"reward_{k}": float(v[s, a, s2]) for k, v in self.mdp.terms.items()}
        self.state, self.steps = s2, self.steps + 1
        terminated = bool(self.mdp.terminal[s2])
        return s2, reward, terminated, self.steps >= self.mdp.max_steps and not terminated, info

    def render(self) -> np.ndarray:
        """The board as an RGB image: walls dark, labelled cells tinted, the agent red."""
        rows, cols = self.mdp.shape
        scale = 24
        img = np.full((rows * scale, cols * scale, 3), 235, dtype=np.uint8)
        tint = {"S": (200, 220, 255), "E": (190, 240, 190), "M": (60, 60, 60), "P": (255, 230, 140),
                "C": (255, 215, 0), "F": (190, 240, 190)}
        for (r, c), label in self.mdp.labels.items():
            img[r * scale:(r + 1) * scale, c * scale:(c + 1) * scale] = tint.get(label, (200, 200, 200))
        for r, c in self.mdp.walls:
            img[r * scale:(r + 1) * scale, c * scale:(c + 1) * scale] = (90, 90, 90)
        r, c = self.mdp.cells[self.state]
        img[r * scale + 6:(r + 1) * scale - 6, c * scale + 6:(c + 1) * scale - 6] = (220, 40, 40)
        return img
