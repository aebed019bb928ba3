"""Roll a policy out and log it to a Rerun ``.rrd`` file: camera frames, the 3D MuJoCo scene,
actions, observations, the true reward and every named reward term, per step.

Entity paths: ``camera/rgb``, ``agent/frames`` (Atari: what the policy sees), ``scene/...``,
``policy/action``, ``env/obs``, ``reward/true``, ``reward/shaped`` (what the agent was given),
``reward/<term>``, ``episode/return``, ``episode/success``. Timelines: ``step`` (within the
recording), ``episode``, and ``train_step`` for episodes recorded during training.

The ``record_every`` callback (``zoo.learners.sb3.record_every``) snapshots the model during training and starts
a worker (``zoo.see.record_worker``) that records the snapshot here (``record_snapshot``).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, cast

import numpy as np
import rerun as rr
import rerun.blueprint as rrb

import tasks
from tasks import fast_offscreen
from zoo.core.atomic import atomic_path
from zoo.core.errors import ZooError
from zoo.learners.sb3.envs import first_env, make_vec_env
from zoo.learners.sb3.evaluate import load_for_rollout
from zoo.runs import layout
from zoo.see.rrd import compact
from zoo.see.scene import log_poses, log_static, mujoco_handles

APP_ID = "robot-zoo"
DEFAULT_SIZE = (160, 120)  # width, height of camera frames: small, and cheap to render on a CPU
JPEG_QUALITY = 80


def blueprint(has_scene: bool, pixels: bool) -> rrb.Blueprint:
    """Camera and 3D scene (or the agent's frames) on the left, reward and action plots right."""
    left: list[rrb.View] = [rrb.Spatial2DView(origin="camera", name="camera")]
    if has_scene:
        left.append(rrb.Spatial3DView(origin="scene", name="3D scene"))
    if pixels:
        left.append(rrb.Spatial2DView(origin="agent", name="what the agent sees"))
    right = [rrb.TimeSeriesView(origin="reward", name="reward"),
             rrb.TimeSeriesView(origin="policy/action", name="action"),
             rrb.TimeSeriesView(origin="episode", name="episode")]
    return rrb.Blueprint(rrb.Horizontal(rrb.Vertical(*left), rrb.Vertical(*right)),
                         collapse_panels=True)


@dataclass
class Rollout:
    """What was recorded: episodes' true returns and successes, and where."""

    path: Path
    returns: list[float]
    successes: list[float]
    steps: int
    log_seconds: float


def _frames(obs: np.ndarray) -> np.ndarray:
    """Stacked 84x84xk grey frames side by side, oldest first."""
    frames = obs[0]
    return np.concatenate([frames[..., i] for i in range(frames.shape[-1])], axis=1)


def _log_vector(rec: rr.RecordingStream, path: str, value: Any) -> None:
    if isinstance(value, dict):
        for key, inner in value.items():
            _log_vector(rec, f"{path}/{key}", inner)
        return
    arr = np.asarray(value, dtype=np.float64).ravel()
    if arr.size <= 512:  # vectors only: image observations are logged as frames
        rec.log(path, rr.Scalars(arr))


def record_episodes(model, task_name: str, hp, path: Path, episodes: int, seed: int,
                    stats: Path | None = None, train_step: int | None = None,
                    size: tuple[int, int] = DEFAULT_SIZE) -> Rollout:
    """Roll ``model`` out deterministically for ``episodes`` episodes into ``path`` (atomically)."""
    task = tasks.get(task_name)
    env = make_vec_env(task, hp, seed, n_envs=1, training=False, randomize=True, render_mode="rgb_array",
                       stats=stats if hp.normalize else None, render_size=size)
    inner = first_env(env)
    handles = mujoco_handles(inner)
    pixels = bool(task.frame_stack)
    rec = rr.RecordingStream(APP_ID, recording_id=f"{task_name}-{time.time_ns()}")
    returns: list[float] = []
    successes: list[float] = []
    steps, log_seconds = 0, 0.0
    with atomic_path(path) as tmp:
        rec.save(str(tmp), default_blueprint=blueprint(handles is not None, pixels))
        rec.log("task", rr.TextDocument(f"{task_name} ({task.env_id}), {episodes} episode(s)"), static=True)
        if handles is not None:
            log_static(rec, handles[0])
        obs: Any = env.reset()
        first_frame = True
        for episode in range(episodes):
            done, ep_return = False, 0.0
            while not done:
                action, _ = model.predict(obs, deterministic=True)
                frame = env.render()
                if first_frame:
                    fast_offscreen(inner)
                    first_frame = False
                new_obs, shaped, dones, infos = env.step(action)
                info, done = infos[0], bool(dones[0]) and "episode" in infos[0]
                t0 = time.perf_counter()
                rec.set_time("step", sequence=steps)
                rec.set_time("episode", sequence=episode)
                if train_step is not None:
                    rec.set_time("train_step", sequence=train_step)
                if frame is not None:
                    rec.log("camera/rgb", rr.Image(frame).compress(jpeg_quality=JPEG_QUALITY))
                if pixels:
                    rec.log("agent/frames", rr.Image(_frames(obs)))
                else:
                    _log_vector(rec, "env/obs", obs if not isinstance(obs, dict) else
                                {k: v[0] for k, v in obs.items()})
                if handles is not None:
                    log_poses(rec, *handles)
                rec.log("policy/action", rr.Scalars(np.asarray(action, dtype=np.float64).ravel()))
                true = float(info.get("reward_true", shaped[0]))
                rec.log("reward/true", rr.Scalars(true))
                rec.log("reward/shaped", rr.Scalars(float(shaped[0])))
                for key, value in info.get("randomize", {}).items():  # this episode's physics factors
                    rec.log(f"randomize/{key}", rr.Scalars(float(value)))
                for key, value in info.items():
                    if key.startswith("reward_") and key != "reward_true" and np.isscalar(value):
                        rec.log(f"reward/{key.removeprefix('reward_')}", rr.Scalars(float(cast(float, value))))
                ep_return += true
                if done:
                    returns.append(float(info["episode"]["r"]))
                    rec.log("episode/return", rr.Scalars(returns[-1]))
                    if "is_success" in info:
                        successes.append(float(info["is_success"]))
                        rec.log("episode/success", rr.Scalars(successes[-1]))
                log_seconds += time.perf_counter() - t0
                obs = new_obs
                steps += 1
        rec.flush()
        rec.disconnect()
        compact(tmp)  # a chunk per entity per step merged: the web viewer shows it in seconds
    env.close()
    return Rollout(path=path, returns=returns, successes=successes, steps=steps, log_seconds=log_seconds)


def record_run(run: Path, episodes: int, out: Path | None = None,
               size: tuple[int, int] = DEFAULT_SIZE) -> Rollout:
    """``zoo record``: roll a saved run's policy out into ``<run>/rollouts/<name>.rrd``."""
    spec = layout.load_run(run)
    stats = layout.stats_for(spec)
    model = load_for_rollout(spec, run / layout.MODEL, stats)
    if out is None:
        (run / "rollouts").mkdir(exist_ok=True)
        out = run / "rollouts" / f"{time.strftime('%Y%m%d-%H%M%S')}-{episodes}ep.rrd"
    elif out.suffix != ".rrd":
        raise ZooError(f"--out {out}: a recording file must end in .rrd")
    if not out.parent.is_dir():
        raise ZooError(f"--out {out}: folder {out.parent} does not exist")
    return record_episodes(model, spec.task, spec.hyperparams, out, episodes, spec.seed + layout.RECORD_SEED,
                           stats, size=size)


def record_snapshot(run: Path, snapshot: Path, out: Path, train_step: int, seed: int, stats: Path | None) -> None:
    """What a ``--record-every`` worker (``zoo.see.record_worker``) does: record one episode of the snapshot."""
    import torch

    torch.set_num_threads(1)  # leave the other core to the training process
    spec = layout.load_run(run)
    model = load_for_rollout(spec, snapshot, stats)
    record_episodes(model, spec.task, spec.hyperparams, out, 1, seed, stats, train_step=train_step)
