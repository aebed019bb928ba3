"""``zoo export RUN``: the deterministic policy as an ONNX file a robot's computer runs with
onnxruntime alone (no torch, SB3, JAX or simulator), checked against the run's own policy.

The graph takes the observation exactly as the task's env returns it (dict observations as named
inputs, frame-stacked pixels as uint8 HxWxC) and returns the action the suite's ``predict`` would
give: VecNormalize's normalisation and clipping, the image transpose and scaling, the policy, and the
action squashing, rescaling or clipping to the env's bounds are all inside. SB3 (torch) policies are
traced as they are; SBX (JAX) SAC/TQC actors are rebuilt in torch from their flax parameters. A JSON
file beside it says what goes in and out and where it came from. The parity check runs both on
observations from real rollouts and refuses to write a file that disagrees."""

from __future__ import annotations

import json
import time
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any, cast

import numpy as np
import torch
from gymnasium import spaces
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.vec_env import VecEnv, VecNormalize
from torch import nn

import tasks
from zoo.config.algos import activation as torch_activation
from zoo.config.algos import get_algo
from zoo.core.atomic import atomic_path
from zoo.core.errors import ZooError
from zoo.deploy import half
from zoo.deploy.runtime import OnnxPolicy
from zoo.learners.sb3.envs import make_vec_env
from zoo.learners.sb3.evaluate import load_model
from zoo.learners.sb3.settings import torch_settings
from zoo.runs import layout, weights

OPSET = 17
TOLERANCE = 1e-4  # of the action range; float32 reductions differ between torch and onnxruntime by ~1e-6
TIE = 1e-4  # discrete actions whose scores are closer than this may come out either way (float32 sums)
PARITY_STEPS = 2000


@dataclass(frozen=True)
class Exported:
    path: Path
    meta: Path
    max_diff: float
    observations: int


class Normalizer(nn.Module):
    """VecNormalize's ``normalize_obs`` on one array: (obs - mean) / sqrt(var + eps), clipped."""

    mean: torch.Tensor
    std: torch.Tensor

    def __init__(self, mean: np.ndarray, var: np.ndarray, epsilon: float, clip: float) -> None:
        super().__init__()
        self.register_buffer("mean", torch.as_tensor(mean, dtype=torch.float32))
        self.register_buffer("std", torch.as_tensor(np.sqrt(var + epsilon), dtype=torch.float32))
        self.clip = float(clip)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.clamp((x - self.mean) / self.std, -self.clip, self.clip)


def _normalizers(venv: VecNormalize | None, keys: list[str] | None) -> nn.ModuleDict:
    out = nn.ModuleDict()
    if venv is None or not venv.norm_obs:
        return out
    if not isinstance(venv.obs_rms, dict):
        out["obs"] = Normalizer(venv.obs_rms.mean, venv.obs_rms.var, venv.epsilon, venv.clip_obs)
    else:
        for key in venv.norm_obs_keys or []:
            rms = venv.obs_rms[key]
            out[key] = Normalizer(rms.mean, rms.var, venv.epsilon, venv.clip_obs)
    return out


def _sbx_actor(model: BaseAlgorithm, activation: str) -> nn.Module:
    """SBX's SquashedGaussianActor (Dense layers, then the mean head) as a torch MLP ending in tanh."""
    if type(model.policy.actor).__name__ != "SquashedGaussianActor":
        raise ZooError(f"zoo export handles SBX's SAC and TQC actors; this run's is "
                       f"{type(model.policy.actor).__name__}: train it with backend: sb3 to export it")
    policy: Any = model.policy  # SBX's flax policy
    params = policy.actor_state.params["params"]
    dense = sorted((k for k in params if k.startswith("Dense_")), key=lambda k: int(k.split("_")[1]))
    layers: list[nn.Module] = [nn.Flatten()]
    for i, name in enumerate(dense[:-1]):  # the last is the log-std head, unused when deterministic
        kernel, bias = np.array(params[name]["kernel"]), np.array(params[name]["bias"])
        linear = nn.Linear(*kernel.shape)
        linear.weight.data = torch.as_tensor(kernel.T.copy(), dtype=torch.float32)
        linear.bias.data = torch.as_tensor(bias, dtype=torch.float32)
        layers.append(linear)
        layers.append(cast(type[nn.Module], torch_activation(activation))() if i < len(dense) - 2 else nn.Tanh())
    return nn.Sequential(*layers)


