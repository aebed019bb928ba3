"""``zoo convert RUN``: bring a run folder made before safe loading into the data-only format.

This is the one command that unpickles, and only what the user asks it to, on files they trust:
old ``vecnormalize.pkl`` statistics become ``vecnormalize.npz`` (the pickle is then removed), and
SBX model files gain the msgpack entry of their weights. SB3 (torch) model files already load as
data (their ``.pth`` weights), so they are left as they are."""

from __future__ import annotations

import pickle
import zipfile
from pathlib import Path

from stable_baselines3.common.vec_env import VecNormalize

from zoo import runs, weights
from zoo.errors import ZooError


def _unpickle_stats(blob: bytes) -> VecNormalize:
    """An old ``vecnormalize.pkl``, unpickled: the trusted step this command exists for."""
    venv = pickle.loads(blob)  # the one sanctioned unpickling (tests/test_reliability.py)
    if not isinstance(venv, VecNormalize):
        raise ZooError(f"not VecNormalize statistics but a {type(venv).__name__}")
    return venv


def _stats(run: Path) -> list[Path]:
    converted = []
    for folder in [run, *sorted((run / "checkpoints").glob("step-*"))]:
        for new, old in runs.LEGACY_STATS.items():
            if not (folder / old).is_file():
                continue
            venv = _unpickle_stats((folder / old).read_bytes())
            with runs.atomic_path(folder / new) as tmp:
                weights.save_stats(venv, tmp)
            (folder / old).unlink()
            converted.append(folder / new)
    return converted


def _models(spec: runs.RunSpec) -> list[Path]:
    """SBX model files without their msgpack weights: loaded the old (pickle) way, entry added."""
    if spec.hyperparams.backend != "sbx":
        return []
    import tasks
    from zoo.algos import get_algo
    from zoo.envs import make_vec_env

    files = [spec.path / runs.MODEL, spec.path / runs.BEST_MODEL,
             *sorted((spec.path / "checkpoints").glob("step-*/model.zip"))]
    todo = [f for f in files if f.is_file() and weights.JAX_PARAMS not in zipfile.ZipFile(f).namelist()]
    if not todo:
        return []
    cls = get_algo(spec.algo).load_class("sbx")
    env = make_vec_env(tasks.get(spec.task), spec.hyperparams, spec.seed, n_envs=1, training=False)
    try:
        for path in todo:
            model = cls.load(str(path), env=env, device="cpu")  # SB3's loader unpickles: the trusted step
            with runs.atomic_path(path) as tmp:
                weights.save_model(model, tmp)
    finally:
        env.close()
    return todo


def convert(run: Path) -> list[Path]:
    """Convert ``run`` in place; returns the files written (none when it was already converted)."""
    spec = runs.load_run(run)
    if getattr(spec.hyperparams, "backend", None) is None:  # tabular: a .npy table, already data
        return []
    try:
        return _stats(run) + _models(spec)
    except (OSError, zipfile.BadZipFile, EOFError, AttributeError, ModuleNotFoundError) as exc:
        raise ZooError(f"{run} could not be converted ({type(exc).__name__}: {exc}); its files are "
                       f"corrupt or from another program") from None
