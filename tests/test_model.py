"""Config -> SB3 constructor arguments, and the combinations refused before training starts."""

from __future__ import annotations

import pytest

import tasks
from zoo.config import loading
from zoo.config.algos import get_algo
from zoo.core.errors import ZooError
from zoo.learners.sb3.envs import make_vec_env
from zoo.learners.sb3.model import build_model, check_compatible, resolve_kwargs


def test_names_resolve_to_classes_and_schedules_to_functions() -> None:
    task = tasks.get("fetch-reach")
    hp = loading.load(task.name, "sac", ["learning_rate=lin_0.002", "updates_per_step=0.5", "n_envs=2",
                                        "policy_kwargs.activation_fn=elu", "noise_type=normal"])
    env = make_vec_env(task, hp, seed=0)
    kwargs = resolve_kwargs(hp, env)
    assert kwargs["learning_rate"](0.5) == pytest.approx(0.001)
    assert kwargs["replay_buffer_class"].__name__ == "HerReplayBuffer"
    assert (kwargs["train_freq"], kwargs["gradient_steps"]) == (1, 1)  # 0.5 per env step, 2 envs
    assert kwargs["policy_kwargs"]["activation_fn"].__name__ == "ELU"
    assert kwargs["action_noise"]._sigma.tolist() == [0.1] * 4
    env.close()


def test_refusals_name_the_setting() -> None:
    with pytest.raises(ZooError, match="dqn cannot act in half-cheetah's Box action space"):
        get_algo("dqn").check_task(tasks.get("half-cheetah"))
    with pytest.raises(ZooError, match="q-learning is tabular: it runs on the grid worlds"):
        get_algo("q-learning").check_task(tasks.get("cartpole"))
    task = tasks.get("fetch-reach")
    for sets, message in [(["policy=MlpPolicy"], "set policy: MultiInputPolicy"),
                          (["learning_starts=10", "n_envs=2"], "set learning_starts to at least 100")]:
        hp = loading.load(task.name, "sac", sets)
        env = make_vec_env(task, hp, seed=0)
        with pytest.raises(ZooError, match=message):
            check_compatible(task, hp, env)
        env.close()


def test_sb3s_own_argument_checks_become_one_line() -> None:
    task = tasks.get("cartpole")
    hp = loading.load(task.name, "ppo", ["n_steps=1", "batch_size=64", "n_envs=1"])
    env = make_vec_env(task, hp, seed=0)
    with pytest.raises(ZooError, match="PPO rejected the config"):
        build_model(get_algo("ppo"), hp, env, seed=0, device="cpu")
    env.close()


def test_torch_settings_hold_for_the_run_and_are_put_back() -> None:
    """torch's threads and distribution checks are process-wide: a run sets its own and gives the
    caller's back, even when it fails."""
    import torch
    from torch.distributions import Distribution

    from zoo.learners.sb3.settings import torch_settings

    threads, checks = torch.get_num_threads(), Distribution._validate_args
    with pytest.raises(RuntimeError), torch_settings(threads=1):
        assert torch.get_num_threads() == 1 and Distribution._validate_args is False
        raise RuntimeError("the run failed")
    assert (torch.get_num_threads(), Distribution._validate_args) == (threads, checks)


def test_a_run_takes_as_many_torch_threads_as_cores_it_may_use(monkeypatch: pytest.MonkeyPatch) -> None:
    """A run pinned to one core (taskset, a campaign cell, a test worker) gets one torch thread, not
    the machine's two on one core, nor more than OMP_NUM_THREADS; on-policy MLPs and SBX runs (JAX computes,
    torch only copies batches) one thread wherever they run."""
    from zoo.core import bounds
    from zoo.learners.sb3 import learner

    sac, ppo, sbx = loading.load("fetch-reach", "sac"), loading.load("cartpole", "ppo"), loading.load(
        "half-cheetah", "sac")
    assert sac.backend == "sb3" and sbx.backend == "sbx"
    monkeypatch.delenv("OMP_NUM_THREADS", raising=False)  # make test's workers set it
    for cores, off_policy in ((1, 1), (2, 2), (8, 2)):
        monkeypatch.setattr(bounds, "usable_cpus", lambda n=cores: n)
        assert learner.default_threads(get_algo("sac"), sac) == off_policy
        assert learner.default_threads(get_algo("ppo"), ppo) == 1
        assert learner.default_threads(get_algo("sac"), sbx) == 1
    monkeypatch.setenv("OMP_NUM_THREADS", "1")  # a user's, or a campaign cell's, limit holds
    assert learner.default_threads(get_algo("sac"), sac) == 1