class Deployed(nn.Module):
    """Raw env observation -> the action the run's policy takes deterministically."""

    low: torch.Tensor
    high: torch.Tensor
    policy: Any  # SB3's policy (its _predict), or the torch rebuild of an SBX actor

    def __init__(self, model: BaseAlgorithm, venv: VecNormalize | None, env_space: spaces.Space,
                 activation: str) -> None:
        super().__init__()
        self.keys = list(env_space.spaces) if isinstance(env_space, spaces.Dict) else None
        self.normalize = _normalizers(venv, self.keys)
        self.jax = weights.is_jax(model)
        self.policy = _sbx_actor(model, activation) if self.jax else model.policy
        seen = model.observation_space  # what the policy was built on (channel-first after VecTransposeImage)
        self.transpose = (not isinstance(seen, spaces.Dict) and len(seen.shape or ()) == 3
                          and seen.shape != env_space.shape)
        space = model.action_space
        self.discrete = isinstance(space, spaces.Discrete)
        self.squash = bool(self.jax or getattr(model.policy, "squash_output", False))
        if isinstance(space, spaces.Box):
            self.register_buffer("low", torch.as_tensor(space.low, dtype=torch.float32))
            self.register_buffer("high", torch.as_tensor(space.high, dtype=torch.float32))

    def forward(self, *inputs: torch.Tensor) -> torch.Tensor:
        if self.keys is not None:
            obs: Any = {k: self.normalize[k](x) if k in self.normalize else x.float()
                        for k, x in zip(self.keys, inputs)}
        else:
            obs = self.normalize["obs"](inputs[0]) if "obs" in self.normalize else inputs[0]
            if self.transpose:
                obs = obs.permute(0, 3, 1, 2)
        if self.jax:
            flat = torch.cat([obs[k] for k in self.keys], dim=-1) if self.keys is not None else obs
            action = self.policy(flat.float())
        else:
            action = self.policy._predict(obs, deterministic=True)
        if self.discrete:
            return action.reshape(-1).to(torch.int64)
        if self.squash:
            return self.low + 0.5 * (action + 1.0) * (self.high - self.low)
        return torch.maximum(torch.minimum(action, self.high), self.low)


def _observations(model: BaseAlgorithm, env: VecEnv, steps: int) -> tuple[list[Any], np.ndarray, np.ndarray | None]:
    """Raw observations of real rollouts (the policy acting, with its own exploration noise so the
    states are varied) and the deterministic actions SB3's ``predict`` gives for each."""
    raw: list[Any] = []
    inputs: list[Any] = []  # what the model sees: the normalised observation where the run normalises
    obs: Any = env.reset()
    for _ in range(steps):
        raw.append(env.get_original_obs() if isinstance(env, VecNormalize) else obs)
        inputs.append(obs)
        obs, *_ = env.step(model.predict(obs, deterministic=False)[0])
    return raw, *_expected(model, inputs)


def _expected(model: BaseAlgorithm, inputs: list[Any]) -> tuple[np.ndarray, np.ndarray | None]:
    """SB3's deterministic action for each of the model's inputs, and a discrete policy's margin there."""
    actions = np.concatenate([model.predict(obs, deterministic=True)[0] for obs in inputs])
    if not isinstance(model.action_space, spaces.Discrete):
        return actions, None
    return actions, np.concatenate([_margin(model, obs) for obs in inputs])


def _margin(model: BaseAlgorithm, obs: Any) -> np.ndarray:
    """How far a discrete policy's best action scores above its runner-up (Q-values, quantile means
    or logits), per observation: where the two tie to float precision, the ONNX runtime's arithmetic
    may pick the other one, and that is no disagreement. Unknown policies: infinite (exact match)."""
    policy: Any = model.policy  # DQN's, QR-DQN's or an actor-critic's: the heads are looked up
    try:
        with torch.no_grad():
            tensor, _ = policy.obs_to_tensor(obs)
            if hasattr(policy, "q_net"):
                scores = policy.q_net(tensor)
            elif hasattr(policy, "quantile_net"):
                scores = policy.quantile_net(tensor).mean(dim=1)
            else:
                scores = policy.get_distribution(tensor).distribution.logits
            top = torch.topk(scores, 2, dim=-1).values
            return (top[..., 0] - top[..., 1]).cpu().numpy().reshape(-1)
    except Exception:  # SBX (JAX) or a policy without these heads
        return np.full(np.asarray(model.predict(obs, deterministic=True)[0]).size, np.inf)


def _feeds(raw: list[Any], keys: list[str] | None) -> dict[str, np.ndarray]:
    if keys is not None:
        return {k: np.concatenate([o[k] for o in raw]).astype(np.float32) for k in keys}
    batch = np.concatenate(raw)
    return {"obs": batch if batch.dtype == np.uint8 else batch.astype(np.float32)}


def export(run: Path, out: Path | None = None, best: bool = False, steps: int = PARITY_STEPS,
           float16: bool = False) -> Exported:
    """``float16``: the weights stored as float16 in the file (``zoo.deploy.half``), checked as the rest."""
    with torch_settings():  # the policy is run and traced as in training: without distribution checks
        return _export(run, out, best, steps, float16)


