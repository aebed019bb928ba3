"""Optuna search spaces: one function per algorithm, each returning ``--set``-style overrides.

Each function is named for its algorithm (its registry entry, ``Algo.space``, names it) and samples the parameters users of that algorithm tune,
named for what is sampled (``one_minus_gamma``, ``net_arch``), in RL Zoo's ranges. What a space
holds is never written down beside it: ``zoo tune --describe ALGO`` prints the distributions
Optuna itself records, and a test samples every space and validates each result as a config.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, cast

import optuna
from optuna.distributions import BaseDistribution, CategoricalDistribution

from zoo.config.algos import ALGOS, Algo
from zoo.core.errors import ZooError, nearest

Overrides = dict[str, Any]

NET_ARCH = {"tiny": [64], "small": [64, 64], "medium": [256, 256], "big": [400, 300],
            "large": [256, 256, 256]}


def _gamma(trial: optuna.Trial) -> float:
    return round(1.0 - trial.suggest_float("one_minus_gamma", 1e-4, 0.1, log=True), 6)


def _net(trial: optuna.Trial, choices: tuple[str, ...] = ("small", "medium", "big")) -> list[int]:
    return NET_ARCH[trial.suggest_categorical("net_arch", list(choices))]


def _on_policy(trial: optuna.Trial, n_envs: int,
               n_steps_choices: tuple[int, ...] = (16, 32, 64, 128, 256, 512, 1024, 2048),
               minibatches: bool = True) -> Overrides:
    params: Overrides = {"n_steps": trial.suggest_categorical("n_steps", list(n_steps_choices))}
    if minibatches:  # a minibatch can not be larger than one rollout (n_steps * n_envs)
        batch = 2 ** trial.suggest_int("batch_size_pow", 5, 9)
        params["batch_size"] = min(batch, params["n_steps"] * n_envs)
    return params | {
        "gamma": _gamma(trial),
        "gae_lambda": round(1.0 - trial.suggest_float("one_minus_gae_lambda", 1e-3, 0.2, log=True), 6),
        "learning_rate": trial.suggest_float("learning_rate", 1e-5, 3e-3, log=True),
        "ent_coef": trial.suggest_float("ent_coef", 1e-8, 0.05, log=True),
        "max_grad_norm": trial.suggest_float("max_grad_norm", 0.3, 5.0, log=True),
        "vf_coef": trial.suggest_float("vf_coef", 0.2, 1.0),
        "policy_kwargs": {"net_arch": _net(trial, ("tiny", "small", "medium")),
                          "activation_fn": trial.suggest_categorical("activation_fn", ["tanh", "relu"])},
    }


def ppo(trial: optuna.Trial, n_envs: int = 1, goal: bool = False, demos: bool = False) -> Overrides:
    params = _on_policy(trial, n_envs)
    params["n_epochs"] = trial.suggest_categorical("n_epochs", [1, 5, 10, 20])
    params["clip_range"] = trial.suggest_categorical("clip_range", [0.1, 0.2, 0.3, 0.4])
    return params


def a2c(trial: optuna.Trial, n_envs: int = 1, goal: bool = False, demos: bool = False) -> Overrides:
    params = _on_policy(trial, n_envs, (5, 8, 16, 32, 64, 128), minibatches=False)
    params["normalize_advantage"] = trial.suggest_categorical("normalize_advantage", [False, True])
    return params


def _dqn_like(trial: optuna.Trial) -> Overrides:
    train_freq = trial.suggest_categorical("train_freq", [1, 4, 8, 16, 128, 256])
    return {
        "learning_rate": trial.suggest_float("learning_rate", 1e-5, 1e-2, log=True),
        "batch_size": 2 ** trial.suggest_int("batch_size_pow", 4, 9),
        "buffer_size": trial.suggest_categorical("buffer_size", [10_000, 50_000, 100_000, 1_000_000]),
        "gamma": _gamma(trial),
        "train_freq": train_freq,
        # as many gradient steps as env steps, or fewer: never more updates than data
        "gradient_steps": max(1, train_freq // trial.suggest_categorical("subsample_steps", [1, 2, 4, 8])),
        "target_update_interval": trial.suggest_categorical("target_update_interval", [1, 10, 100, 1000, 10_000]),
        "exploration_fraction": trial.suggest_float("exploration_fraction", 0.0, 0.5),
        "exploration_final_eps": trial.suggest_float("exploration_final_eps", 0.0, 0.2),
        "learning_starts": trial.suggest_categorical("learning_starts", [0, 1000, 5000, 10_000]),
    }


def dqn(trial: optuna.Trial, n_envs: int = 1, goal: bool = False, demos: bool = False) -> Overrides:
    params = _dqn_like(trial)
    params["policy_kwargs"] = {"net_arch": _net(trial, ("tiny", "small", "medium"))}
    return params


def qrdqn(trial: optuna.Trial, n_envs: int = 1, goal: bool = False, demos: bool = False) -> Overrides:
    params = _dqn_like(trial)
    params["policy_kwargs"] = {"net_arch": _net(trial, ("tiny", "small", "medium")),
                               "n_quantiles": trial.suggest_int("n_quantiles", 5, 200)}
    return params


def _off_policy(trial: optuna.Trial, goal: bool, demos: bool = False) -> Overrides:
    params: Overrides = {
        "learning_rate": trial.suggest_float("learning_rate", 1e-5, 3e-3, log=True),
        "batch_size": 2 ** trial.suggest_int("batch_size_pow", 5, 11),
        "buffer_size": trial.suggest_categorical("buffer_size", [100_000, 300_000, 1_000_000]),
        "learning_starts": trial.suggest_categorical("learning_starts", [1000, 5000, 10_000]),
        "gamma": _gamma(trial),
        "tau": trial.suggest_categorical("tau", [0.001, 0.005, 0.01, 0.02, 0.05]),
        # updates per env step over all envs: the knob that sets wall-clock (fewer, larger updates)
        "updates_per_step": trial.suggest_float("updates_per_step", 1 / 64, 1.0, log=True),
        "policy_kwargs": {"net_arch": _net(trial, ("small", "medium", "big", "large"))},
    }
    if goal:  # HER variants: how many virtual goals per real one, and where they come from
        params["replay_buffer_kwargs"] = {
            "n_sampled_goal": trial.suggest_int("n_sampled_goal", 1, 8),
            "goal_selection_strategy": trial.suggest_categorical("goal_selection_strategy",
                                                                 ["future", "final", "episode"]),
        }
    if demos:  # a config with a demos: block: how much of each batch comes from its dataset
        params["demos"] = {"share": trial.suggest_float("demos_share", 0.1, 0.9)}
    return params


def sac(trial: optuna.Trial, n_envs: int = 1, goal: bool = False, demos: bool = False) -> Overrides:
    params = _off_policy(trial, goal, demos)
    params["policy_kwargs"]["log_std_init"] = trial.suggest_float("log_std_init", -4.0, 1.0)
    return params


def tqc(trial: optuna.Trial, n_envs: int = 1, goal: bool = False, demos: bool = False) -> Overrides:
    params = sac(trial, n_envs, goal, demos)
    params["top_quantiles_to_drop_per_net"] = trial.suggest_int("top_quantiles_to_drop_per_net", 0, 5)
    params["policy_kwargs"]["n_quantiles"] = trial.suggest_int("n_quantiles", 5, 50)
    return params


def crossq(trial: optuna.Trial, n_envs: int = 1, goal: bool = False, demos: bool = False) -> Overrides:
    params = _off_policy(trial, goal, demos)
    del params["tau"]  # CrossQ has no target network
    params["policy_delay"] = trial.suggest_categorical("policy_delay", [1, 2, 3])
    return params


def td3(trial: optuna.Trial, n_envs: int = 1, goal: bool = False, demos: bool = False) -> Overrides:
    params = _off_policy(trial, goal, demos)
    params["noise_type"] = trial.suggest_categorical("noise_type", ["normal", "ornstein-uhlenbeck"])
    params["noise_std"] = trial.suggest_float("noise_std", 0.05, 0.5)
    return params


def ddpg(trial: optuna.Trial, n_envs: int = 1, goal: bool = False, demos: bool = False) -> Overrides:
    return td3(trial, n_envs, goal, demos)


def trpo(trial: optuna.Trial, n_envs: int = 1, goal: bool = False, demos: bool = False) -> Overrides:
    params = _on_policy(trial, n_envs)
    for key in ("ent_coef", "max_grad_norm", "vf_coef"):
        del params[key]
    params["n_critic_updates"] = trial.suggest_categorical("n_critic_updates", [5, 10, 20, 25, 30])
    params["cg_max_steps"] = trial.suggest_categorical("cg_max_steps", [5, 10, 20, 25, 30])
    params["target_kl"] = trial.suggest_categorical("target_kl", [0.1, 0.05, 0.03, 0.02, 0.01, 0.005])
    return params


def space_for(algo: Algo) -> Callable[..., Overrides]:
    """The sampling function of this module that ``algo``'s registry entry names (``Algo.space``)."""
    if algo.space is None:
        tunable = ", ".join(a.name for a in ALGOS.values() if a.space)
        raise ZooError(f"zoo tune has no search space for {algo.name} ({algo.kind}); it tunes: {tunable}")
    return globals()[algo.space]  # a name from the fixed registry, one of this module's functions


