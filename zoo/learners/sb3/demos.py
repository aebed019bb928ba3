"""``demos:``: an off-policy learner whose every batch draws a fixed share from a demonstrations
dataset and the rest from its own replay buffer (RLPD's symmetric sampling, Ball et al. 2023, at
``share: 0.5``).

The demonstrations sit beside the online buffer, never in it: they are read from the dataset at
the start of each run (and of each resume), so a checkpoint's ``replay_buffer.npz`` holds the
run's own experience only and the online buffer's capacity is all the run's. Demonstration
observations and rewards are raw, as the online buffer's are, and pass through the same
normalisation when sampled; actions are stored in the policy's [-1, 1] scale, as SB3 stores its own.
The mixed batch is shuffled, so an SBX learner that splits one sample into its gradient steps
gives each step the same share.
"""

from __future__ import annotations

import copy
import functools
from typing import Any

import numpy as np
import torch
from gymnasium import spaces
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.type_aliases import ReplayBufferSamples
from stable_baselines3.common.vec_env import VecEnv, VecNormalize

from zoo.config.sections import DemosConfig
from zoo.core.errors import ZooError
from zoo.runs.weights import is_jax


class DemoReplayBuffer(ReplayBuffer):
    """SB3's replay buffer, whose ``sample`` adds ``share`` of each batch from fixed transitions."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.demos: dict[str, np.ndarray] = {}
        self.share = 0.0

    def add_demonstrations(self, transitions: Any, share: float) -> None:
        space = self.action_space
        assert isinstance(space, spaces.Box)
        low, high = space.low.astype(np.float32), space.high.astype(np.float32)
        scaled = 2.0 * (np.clip(transitions.actions, low, high) - low) / (high - low) - 1.0
        self.demos = {"obs": transitions.observations, "next": transitions.next_observations, "act": scaled,
                      "rew": transitions.rewards.reshape(-1, 1), "done": transitions.dones.reshape(-1, 1)}
        self.share = share

    def sample(self, batch_size: int, env: VecNormalize | None = None) -> ReplayBufferSamples:
        if not self.demos:
            return super().sample(batch_size, env)
        n_demo = min(batch_size, int(round(self.share * batch_size)))
        idx = np.random.randint(0, len(self.demos["act"]), size=n_demo)
        obs, act, nxt, done, rew = (self.to_torch(np.asarray(a)) for a in (
            self._normalize_obs(self.demos["obs"][idx], env), self.demos["act"][idx],
            self._normalize_obs(self.demos["next"][idx], env), self.demos["done"][idx],
            self._normalize_reward(self.demos["rew"][idx], env)))
        demo = ReplayBufferSamples(obs, act, nxt, done, rew)
        if n_demo == batch_size:
            return demo
        online = super().sample(batch_size - n_demo, env)
        order = torch.randperm(batch_size, device=online.observations.device)
        obs, act, nxt, done, rew = (torch.cat([a.to(b.dtype), b])[order] for a, b in zip(demo[:5], online[:5]))
        return ReplayBufferSamples(obs, act, nxt, done, rew)


def attach(model: Any, config: DemosConfig, env: VecEnv) -> None:
    """Give ``model`` (an off-policy SB3 or SBX learner over ``env``) the dataset's transitions."""
    from zoo.demos import datasets

    buffer = model.replay_buffer
    if type(buffer) is not ReplayBuffer:
        raise ZooError(f"demos: needs the plain replay buffer, not {type(buffer).__name__} "
                       f"(HER's relabelled goals are not in a demonstrations dataset); drop one of the two")
    env_id = env.get_attr("spec")[0].id
    transitions = datasets.transitions(config.dataset, env_id, env.observation_space, env.action_space)
    mixed = DemoReplayBuffer(buffer.buffer_size, buffer.observation_space, buffer.action_space, buffer.device,
                             n_envs=buffer.n_envs, optimize_memory_usage=buffer.optimize_memory_usage,
                             handle_timeout_termination=buffer.handle_timeout_termination)
    mixed.add_demonstrations(transitions, config.share)
    model.replay_buffer = mixed


_BC_ALGOS = ("SAC", "TQC")  # a squashed-Gaussian actor whose log-likelihood of an action is defined
_EDGE = 1e-3  # demonstrated actions at the bounds are pulled inside, where tanh is invertible


