"""``zoo video``: a run's (or a shipped policy's) deterministic policy filmed to an MP4 anyone can play
(or a looping WebP or GIF clip, for a gallery).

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
CLIP_FPS = 25  # at most: browsers play a GIF frame shorter than 20 ms as 100 ms, so faster tasks skip frames


@dataclass(frozen=True)
class Film:
    path: Path
    frames: int
    fps: float
    returns: tuple[float, ...]
    successes: tuple[float, ...]


def _even(frame: np.ndarray) -> np.ndarray:
    """H.264 in yuv420p wants even sides: drop a last row or column where one is odd."""
    height, width = frame.shape[:2]
    return frame[: height - height % 2, : width - width % 2]


def video(run: Path, out: Path | None, episodes: int, size: tuple[int, int] = DEFAULT_SIZE,
          seed: int | None = None, quiet: bool = False, seconds: float | None = None) -> Film:
    """Film ``episodes`` fresh episodes of ``run``'s ``model.zip`` into ``out`` (default
    ``<run>/video.mp4``), written under a temporary name and renamed when complete. ``seconds`` ends
    the film sooner, after that much play (a clip), inside an episode if it comes to that; the
    returns are then those of the episodes that finished. A clip (WebP, GIF) keeps every frame at
    up to ``CLIP_FPS`` and every second, third, ... frame of faster tasks, so it still plays in real
    time."""
    if out is None or out.suffix.lower() not in CLIPS:
        need("imageio_ffmpeg", "zoo video (an MP4)")
    spec = layout.load_run(run)
    task = tasks.get(spec.task)
    out = out if out is not None else run / "video.mp4"
    if out.suffix.lower() not in (".mp4", *CLIPS):
        raise ZooError(f"--out {out}: name a file ending in .mp4 (H.264), or .webp or .gif (a short looping clip)")
    if not out.parent.is_dir():
        raise ZooError(f"--out {out}: folder {out.parent} does not exist")
    stats = layout.stats_for(spec)
    model = load_for_rollout(spec, run / layout.MODEL, stats)
    fresh = seed if seed is not None else spec.seed + layout.FRESH_SEED
    env = make_vec_env(task, spec.deep, fresh, n_envs=1, training=False, render_mode="rgb_array",
                       stats=stats if spec.deep.normalize else None, render_size=size)
    inner = first_env(env)
    step_fps = max(1, int(round(inner.metadata.get("render_fps") or 30)) // max(1, _frame_skip(inner)))
    stride = -(-step_fps // CLIP_FPS) if out.suffix.lower() in CLIPS else 1
    fps = step_fps / stride
    last_step = None if seconds is None else max(1, int(round(seconds * step_fps)))
    returns: list[float] = []
    successes: list[float] = []
    frames = steps = 0
    try:
        obs: Any = env.reset()
        with atomic_path(out) as tmp:
            writer = _writer(tmp, out.suffix.lower(), fps)
            with writer, tqdm(total=episodes, unit="episode", disable=quiet, desc=f"{spec.task}") as bar:
                while len(returns) < episodes and (last_step is None or steps < last_step):
                    if steps % stride == 0:
                        frame = env.render()
                        if frame is None:
                            raise ZooError(f"{spec.task} draws no frames (it has no camera): nothing to film")
                        if frames == 0:
                            fast_offscreen(inner)
                        writer.append_data(_even(np.asarray(frame, dtype=np.uint8)))
                        frames += 1
                    steps += 1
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


CLIPS = (".gif", ".webp")  # looping clips for a page, held in memory and written at the end


class _Clip:
    """A looping clip for a gallery, written by imageio's Pillow plugin once every frame is in (it
    holds them uncompressed in memory meanwhile, so keep clips to a few episodes or ``seconds``).
    Animated WebP is the one to prefer: every browser shows it, and a scene full of texture (the
    humanoid's checkered floor) takes about a quarter of a GIF's bytes, in full colour where a GIF
    has 256."""

    def __init__(self, path: Path, suffix: str, fps: float) -> None:
        self.path, self.suffix, self.fps = path, suffix, fps
        self.frames: list[np.ndarray] = []

    def append_data(self, frame: np.ndarray) -> None:
        self.frames.append(frame)

    def __enter__(self) -> _Clip:
        return self

    def __exit__(self, kind, *_) -> None:
        if kind is None and self.frames:
            import imageio.v3 as iio

            options: dict[str, Any] = {"quality": 70} if self.suffix == ".webp" else {}
            iio.imwrite(self.path, np.stack(self.frames), extension=self.suffix, duration=round(1000 / self.fps),
                        loop=0, **options)


def _writer(tmp: Path, suffix: str, fps: float):
    if suffix in CLIPS:
        return _Clip(tmp, suffix, fps)
    return imageio.get_writer(tmp, format="FFMPEG", fps=fps, codec="libx264", quality=7, pixelformat="yuv420p",
                              macro_block_size=1)


def _frame_skip(env) -> int:
    """Frames the console advances per agent step (Atari's MaxAndSkip), so the film plays in real time."""
    while env is not None:
        if hasattr(env, "_skip"):
            return int(env._skip)
        env = getattr(env, "env", None)
    return 1