def _export(run: Path, out: Path | None, best: bool, steps: int, float16: bool) -> Exported:
    spec = layout.load_run(run)
    if get_algo(spec.algo).tabular:
        raise ZooError(f"{run} is a tabular run: its policy is q_table.npy (argmax of a row), nothing to export")
    which = layout.BEST_MODEL if best else layout.MODEL
    out = out or run / ("best_policy.onnx" if best else "policy.onnx")
    if out.suffix != ".onnx":
        raise ZooError(f"--out {out}: an ONNX file must end in .onnx")
    if not out.parent.is_dir():
        raise ZooError(f"--out {out}: folder {out.parent} does not exist")
    task, hp = tasks.get(spec.task), spec.deep
    env = make_vec_env(task, hp, spec.seed + layout.FRESH_SEED, n_envs=1, training=False,
                       stats=layout.stats_for(spec, which))
    try:
        model = load_model(spec, env, which, device="cpu")
        activation = hp.policy_kwargs.activation_fn or ("relu" if weights.is_jax(model) else "")
        venv = env if isinstance(env, VecNormalize) else None
        module = Deployed(model, venv, env.observation_space, activation).train(False)  # inference mode
        raw, expected, margins = _observations(model, env, steps)
    finally:
        env.close()
    keys = module.keys
    feeds = _feeds(raw, keys)
    names = keys or ["obs"]
    with atomic_path(out) as tmp, warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the tracer's notes on Python control flow it folded
        sample = tuple(torch.as_tensor(feeds[n][:2]) for n in names)
        torch.onnx.export(module, sample, str(tmp), input_names=names, output_names=["action"],
                          dynamic_axes={n: {0: "batch"} for n in [*names, "action"]}, opset_version=OPSET,
                          dynamo=False)  # the TorchScript tracer: torch.export needs dynamic_shapes per input
        if float16:
            half.onnx_file(tmp)
        got = OnnxPolicy(tmp).session.run(["action"], feeds)[0]
        max_diff = _check_parity(got, expected, model.action_space, out, margins)
    meta = out.with_suffix(".json")
    with atomic_path(meta) as tmp:
        tmp.write_text(json.dumps({**_meta(spec, which, model, feeds, names, max_diff, len(expected)),
                                   **({"weights": "float16, computed in float32"} if float16 else {})}, indent=2) + "\n")
    return Exported(out, meta, max_diff, len(expected))


def parity(model: BaseAlgorithm, path: Path, observations: list[Any]) -> float:
    """An exported file against the model it came from, on observations of an env without
    normalisation (pixel tasks, where the model's input is the raw observation): checked as
    ``zoo export`` checks a new file (a ZooError where they act otherwise), the largest difference."""
    expected, margins = _expected(model, observations)
    got = OnnxPolicy(path).session.run(["action"], _feeds(observations, None))[0]
    return _check_parity(got, expected, model.action_space, path, margins)


def _check_parity(got: np.ndarray, expected: np.ndarray, space: spaces.Space, out: Path,
                  margins: np.ndarray | None = None) -> float:
    if isinstance(space, spaces.Discrete):
        differ = got.reshape(-1) != expected.reshape(-1)
        if margins is not None and margins.size == differ.size:
            differ &= margins.reshape(-1) > TIE
        wrong = int(np.sum(differ))
        if wrong:
            raise ZooError(f"{out}: the ONNX policy chose another action than the run's on {wrong} of "
                           f"{len(expected)} observations; not written")
        return 0.0
    assert isinstance(space, spaces.Box)  # the suite's algorithms act in Discrete or Box spaces
    scale = np.maximum(space.high - space.low, 1e-8)
    diff = float(np.max(np.abs(got - expected.reshape(got.shape)) / scale))
    if diff > TOLERANCE:
        raise ZooError(f"{out}: the ONNX policy's actions differ from the run's by up to {diff:.2e} of the "
                       f"action range (tolerance {TOLERANCE:g}); not written")
    return diff


def _meta(spec: layout.RunSpec, which: str, model: BaseAlgorithm, feeds: dict[str, np.ndarray],
          names: list[str], max_diff: float, n: int) -> dict[str, Any]:
    space, hp = model.action_space, spec.deep
    action: dict[str, Any] = ({"type": "discrete", "n": int(space.n), "dtype": "int64"}
                              if isinstance(space, spaces.Discrete) else
                              {"type": "box", "shape": list(space.shape), "dtype": "float32",
                               "low": space.low.tolist(), "high": space.high.tolist()}
                              if isinstance(space, spaces.Box) else {"type": type(space).__name__})
    return {"task": spec.task, "env_kwargs": dict(hp.env_kwargs),
            "frame_stack": tasks.get(spec.task).frame_stack, "algo": spec.algo, "backend": hp.backend,
            "run": str(spec.path), "model": which, "step": int(model.num_timesteps),
            "inputs": [{"name": n, "shape": ["batch", *feeds[n].shape[1:]], "dtype": str(feeds[n].dtype)}
                       for n in names],
            "output": {"name": "action", **action},
            "folded_in": [part for part in (
                "observation normalisation and clipping" if hp.normalize else None,
                "image transpose and scaling" if feeds[names[0]].dtype == np.uint8 else None,
                "deterministic policy", "the greedy action" if isinstance(space, spaces.Discrete) else
                "action squashing, rescaling or clipping to the bounds") if part],
            "parity": {"observations": n, "max_abs_diff_of_range": max_diff, "tolerance": TOLERANCE},
            "opset": OPSET, "exported": time.strftime("%Y-%m-%dT%H:%M:%S")}
