"""Tabular reinforcement learning on the grid worlds: the exact solvers (value and policy
iteration on the P, R tables) and the sampling learners of the course notes (Q-learning, SARSA,
Monte Carlo control, n-step SARSA, SARSA(lambda)) with epsilon-greedy (constant or decaying) or
softmax exploration."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Literal

import gymnasium as gym
import numpy as np

from tasks.grids.mdp import MDP

Hook = Callable[[int, np.ndarray], None]  # called as hook(step, Q) at the end of each episode


def discounted_return(rewards: Sequence[float], gamma: float) -> float:
    """G = r_1 + gamma r_2 + gamma^2 r_3 + ... (the notes' return)."""
    return float(sum(r * gamma**k for k, r in enumerate(rewards)))


def greedy(Q: np.ndarray) -> np.ndarray:
    """argmax with a fixed tie-break (the first of equal values), so equal Q give equal policies."""
    return np.argmax(np.round(Q, 9), axis=1)


def optimal_policy(mdp: MDP, Q: np.ndarray, sweeps: int = 10_000) -> np.ndarray:
    """A greedy policy for Q that also finishes: among the optimal actions of each state, the one
    that reaches a terminal state in the fewest expected steps. Without it, gamma = 1 worlds with
    free moves (the chain) tie "stay" with "go" and the first-index tie-break never arrives."""
    best = np.isclose(Q, Q.max(axis=1, keepdims=True), atol=1e-9)
    never = 1e9  # "does not finish", finite so that 0 * never stays 0 in the expectation
    steps = np.where(mdp.terminal, 0.0, never)
    for _ in range(sweeps):
        expected = np.where(best, np.einsum("sat,t->sa", mdp.P, steps), np.inf)
        new = np.where(mdp.terminal, 0.0, np.minimum(never, 1.0 + expected.min(axis=1)))
        if np.allclose(new, steps):
            break
        steps = new
    return np.argmin(np.where(best, np.einsum("sat,t->sa", mdp.P, steps), np.inf), axis=1)


def q_values(mdp: MDP, V: np.ndarray, R: np.ndarray | None = None, gamma: float | None = None) -> np.ndarray:
    R = mdp.R if R is None else R
    gamma = mdp.gamma if gamma is None else gamma
    V = np.where(mdp.terminal, 0.0, V)
    Q = np.einsum("sat,sat->sa", mdp.P, R + gamma * V[None, None, :])
    Q[mdp.terminal] = 0.0
    return Q


def value_iteration(mdp: MDP, R: np.ndarray | None = None, gamma: float | None = None,
                    theta: float = 1e-10, max_sweeps: int = 100_000) -> tuple[np.ndarray, np.ndarray]:
    """V* and a greedy pi* by repeated Bellman optimality backups until the change is < theta."""
    V = np.zeros(mdp.n_states)
    for _ in range(max_sweeps):
        new = q_values(mdp, V, R, gamma).max(axis=1)
        if np.max(np.abs(new - V)) < theta:
            V = new
            break
        V = new
    return V, optimal_policy(mdp, q_values(mdp, V, R, gamma))


def evaluate_policy(mdp: MDP, pi: np.ndarray, R: np.ndarray | None = None, gamma: float | None = None,
                    theta: float = 1e-10, max_sweeps: int = 100_000) -> np.ndarray:
    """V^pi of a deterministic policy, by iterative policy evaluation."""
    V = np.zeros(mdp.n_states)
    rows = np.arange(mdp.n_states)
    for _ in range(max_sweeps):
        new = q_values(mdp, V, R, gamma)[rows, pi]
        if np.max(np.abs(new - V)) < theta:
            return new
        V = new
    return V


def _shortest_way_out(mdp: MDP, sweeps: int = 10_000) -> np.ndarray:
    """The policy that reaches a terminal state in the fewest expected steps, rewards aside: a
    proper policy, so that evaluating it converges even at gamma 1 (a policy that never ends, such
    as the maze's immediate-reward greedy one, would take every sweep ``evaluate_policy`` allows)."""
    steps = np.zeros(mdp.n_states)
    for _ in range(sweeps):
        cost = 1.0 + np.einsum("sat,t->sa", mdp.P, steps)
        new = np.where(mdp.terminal, 0.0, cost.min(axis=1))
        if np.allclose(new, steps, atol=1e-9, rtol=0):
            break
        steps = new
    return np.argmin(np.round(cost, 9), axis=1)


def policy_iteration(mdp: MDP, R: np.ndarray | None = None, gamma: float | None = None,
                     max_rounds: int = 1_000) -> tuple[np.ndarray, np.ndarray]:
    """Evaluate, improve greedily, repeat until the policy is stable. Starts from the shortest way
    out (``_shortest_way_out``), a policy whose evaluation converges."""
    pi = _shortest_way_out(mdp)
    for _ in range(max_rounds):
        V = evaluate_policy(mdp, pi, R, gamma)
        Q = q_values(mdp, V, R, gamma)
        better = greedy(Q)
        # keep the current action where it is already as good (no flip-flopping between ties)
        keep = np.isclose(Q[np.arange(mdp.n_states), pi], Q.max(axis=1), atol=1e-9)
        new = np.where(keep, pi, better)
        if np.array_equal(new, pi):
            return V, optimal_policy(mdp, Q)
        pi = new
    return V, optimal_policy(mdp, Q)


@dataclass(frozen=True)
class Exploration:
    """How a learner picks actions from Q while learning.

    ``epsilon``: epsilon-greedy with a constant epsilon; ``decay``: epsilon falls linearly from
    ``epsilon`` to ``epsilon_final`` over ``decay_fraction`` of training; ``softmax``: Boltzmann
    over Q / ``temperature``.
    """

    kind: Literal["epsilon", "decay", "softmax"] = "decay"
    epsilon: float = 1.0
    epsilon_final: float = 0.05
    decay_fraction: float = 0.5
    temperature: float = 1.0

    def act(self, q: np.ndarray, progress: float, rng: np.random.Generator) -> int:
        if self.kind == "softmax":
            z = (q - q.max()) / self.temperature
            p = np.exp(z) / np.exp(z).sum()
            return int(rng.choice(len(q), p=p))
        eps = self.epsilon
        if self.kind == "decay":
            frac = min(1.0, progress / max(self.decay_fraction, 1e-9))
            eps = self.epsilon + frac * (self.epsilon_final - self.epsilon)
        if rng.random() < eps:
            return int(rng.integers(len(q)))
        best = np.flatnonzero(q == q.max())
        return int(rng.choice(best))


@dataclass(frozen=True)
class Learner:
    """The hyperparameters the sampling learners share."""

    steps: int
    alpha: float = 0.1
    gamma: float = 0.99
    n: int = 3  # n-step SARSA
    lam: float = 0.8  # SARSA(lambda)
    explore: Exploration = Exploration()


def _start(env: gym.Env, seed: int) -> tuple[np.random.Generator, np.ndarray]:
    """A learner's random generator and its all-zero Q table for ``env``."""
    obs, act = env.observation_space, env.action_space
    assert isinstance(obs, gym.spaces.Discrete) and isinstance(act, gym.spaces.Discrete)  # a TabularEnv's
    return np.random.default_rng(seed), np.zeros((int(obs.n), int(act.n)))


def _episodes(env: gym.Env, Q: np.ndarray, cfg: Learner, rng: np.random.Generator, seed: int):
    """Yield (step, state, action, reward, next state, terminated, episode over) along the way."""
    step, episode = 0, 0
    while step < cfg.steps:
        s, _ = env.reset(seed=seed + episode)
        episode += 1
        done = False
        a = cfg.explore.act(Q[s], step / cfg.steps, rng)
        while not done and step < cfg.steps:
            s2, r, terminated, truncated, _ = env.step(a)
            step += 1
            done = terminated or truncated or step >= cfg.steps
            a2 = cfg.explore.act(Q[s2], step / cfg.steps, rng)
            yield step, s, a, float(r), s2, terminated, done, a2
            s, a = s2, a2


def _td_control(env: gym.Env, cfg: Learner, seed: int, hook: Hook | None,
                next_value: Callable[[np.ndarray, int, int], float]) -> np.ndarray:
    """One-step TD control: Q(s,a) += alpha (r + gamma next_value(Q, s', a') - Q(s,a))."""
    rng, Q = _start(env, seed)
    for step, s, a, r, s2, terminated, done, a2 in _episodes(env, Q, cfg, rng, seed):
        target = r + (0.0 if terminated else cfg.gamma * next_value(Q, s2, a2))
        Q[s, a] += cfg.alpha * (target - Q[s, a])
        if done and hook:
            hook(step, Q)
    return Q


def q_learning(env: gym.Env, cfg: Learner, seed: int = 0, hook: Hook | None = None) -> np.ndarray:
    """Off-policy TD control: bootstrap from the best next action, max_a' Q(s', a')."""
    return _td_control(env, cfg, seed, hook, lambda Q, s2, a2: Q[s2].max())


def sarsa(env: gym.Env, cfg: Learner, seed: int = 0, hook: Hook | None = None) -> np.ndarray:
    """On-policy TD control: bootstrap from the action actually taken next, Q(s', a')."""
    return _td_control(env, cfg, seed, hook, lambda Q, s2, a2: Q[s2, a2])


def sarsa_lambda(env: gym.Env, cfg: Learner, seed: int = 0, hook: Hook | None = None) -> np.ndarray:
    """SARSA(lambda) with replacing eligibility traces (backward-view TD(lambda) control)."""
    rng, Q = _start(env, seed)
    E = np.zeros_like(Q)
    for step, s, a, r, s2, terminated, done, a2 in _episodes(env, Q, cfg, rng, seed):
        delta = r + (0.0 if terminated else cfg.gamma * Q[s2, a2]) - Q[s, a]
        E[s] = 0.0
        E[s, a] = 1.0
        Q += cfg.alpha * delta * E
        E *= cfg.gamma * cfg.lam
        if done:
            E[:] = 0.0
            if hook:
                hook(step, Q)
    return Q


def n_step_sarsa(env: gym.Env, cfg: Learner, seed: int = 0, hook: Hook | None = None) -> np.ndarray:
    """n-step SARSA: each update uses n rewards, then bootstraps from Q."""
    rng, Q = _start(env, seed)
    window: list[tuple[int, int, float]] = []
    for step, s, a, r, s2, terminated, done, a2 in _episodes(env, Q, cfg, rng, seed):
        window.append((s, a, r))
        while window and (len(window) == cfg.n or done):
            # bootstrap from Q unless the episode really ended (a time limit still bootstraps)
            tail = 0.0 if terminated else cfg.gamma ** len(window) * Q[s2, a2]
            G = sum(cfg.gamma**k * rk for k, (_, _, rk) in enumerate(window)) + tail
            s0, a0, _ = window.pop(0)
            Q[s0, a0] += cfg.alpha * (G - Q[s0, a0])
        if done and hook:
            hook(step, Q)
    return Q


def mc_control(env: gym.Env, cfg: Learner, seed: int = 0, hook: Hook | None = None) -> np.ndarray:
    """Every-visit on-policy Monte Carlo control with a constant step size alpha."""
    rng, Q = _start(env, seed)
    episode: list[tuple[int, int, float]] = []
    for step, s, a, r, _s2, _terminated, done, _ in _episodes(env, Q, cfg, rng, seed):
        episode.append((s, a, r))
        if done:
            G = 0.0
            for s0, a0, r0 in reversed(episode):
                G = r0 + cfg.gamma * G
                Q[s0, a0] += cfg.alpha * (G - Q[s0, a0])
            episode.clear()
            if hook:
                hook(step, Q)
    return Q


def rollout_return(env: gym.Env, pi: np.ndarray, seed: int = 0) -> tuple[float, int]:
    """The undiscounted true return and length of one greedy episode (the env's time limit holds)."""
    s, _ = env.reset(seed=seed)
    total, steps, done = 0.0, 0, False
    while not done:
        s, r, terminated, truncated, _ = env.step(int(pi[s]))
        total, steps, done = total + float(r), steps + 1, terminated or truncated
    return total, steps
