"""make_vec_env: the true reward under shaping, frozen statistics for evaluation, seeding."""

from __future__ import annotations

import numpy as np

import tasks
from zoo.config import loading
from zoo.config.algos import get_algo
from zoo.core.results import EvalResult
from zoo.learners.sb3.envs import make_vec_env
from zoo.learners.sb3.evaluate import evaluate
from zoo.learners.sb3.model import build_model
from zoo.runs import weights


def _rollout(env, steps: int = 30) -> tuple[list, list]:
    obs, rewards, infos = [env.reset()], [], []
    for _ in range(steps):
        o, r, _, info = env.step(np.stack([env.action_space.sample() for _ in range(env.num_envs)]))
        obs.append(o)
        rewards.append(r)
        infos.extend(info)
    return obs, infos


def test_shaping_changes_what_the_agent_gets_and_never_the_true_reward() -> None:
    task = tasks.get("half-cheetah")
    plain = loading.load(task.name, "sac", ["n_envs=1"])
    shaped = loading.load(task.name, "sac", ["n_envs=1", "shaping={time_penalty: 0.5}"])
    envs = [make_vec_env(task, hp, seed=3) for hp in (plain, shaped)]
    for env in envs:
        env.action_space.seed(0)
    (_, plain_infos), (_, shaped_infos) = (_rollout(env) for env in envs)
    assert [i["reward_true"] for i in shaped_infos] == [i["reward_true"] for i in plain_infos]
    for env in envs:
        env.close()


def test_training_only_options_leave_evaluation_envs_on_the_task_s_own_episodes() -> None:
    """grasp_start 1: every training episode starts with the block in the gripper, every
    evaluation episode with it on the table."""
    task = tasks.get("fetch-pick-place")
    hp = loading.load(task.name, "sac", ["n_envs=2", "env_kwargs={grasp_start: 1.0}"])
    train_env, eval_env = make_vec_env(task, hp, seed=0), make_vec_env(task, hp, seed=0, training=False)
    height = task.make().unwrapped.height_offset
    for env in (train_env, eval_env):
        env.reset()
    lifted = [env.get_original_obs()["observation"][:, 5] - height for env in (train_env, eval_env)]
    assert (lifted[0] > 0.05).all() and np.allclose(lifted[1], 0.0, atol=1e-3), lifted
    train_env.close()
    eval_env.close()


def test_evaluation_envs_use_saved_statistics_frozen_and_never_normalise_reward(tmp_path) -> None:
    task = tasks.get("inverted-pendulum")
    hp = loading.load(task.name, "ppo")
    train_env = make_vec_env(task, hp, seed=0, n_envs=2)
    _rollout(train_env, 50)
    weights.save_stats(train_env, tmp_path / "stats.npz")
    frozen = make_vec_env(task, hp, seed=1, n_envs=1, training=False, stats=tmp_path / "stats.npz")
    before = frozen.obs_rms.mean.copy()
    _rollout(frozen, 20)
    assert np.array_equal(frozen.obs_rms.mean, before) and np.allclose(before, train_env.obs_rms.mean)
    assert not frozen.training and not frozen.norm_reward
    for env in (train_env, frozen):
        env.close()


def test_reward_only_normalisation_saves_and_loads_its_statistics(tmp_path) -> None:
    """normalize: {norm_obs: false}: VecNormalize keeps no observation statistics, and the saved
    file (the best model's, a checkpoint's) holds the return statistics alone."""
    task = tasks.get("inverted-pendulum")
    hp = loading.load(task.name, "sac", ["normalize={norm_obs: false, norm_reward: true}"])
    train_env = make_vec_env(task, hp, seed=0)
    obs, _ = _rollout(train_env, 50)
    assert np.array_equal(obs[-1], train_env.get_original_obs())  # observations pass through
    weights.save_stats(train_env, tmp_path / "stats.npz")
    frozen = make_vec_env(task, hp, seed=1, training=False, stats=tmp_path / "stats.npz")
    assert not frozen.norm_obs and not hasattr(frozen, "obs_rms")
    assert np.allclose(frozen.ret_rms.var, train_env.ret_rms.var) and frozen.ret_rms.count == train_env.ret_rms.count
    for env in (train_env, frozen):
        env.close()


def test_the_same_seed_gives_the_same_episodes_and_envs_differ_within_a_run() -> None:
    task = tasks.get("cartpole")
    hp = loading.load(task.name, "ppo", ["n_envs=2"])
    a, b = (make_vec_env(task, hp, seed=5) for _ in range(2))
    first_a, first_b = a.reset(), b.reset()
    assert np.array_equal(first_a, first_b)
    assert not np.array_equal(first_a[0], first_a[1])  # each env of a run has its own seed
    a.close()
    b.close()


def test_an_evaluation_gives_success_per_kind_of_goal() -> None:
    """Through the vectorised, normalised evaluation env: one kind per episode, aligned with its
    success, and the line zoo eval prints."""
    task = tasks.get("fetch-pick-place")
    hp = loading.load(task.name, "sac", ["n_envs=1", "learning_starts=10"])
    env = make_vec_env(task, hp, seed=7, n_envs=1, training=False)
    result = evaluate(build_model(get_algo("sac"), hp, env, 0, "cpu"), env, episodes=4)
    env.close()
    assert len(result.goal_kinds) == len(result.successes) == 4
    assert set(result.goal_kinds) <= {"on the table", "air 0-15 cm", "air 15-30 cm", "air 30-45 cm"}
    assert sum(n for n, _ in result.by_goal().values()) == 4
    assert result.goal_line().startswith("success by goal: ")
    assert EvalResult((1.0,), (5,), (1.0,)).goal_line() == ""  # tasks without kinds print nothing


def test_more_envs_than_free_memory_holds_are_refused_from_the_second_envs_size(monkeypatch) -> None:
    """``zoo.core.bounds.measured``: the second env's memory times the env count, against free memory."""
    import mmap

    import gymnasium as gym
    import pytest

    from zoo.core import bounds
    from zoo.core.errors import ZooError

    class Heavy(gym.Env):
        observation_space = gym.spaces.Box(-1, 1, (1,))
        action_space = gym.spaces.Discrete(2)

        def __init__(self) -> None:
            # 50 MB of fresh pages, touched: mapped anew each time (malloc could hand back memory that
            # an earlier test freed and the process still holds, which RSS does not show)
            self.ballast = mmap.mmap(-1, 50_000_000)
            self.ballast.write(b"\1" * 50_000_000)

    monkeypatch.setattr(bounds, "available", lambda: 1_000_000_000)
    assert isinstance(bounds.measured(Heavy, 10)(), Heavy)  # below MEASURE_FROM: not measured
    assert isinstance(bounds.measured(Heavy, 16)(), Heavy)  # 16 x 50 MB = 0.8 GB fits in 1 GB
    with pytest.raises(ZooError, match=r"n_envs=100 needs about 5\.\d GB \(5\d MB an env, measured\), "
                                       r"more than the 1\.0 GB free here; lower n_envs"):
        bounds.measured(Heavy, 100)()
