"""Checkpoints as data: replay buffers as arrays, RNG states as JSON, the newest two kept."""

from __future__ import annotations

import random
from pathlib import Path

import numpy as np
import pytest
import torch
from gymnasium import spaces
from stable_baselines3.common.buffers import DictReplayBuffer, ReplayBuffer

import tasks
from zoo import checkpoint, config, runs
from zoo.algos import get_algo
from zoo.envs import make_vec_env
from zoo.model import build_model


def _filled(cls, obs_space, n: int = 7):
    buffer = cls(buffer_size=50, observation_space=obs_space, action_space=spaces.Box(-1, 1, (2,)))
    rng = np.random.default_rng(0)
    for _ in range(n):
        obs = obs_space.sample()
        buffer.add(obs, obs, rng.uniform(-1, 1, (1, 2)), rng.normal(size=1), np.array([False]), [{}])
    return buffer


@pytest.mark.parametrize("cls, obs_space", [
    (ReplayBuffer, spaces.Box(-1, 1, (3,))),
    (DictReplayBuffer, spaces.Dict({"observation": spaces.Box(-1, 1, (3,)), "desired_goal": spaces.Box(-1, 1, (2,))})),
])
def test_a_replay_buffer_survives_the_round_trip(cls, obs_space, tmp_path: Path) -> None:
    saved = _filled(cls, obs_space)
    checkpoint.save_buffer(saved, tmp_path / checkpoint.BUFFER)
    loaded = _filled(cls, obs_space, n=0)
    checkpoint.load_buffer(loaded, tmp_path / checkpoint.BUFFER)
    assert (loaded.pos, loaded.full) == (saved.pos, saved.full) == (7, False)
    for name, array in checkpoint._arrays(saved).items():
        assert np.array_equal(checkpoint._arrays(loaded)[name], array), name
    assert (tmp_path / checkpoint.BUFFER).stat().st_size < 10_000  # the filled part only


def test_rng_states_come_back_exactly() -> None:
    state = checkpoint.rng_state()
    draws = random.random(), np.random.rand(), torch.rand(1).item()
    checkpoint.set_rng_state(state)
    assert (random.random(), np.random.rand(), torch.rand(1).item()) == draws


def test_the_newest_two_are_kept_and_the_model_saved_with_its_statistics(tmp_path: Path) -> None:
    hp = config.load("inverted-pendulum", "ppo", ["n_steps=64", "batch_size=64"])
    assert hp.normalize  # the case where statistics must travel with the model
    env = make_vec_env(tasks.get("inverted-pendulum"), hp, seed=0)
    model = build_model(get_algo("ppo"), hp, env, seed=0, device="cpu")
    for step in (100, 200, 300):
        model.num_timesteps = step
        checkpoint.save(tmp_path, model, {"last_eval": step})
    assert sorted(p.name for p in (tmp_path / checkpoint.FOLDER).iterdir()) == ["latest", "step-200", "step-300"]
    newest = checkpoint.latest(tmp_path)
    assert checkpoint.step_of(newest) == 300 and (newest / runs.VECNORMALIZE).is_file()
    assert checkpoint.restore(newest, model) == {"last_eval": 300, "step": 300}
    checkpoint.save_model(model, tmp_path, runs.BEST_MODEL)
    assert (tmp_path / runs.BEST_MODEL).is_file() and runs.stats_file(tmp_path, runs.BEST_MODEL).is_file()
    env.close()
