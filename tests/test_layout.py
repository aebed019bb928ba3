"""zoo.learners.sb3.conv_layout: a CNN policy's convolutions in the channels-last layout compute the same network."""

from __future__ import annotations

import copy

import torch
from stable_baselines3 import PPO

import tasks
from zoo.config import loading
from zoo.config.algos import get_algo
from zoo.learners.sb3.conv_layout import channels_last
from zoo.learners.sb3.envs import make_vec_env
from zoo.learners.sb3.model import build_model

CL = torch.channels_last


def test_pongs_model_is_built_channels_last_and_computes_the_stock_networks_values() -> None:
    task = tasks.get("pong")
    hp = loading.load(task.name, "ppo", ["n_envs=2", "n_steps=16", "batch_size=32"])
    env = make_vec_env(task, hp, seed=0)
    model = build_model(get_algo("ppo"), hp, env, seed=0, device="cpu")
    convs = [m for m in model.policy.modules() if isinstance(m, torch.nn.Conv2d)]
    assert len(convs) == 3 and all(c.weight.is_contiguous(memory_format=CL) for c in convs)

    stock = PPO("CnnPolicy", env, seed=0, device="cpu", n_steps=16, batch_size=32)
    stock.policy.load_state_dict(model.policy.state_dict())  # what loading saved weights does
    assert not any(m.weight.is_contiguous(memory_format=CL) for m in stock.policy.modules()
                   if isinstance(m, torch.nn.Conv2d))
    obs = torch.as_tensor(model.get_env().reset()).float()  # SB3 transposed the frames to CHW
    actions = torch.tensor([0, 3])
    with torch.no_grad():  # values, log-probabilities, entropies
        for ours, theirs in zip(model.policy.evaluate_actions(obs, actions),
                                stock.policy.evaluate_actions(obs, actions)):
            torch.testing.assert_close(ours, theirs)

    before = copy.deepcopy(model.policy.state_dict())
    model.learn(64)  # the optimiser still holds the moved weights (the lin_ schedules are 0 at the end of the first 32)
    after = model.policy.state_dict()
    assert not torch.equal(before["features_extractor.cnn.0.weight"], after["features_extractor.cnn.0.weight"])
    assert after["features_extractor.cnn.0.weight"].is_contiguous(memory_format=CL)
    env.close()


def test_models_without_convolutions_are_left_alone() -> None:
    task = tasks.get("cartpole")
    hp = loading.load(task.name, "ppo", [])
    env = make_vec_env(task, hp, seed=0)
    model = PPO("MlpPolicy", env, device="cpu")
    assert channels_last(model) == 0
    env.close()
