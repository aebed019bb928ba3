"""``zoo video``: a run's (or a shipped policy's) deterministic policy filmed to an MP4 anyone can play
(or a looping GIF, for a gallery).

Frames come from the task's own renderer: MuJoCo tasks offscreen (EGL) at the size asked, Atari from
its screen. The episodes are ``zoo eval``'s fresh ones (the run's seed + ``runs.FRESH_SEED``), so the
film shows the episodes whose return ``zoo eval`` reports. Encoding is imageio's FFmpeg plugin with
the ffmpeg binary that the ``imageio-ffmpeg`` wheel carries (maintained, no system ffmpeg needed, and
H.264 in yuv420p, which every browser and phone plays); the progress bar is tqdm, as ``zoo train``'s.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import imageio
import numpy as np
from tqdm import tqdm

import tasks
from tasks import fast_offscreen
from tasks.extras import need
from zoo.core.atomic import atomic_path
from zoo.core.errors import ZooError
from zoo.learners.sb3.envs import first_env, make_vec_env
from zoo.learners.sb3.evaluate import load_for_rollout
from zoo.runs import layout

DEFAULT_SIZE = (480, 360)  # width, height: sharp enough to share, and cheap to render on a CPU


@dataclass(frozen=True)
class Film:
    path: Path
    frames: int
    fps: int
    returns: tuple[float, ...]
    successes: tuple[float, ...]


def _even(frame: np.ndarray) -> np.ndarray:
    """H.264 in yuv420p wants even sides: drop a last row or column where one is odd."""
    height, width = frame.shape[:2]
    return frame[: height - height % 2, : width - width % 2]


def video(run: Path, out: Path | None, episodes: int, size: tuple[int, int] = DEFAULT_SIZE,
          seed: int | None = None, quiet: bool = False) -> Film:
    """Film ``episodes`` fresh episodes of ``run``'s ``model.zip`` into ``out`` (default
    ``<run>/video.mp4``), written under a temporary name and renamed when complete."""
    if out is None or out.suffix.lower() != ".gif":
        need("imageio_ffmpeg", "zoo video (an MP4)")
    spec = layout.load_run(run)
    task = tasks.get(spec.task)
    out = out if out is not None else run / "video.mp4"
    if out.suffix.lower() not in (".mp4", ".gif"):
        raise ZooError(f"--out {out}: name a file ending in .mp4 (H.264) or .gif (a short looping clip)")
    if not out.parent.is_dir():
        raise ZooError(f"--out {out}: folder {out.parent} does not exist")
    stats = layout.stats_for(spec)
    model = load_for_rollout(spec, run / layout.MODEL, stats)
    fresh = seed if seed is not None else spec.seed + layout.FRESH_SEED
    env = make_vec_env(task, spec.deep, fresh, n_envs=1, training=False, render_mode="rgb_array",
                       stats=stats if spec.deep.normalize else None, render_size=size)
    inner = first_env(env)
    fps = int(round(inner.metadata.get("render_fps") or 30)) // max(1, _frame_skip(inner))
    returns: list[float] = []
    successes: list[float] = []
    frames = 0
    try:
        obs: Any = env.reset()
        with atomic_path(out) as tmp:
            writer = _writer(tmp, out.suffix.lower(), max(fps, 1))
            with writer, tqdm(total=episodes, unit="episode", disable=quiet, desc=f"{spec.task}") as bar:
                while len(returns) < episodes:
                    frame = env.render()
                    if frame is None:
                        raise ZooError(f"{spec.task} draws no frames (it has no camera): nothing to film")
                    if frames == 0:
                        fast_offscreen(inner)
                    writer.append_data(_even(np.asarray(frame, dtype=np.uint8)))
                    frames += 1
                    action, _ = model.predict(obs, deterministic=True)
                    obs, _, dones, infos = env.step(action)
                    if dones[0] and "episode" in infos[0]:
                        returns.append(float(infos[0]["episode"]["r"]))
                        if "is_success" in infos[0]:
                            successes.append(float(infos[0]["is_success"]))
                        bar.set_postfix_str(f"return {returns[-1]:.1f}")
                        bar.update()
    finally:
        env.close()
    return Film(out, frames, fps, tuple(returns), tuple(successes))


class _Gif:
    """GIF frames kept until the end, then written by imageio's Pillow plugin as a looping clip (for
    gallery clips of a few episodes: a GIF holds every frame uncompressed in memory meanwhile)."""

    def __init__(self, path: Path, fps: int) -> None:
        self.path, self.fps = path, fps
        self.frames: list[np.ndarray] = []

    def append_data(self, frame: np.ndarray) -> None:
        self.frames.append(frame)

    def __enter__(self) -> _Gif:
        return self

    def __exit__(self, kind, *_) -> None:
        if kind is None and self.frames:
            import imageio.v3 as iio

            iio.imwrite(self.path, np.stack(self.frames), extension=".gif", duration=round(1000 / self.fps), loop=0)


def _writer(tmp: Path, suffix: str, fps: int):
    if suffix == ".gif":
        return _Gif(tmp, fps)
    return imageio.get_writer(tmp, format="FFMPEG", fps=fps, codec="libx264", quality=7, pixelformat="yuv420p",
                              macro_block_size=1)


def _frame_skip(env) -> int:
    """Frames the console advances per agent step (Atari's MaxAndSkip), so the film plays in real time."""
    while env is not None:
        if hasattr(env, "_skip"):
            return int(env._skip)
        env = getattr(env, "env", None)
    return 1
