"""Checkpoints that survive any interruption: ``checkpoints/step-<N>/`` holds the model (with its
optimiser state and step counter), VecNormalize statistics, the replay buffer (HER included), the
RNG states and the trainer's own counters. Each is written into a temporary folder and renamed into
place in one step, then ``checkpoints/latest`` names it, so a kill at any moment leaves the
previous checkpoint whole. The two newest are kept."""

from __future__ import annotations

import errno
import json
import os
import random
import shutil
from pathlib import Path
from typing import Any

import numpy as np
import torch
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm

from zoo import runs, weights
from zoo.errors import ZooError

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
    arrays = {name: (a[:filled] if a.shape[:1] == (buffer.buffer_size,) else a)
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
    kind, keys, pos, has_gauss, cached = np.random.get_state()
    return {"python": [random.getstate()[0], list(random.getstate()[1]), random.getstate()[2]],
            "numpy": [kind, keys.tolist(), int(pos), int(has_gauss), float(cached)],
            "torch": torch.get_rng_state().tolist()}


def set_rng_state(state: dict[str, Any]) -> None:
    version, internal, gauss = state["python"]
    random.setstate((version, tuple(internal), gauss))
    kind, keys, pos, has_gauss, cached = state["numpy"]
    np.random.set_state((kind, np.asarray(keys, dtype=np.uint32), pos, has_gauss, cached))
    torch.set_rng_state(torch.tensor(state["torch"], dtype=torch.uint8))


def latest(run: Path) -> Path | None:
    """The newest complete checkpoint of a run, or None."""
    pointer = run / FOLDER / LATEST
    if not pointer.is_file():
        return None
    path = run / FOLDER / pointer.read_text().strip()
    return path if (path / "model.zip").is_file() and (path / "state.json").is_file() else None


def step_of(path: Path) -> int:
    """The step a checkpoint folder (``step-<N>``) was written at."""
    return int(path.name.split("-")[1])


def save_model(model: BaseAlgorithm, run: Path, name: str = runs.MODEL) -> None:
    """Save the model and, beside it, the normalisation statistics it acts with, atomically: the best
    model keeps those of the moment it was best (training goes on updating them)."""
    with runs.atomic_path(run / name) as tmp:
        weights.save_model(model, tmp)
    venv = model.get_vec_normalize_env()
    if venv is not None:
        with runs.atomic_path(runs.stats_file(run, name)) as tmp:
            weights.save_stats(venv, tmp)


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
            weights.save_stats(venv, tmp / runs.VECNORMALIZE)
        if isinstance(model, OffPolicyAlgorithm) and model.replay_buffer is not None:
            save_buffer(model.replay_buffer, tmp / BUFFER)
        (tmp / "rng.json").write_text(json.dumps(rng_state()))
        (tmp / "state.json").write_text(json.dumps({**state, "step": model.num_timesteps}))
        if final.exists():
            shutil.rmtree(final)
        os.replace(tmp, final)
        runs.write_text(folder / LATEST, final.name + "\n")
    except OSError as exc:
        shutil.rmtree(tmp, ignore_errors=True)
        if exc.errno == errno.ENOSPC:
            kept = f"the previous checkpoint {previous} is intact" if previous else "no checkpoint was kept"
            raise ZooError(f"disk full while writing checkpoint {final}; {kept}: free space, then "
                           f"resume with: zoo train --resume {run}") from None
        raise
    for old in sorted(folder.glob("step-*"), key=step_of)[:-KEEP]:
        shutil.rmtree(old, ignore_errors=True)
    return final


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