@functools.cache
def _bc_jax() -> Any:
    """The JAX behaviour-cloning step, compiled once per process (per batch shape)."""
    import jax

    @jax.jit
    def step(actor_state: Any, observations: Any, actions: Any) -> tuple[Any, Any]:
        def loss(params: Any) -> Any:
            return -actor_state.apply_fn(params, observations).log_prob(actions).mean()

        value, grads = jax.value_and_grad(loss)(actor_state.params)
        return actor_state.apply_gradients(grads=grads), value

    return step


def behaviour_clone(model: Any, steps: int, batch_size: int) -> float:
    """``steps`` gradient steps of the actor alone, maximising the likelihood of the dataset's
    actions (``demos.bc_steps``), with its own optimiser; the last batch's loss."""
    if type(model).__name__ not in _BC_ALGOS:
        raise ZooError(f"demos.bc_steps: behaviour cloning is for SAC and TQC (a squashed-Gaussian actor), "
                       f"not {type(model).__name__}; set demos.bc_steps=0")
    buffer = model.replay_buffer
    demos, env = buffer.demos, model._vec_normalize_env
    jax_step = _bc_jax() if is_jax(model) else None
    loss = float("nan")
    for _ in range(steps):
        idx = np.random.randint(0, len(demos["act"]), size=batch_size)
        obs = np.asarray(buffer._normalize_obs(demos["obs"][idx], env), dtype=np.float32)
        act = np.clip(demos["act"][idx], -1 + _EDGE, 1 - _EDGE)
        if jax_step is not None:
            model.policy.actor_state, value = jax_step(model.policy.actor_state, obs, act)
            loss = float(value)
        else:
            actor = model.actor
            mean, log_std, kwargs = actor.get_action_dist_params(torch.as_tensor(obs, device=model.device))
            dist = actor.action_dist.proba_distribution(mean, log_std, **kwargs)
            value = -dist.log_prob(torch.as_tensor(act, device=model.device)).mean()
            actor.optimizer.zero_grad()
            value.backward()
            actor.optimizer.step()
            loss = float(value.detach())
    return loss


def regularise(model: Any, steps_per_update: int, batch_size: int) -> None:
    """``demos.bc_steps_per_update``: every call of ``model.train`` (whatever it is now: SB3's, or
    ``zoo.learners.sb3.overlap``'s queue of it) is followed by ``steps_per_update`` behaviour-cloning
    steps per gradient update it asks for. An instance attribute, which ``weights.save_model``
    leaves out of the saved model."""
    if type(model).__name__ not in _BC_ALGOS:
        raise ZooError(f"demos.bc_steps_per_update: behaviour cloning is for SAC and TQC, not "
                       f"{type(model).__name__}; set it to 0")
    train = model.train

    def train_then_clone(gradient_steps: int, batch_size: int = batch_size) -> None:
        train(gradient_steps=gradient_steps, batch_size=batch_size)
        behaviour_clone(model, steps_per_update * gradient_steps, batch_size)

    model.train = train_then_clone


class HoldActor(BaseCallback):
    """``demos.critic_warmup_steps``: until ``until`` env steps, the actor (with its optimiser) is put
    back to the cloned one before every rollout, so the critics' first updates learn the value of
    the cloned policy instead of the actor following critics that have learnt nothing yet (which
    undoes the cloning within the first 5k updates). The entropy coefficient learns meanwhile."""

    def __init__(self, until: int) -> None:
        super().__init__()
        self.until = until
        self.saved: Any = None

    def _on_training_start(self) -> None:
        model: Any = self.model
        if is_jax(model):
            self.saved = model.policy.actor_state
        else:
            self.saved = copy.deepcopy((model.actor.state_dict(), model.actor.optimizer.state_dict()))

    def _on_training_end(self) -> None:  # the updates after the last rollout: a run that ends held saves the held actor
        self._on_rollout_start()

    def _on_rollout_start(self) -> None:
        if self.saved is None or self.model.num_timesteps > self.until:
            self.saved = None
            return
        model: Any = self.model
        if is_jax(model):
            model.policy.actor_state = self.saved  # JAX train states are immutable: the saved one stays as it was
        else:
            weights, optimiser = self.saved
            model.actor.load_state_dict(weights)
            model.actor.optimizer.load_state_dict(copy.deepcopy(optimiser))

    def _on_step(self) -> bool:
        return True
