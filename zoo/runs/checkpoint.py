"""Checkpoints that survive any interruption: ``checkpoints/step-<N>/`` holds the model (with its
optimiser state and step counter), VecNormalize statistics, the replay buffer (HER included), the
RNG states and the trainer's own counters. Each is written into a temporary folder and renamed into
place in one step, then ``checkpoints/latest`` names it, so a kill at any moment leaves the
previous checkpoint whole. The two newest are kept."""

from __future__ import annotations

import contextlib
import errno
import json
import os
import random
import re
import shutil
from pathlib import Path
from typing import Any, cast

import numpy as np
import torch
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm

from zoo.core.atomic import atomic_path, fsync
from zoo.core.errors import DiskFull, ZooError
from zoo.runs import layout, weights

FOLDER = "checkpoints"
LATEST = "latest"
KEEP = 2
BUFFER = "replay_buffer.npz"


def _arrays(buffer: Any) -> dict[str, np.ndarray]:
    """Every array of a replay buffer (ReplayBuffer, DictReplayBuffer, HerReplayBuffer), by name."""
    found = {}
    for name, value in vars(buffer).items():
        if isinstance(value, np.ndarray) and value.dtype != object:  # HER's info dicts are not kept
            found[name] = value
        elif isinstance(value, dict) and value and all(isinstance(v, np.ndarray) for v in value.values()):
            found.update({f"{name}/{key}": v for key, v in value.items()})
    return found


def save_buffer(buffer: Any, path: Path) -> None:
    """The filled part of a replay buffer as plain arrays (``.npz``, no pickle): a buffer of 1M
    transitions holding 2k costs kilobytes, not the full preallocated size."""
    filled = buffer.buffer_size if buffer.full else buffer.pos
    arrays: dict[str, Any] = {name: (a[:filled] if a.shape[:1] == (buffer.buffer_size,) else a)
                              for name, a in _arrays(buffer).items()}
    meta = np.array(json.dumps({"pos": int(buffer.pos), "full": bool(buffer.full), "filled": int(filled)}))
    with path.open("wb") as fh:
        np.savez(fh, __meta__=meta, **arrays)


def load_buffer(buffer: Any, path: Path) -> None:
    """Fill a freshly built replay buffer of the same size from ``save_buffer``'s file."""
    with np.load(path, allow_pickle=False) as data:
        meta = json.loads(str(data["__meta__"]))
        for name, target in _arrays(buffer).items():
            saved = data[name]
            if target.shape[:1] == (buffer.buffer_size,) and saved.shape[0] == meta["filled"]:
                target[: meta["filled"]] = saved
            else:
                target[...] = saved
    buffer.pos, buffer.full = meta["pos"], meta["full"]

def rng_state() -> dict[str, Any]:
    """Python, NumPy and torch RNG states as JSON data (no pickle)."""
    kind, keys, pos, has_gauss, cached = cast(tuple[str, np.ndarray, int, int, float], np.random.get_state())
    return {"python": [random.getstate()[0], list(random.getstate()[1]), random.getstate()[2]],
            "numpy": [kind, keys.tolist(), int(pos), int(has_gauss), float(cached)],
            "torch": torch.get_rng_state().tolist()}


def set_rng_state(state: dict[str, Any]) -> None:
    version, internal, gauss = state["python"]
    random.setstate((version, tuple(internal), gauss))
    kind, keys, pos, has_gauss, cached = state["numpy"]
    np.random.set_state((kind, np.asarray(keys, dtype=np.uint32), pos, has_gauss, cached))
    torch.set_rng_state(torch.tensor(state["torch"], dtype=torch.uint8))


STEP = re.compile(r"step-(\d+)")  # the only folder names a checkpoint has


def _complete(path: Path) -> bool:
    return path.is_dir() and (path / "model.zip").is_file() and (path / "state.json").is_file()


def complete(run: Path) -> list[Path]:
    """The run's complete checkpoints (renamed into place whole), newest step first. A folder only
    becomes ``step-<N>`` by that rename, so the newest complete one is the newest a run can resume
    from, whatever ``checkpoints/latest`` says: a missing, deleted, foreign or hand-edited name in it
    changes nothing."""
    folder = run / FOLDER
    if not folder.is_dir():
        return []
    found = [p for p in folder.iterdir() if STEP.fullmatch(p.name) and _complete(p)]
    return sorted(found, key=step_of, reverse=True)


def latest(run: Path) -> Path | None:
    """The newest complete checkpoint of a run, or None."""
    found = complete(run)
    return found[0] if found else None


def progress(run: Path) -> str:
    """What a run would lose if it started over ('' for nothing): evaluation rows, a saved model."""
    lost = []
    if rows := len(layout.evaluations(run)):
        lost.append(f"{rows} evaluation row{'s' if rows > 1 else ''}")
    if (run / layout.MODEL).is_file():
        lost.append(layout.MODEL)
    if (run / FOLDER).is_dir() and any(STEP.fullmatch(p.name) for p in (run / FOLDER).iterdir()):
        lost.append("incomplete checkpoints")
    return " and ".join(lost)