def distributions(space: Callable[..., Overrides], goal: bool = False, demos: bool = False) -> dict[str, BaseDistribution]:
    """What ``space`` samples (``space_for(algo)``), as Optuna records it for a dry-run trial."""
    verbosity = optuna.logging.get_verbosity()
    optuna.logging.set_verbosity(optuna.logging.WARNING)  # not "a new study created in memory"
    try:
        study = optuna.create_study(sampler=optuna.samplers.RandomSampler(seed=0))
    finally:
        optuna.logging.set_verbosity(verbosity)
    trial = study.ask()
    space(trial, 1, goal, demos)
    return dict(trial.distributions)


def describe(space: Callable[..., Overrides], goal: bool = False, demos: bool = False) -> list[str]:
    """One line per parameter ``space`` samples (``demos``: for a config with a ``demos:`` block)."""
    return [f"{name}: {dist}" for name, dist in distributions(space, goal, demos).items()]


def check_fixed(fixed: dict[str, Any], space: Callable[..., Overrides], goal: bool, algo: str,
                flag: str = "--fix", demos: bool = False) -> None:
    """``zoo tune --fix NAME=VALUE`` (or ``--enqueue``): each name is one the space samples, each
    value one it could."""
    known = distributions(space, goal, demos)
    for name, value in fixed.items():
        if name not in known:
            raise ZooError(f"{flag} {name}: {algo}'s search space has no parameter {name!r}"
                           f"{nearest(name, list(known))}; zoo tune --describe {algo} lists them")
        dist = known[name]
        if isinstance(dist, CategoricalDistribution):
            ok = value in dist.choices
        else:
            ok = isinstance(value, int | float) and not isinstance(value, bool) and cast(Any, dist).low <= value <= cast(Any, dist).high
        if not ok:
            raise ZooError(f"{flag} {name}={value!r}: outside what the search samples ({dist}); "
                           f"zoo tune --describe {algo} lists the ranges")