def no_resume(spec: layout.RunSpec) -> str:
    return (f"{spec.path} has no complete checkpoint to resume from, and starting it over would overwrite "
            f"its {progress(spec.path)}; start a new run instead: zoo train {spec.task} --algo {spec.algo} "
            f"--seed {spec.seed}")


def step_of(path: Path) -> int:
    """The step a checkpoint folder (``step-<N>``) was written at."""
    match = STEP.fullmatch(path.name)
    if match is None:
        raise ZooError(f"{path}: not a checkpoint folder (step-<N>)")
    return int(match.group(1))


def save_model(model: BaseAlgorithm, run: Path, name: str = layout.MODEL) -> None:
    """Save the model and, beside it, the normalisation statistics it acts with (the best model keeps
    those of the moment it was best: training goes on updating them) as one unit: both are written
    and flushed before either is renamed into place, and the statistics carry the model's step, so
    the one moment a kill could part them (between the two renames) is caught when they are read
    (``zoo.runs.weights.check_pair``)."""
    venv = model.get_vec_normalize_env()
    with contextlib.ExitStack() as stack:
        stats = stack.enter_context(atomic_path(layout.stats_file(run, name))) if venv is not None else None
        tmp = stack.enter_context(atomic_path(run / name))
        weights.save_model(model, tmp)
        if stats is not None and venv is not None:
            weights.save_stats(venv, stats, step=model.num_timesteps)
    # the ExitStack renames the model first, then its statistics


def save(run: Path, model: BaseAlgorithm, state: dict[str, Any]) -> Path:
    """Write a checkpoint of ``model`` at its current step; ENOSPC keeps the previous one intact."""
    folder = run / FOLDER
    folder.mkdir(exist_ok=True)
    final = folder / f"step-{model.num_timesteps}"
    tmp = folder / f".tmp-{final.name}-{os.getpid()}"
    previous = latest(run)
    for stale in folder.glob(".tmp-*"):  # left by a process killed mid-write
        shutil.rmtree(stale, ignore_errors=True)
    try:
        tmp.mkdir()
        weights.save_model(model, tmp / "model.zip")
        venv = model.get_vec_normalize_env()
        if venv is not None:
            weights.save_stats(venv, tmp / layout.VECNORMALIZE, step=model.num_timesteps)
        if isinstance(model, OffPolicyAlgorithm) and model.replay_buffer is not None:
            save_buffer(model.replay_buffer, tmp / BUFFER)
        (tmp / "rng.json").write_text(json.dumps(rng_state()))
        (tmp / "state.json").write_text(json.dumps({**state, "step": model.num_timesteps}))
        for path in [*tmp.iterdir(), tmp]:  # on disk before the rename that makes it the newest
            fsync(path)
        if final.exists():
            shutil.rmtree(final)
        os.replace(tmp, final)
        fsync(folder)
        layout.write_text(folder / LATEST, final.name + "\n")
    except OSError as exc:
        shutil.rmtree(tmp, ignore_errors=True)
        if exc.errno == errno.ENOSPC:
            kept = f"the previous checkpoint {previous} is intact" if previous else "no checkpoint was kept"
            raise DiskFull(f"disk full while writing checkpoint {final}; {kept}: free space, then "
                           f"resume with: zoo train --resume {run}") from None
        raise
    prune(folder, final)
    return final


def prune(folder: Path, final: Path) -> None:
    """Keep ``final`` and the newest KEEP - 1 checkpoints before it; a higher step than ``final`` is
    what an earlier attempt left unfinished past the point this run resumed from."""
    others = [p for p in folder.iterdir() if STEP.fullmatch(p.name) and p != final]
    before = sorted((p for p in others if step_of(p) < step_of(final)), key=step_of)
    after = [p for p in others if step_of(p) > step_of(final)]
    for old in [*before[: max(len(before) - (KEEP - 1), 0)], *after]:
        shutil.rmtree(old, ignore_errors=True)


def restore(path: Path, model: BaseAlgorithm) -> dict[str, Any]:
    """Load a checkpoint's replay buffer and RNG states into ``model``; returns the trainer state.
    Every file is read as data (``.npz`` without pickle, JSON); one that is not is a ZooError."""
    name = BUFFER
    try:
        if isinstance(model, OffPolicyAlgorithm) and (path / BUFFER).is_file():
            load_buffer(model.replay_buffer, path / BUFFER)
        name = "rng.json"
        set_rng_state(json.loads((path / name).read_bytes()))
        name = "state.json"
        state = json.loads((path / name).read_bytes())
    except (ValueError, KeyError, TypeError, OSError) as exc:  # JSON, npz (pickled arrays) and shape errors
        raise ZooError(f"{path / name} could not be read as checkpoint data ({type(exc).__name__}); the "
                       f"checkpoint is corrupt: delete {path} to resume from the one before, or retrain") \
            from None
    if not isinstance(state, dict):
        raise ZooError(f"{path / 'state.json'}: not a checkpoint state (a JSON object); delete {path} or retrain")
    return state
