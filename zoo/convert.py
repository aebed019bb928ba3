"""``zoo convert RUN``: bring a run folder made before safe loading into the data-only format.

This is the one command that unpickles. Old ``vecnormalize.pkl`` statistics are read through an
allow-list of the classes they hold (anything else is refused unread) and become
``vecnormalize.npz`` (the pickle is then removed). Old SBX model files keep their weights only in
pickled objects (SBX train states whose optimisers are closures: code), which no allow-list can
read safely, so they are converted (gaining the msgpack entry of their weights) only with
``trust=True`` (``zoo convert RUN --trust``), for folders the user made. SB3 (torch) model files
already load as data (their ``.pth`` weights), so they are left as they are."""

from __future__ import annotations

import io
import pickle
import zipfile
from pathlib import Path

from stable_baselines3.common.vec_env import VecNormalize

import tasks
from zoo.config.algos import get_algo
from zoo.core.atomic import atomic_path
from zoo.core.errors import ZooError
from zoo.learners.sb3.envs import make_vec_env
from zoo.runs import layout, weights

# every class an SB3 VecNormalize pickle holds (the statistics, the spaces, NumPy's arrays); anything
# else (os.system, builtins.eval, a class of a package of the folder's choosing) is refused unread
STATS_CLASSES = {
    ("stable_baselines3.common.vec_env.vec_normalize", "VecNormalize"),
    ("stable_baselines3.common.running_mean_std", "RunningMeanStd"),
    *(("gymnasium.spaces." + module, cls) for module, cls in (
        ("box", "Box"), ("discrete", "Discrete"), ("dict", "Dict"), ("tuple", "Tuple"),
        ("multi_discrete", "MultiDiscrete"), ("multi_binary", "MultiBinary"))),
    ("collections", "OrderedDict"), ("copyreg", "_reconstructor"), ("builtins", "object"),
    *((numpy, name) for numpy in ("numpy.core.multiarray", "numpy._core.multiarray")
      for name in ("_reconstruct", "scalar")),
    ("numpy", "ndarray"), ("numpy", "dtype"),
    *(("numpy.random._pickle", name) for name in ("__generator_ctor", "__bit_generator_ctor", "__randomstate_ctor")),
    *(("numpy.random." + module, cls) for module, cls in (("_pcg64", "PCG64"), ("_mt19937", "MT19937"),
                                                          ("bit_generator", "SeedSequence"),
                                                          ("bit_generator", "__pyx_unpickle_SeedSequence"))),
}


class _StatsUnpickler(pickle.Unpickler):
    """Unpickles only the classes of ``STATS_CLASSES``: a payload's first foreign name stops it."""

    def find_class(self, module: str, name: str):
        if (module, name) not in STATS_CLASSES:
            raise pickle.UnpicklingError(f"{module}.{name} is not part of VecNormalize statistics")
        return super().find_class(module, name)


def _unpickle_stats(blob: bytes) -> VecNormalize:
    """An old ``vecnormalize.pkl``, read through the allow-list above (never a plain pickle.loads)."""
    try:
        venv = _StatsUnpickler(io.BytesIO(blob)).load()
    except pickle.UnpicklingError as exc:
        raise ZooError(f"refused: {exc}; the file is not statistics zoo wrote, and nothing of it ran") from None
    if not isinstance(venv, VecNormalize):
        raise ZooError(f"not VecNormalize statistics but a {type(venv).__name__}")
    return venv


def _stats(run: Path) -> list[Path]:
    converted = []
    for folder in [run, *sorted((run / "checkpoints").glob("step-*"))]:
        for new, old in layout.LEGACY_STATS.items():
            if not (folder / old).is_file():
                continue
            venv = _unpickle_stats((folder / old).read_bytes())
            with atomic_path(folder / new) as tmp:
                weights.save_stats(venv, tmp)
            (folder / old).unlink()
            converted.append(folder / new)
    return converted


def _old_models(spec: layout.RunSpec) -> list[Path]:
    """The SBX model files of the run without their msgpack weights."""
    if spec.deep.backend != "sbx":
        return []
    files = [spec.path / layout.MODEL, spec.path / layout.BEST_MODEL,
             *sorted((spec.path / "checkpoints").glob("step-*/model.zip"))]
    return [f for f in files if f.is_file() and weights.JAX_PARAMS not in zipfile.ZipFile(f).namelist()]


def _models(spec: layout.RunSpec, todo: list[Path]) -> list[Path]:
    """Old SBX model files loaded the old (pickle) way, SBX's own loader, and given the entry."""
    if not todo:
        return []
    cls = get_algo(spec.algo).load_class("sbx")
    # an env of the run's task: SBX rebuilds a HER replay buffer around one even to read weights
    env = make_vec_env(tasks.get(spec.task), spec.deep, spec.seed, n_envs=1, training=False)
    try:
        for path in todo:
            model = cls.load(str(path), env=env, device="cpu")  # SB3's loader unpickles: the trusted step
            with atomic_path(path) as tmp:
                weights.save_model(model, tmp)
    finally:
        env.close()
    return todo


def convert(run: Path, trust: bool = False) -> list[Path]:
    """Convert ``run`` in place; returns the files written (none when it was already converted).
    ``trust``: also old SBX model files, by unpickling them."""
    spec = layout.load_run(run)
    if get_algo(spec.algo).tabular:  # a .npy table, already data
        return []
    try:
        models = _old_models(spec)
        if models and not trust:  # refused before anything is written
            raise ZooError(f"{models[0]} keeps its SBX weights only in pickled objects, which run code when read; "
                           f"only if you made {run} yourself: zoo convert {run} --trust (or retrain it)")
        return _stats(run) + _models(spec, models)
    except (OSError, zipfile.BadZipFile, EOFError, AttributeError, ModuleNotFoundError) as exc:
        raise ZooError(f"{run} could not be converted ({type(exc).__name__}: {exc}); its files are "
                       f"corrupt or from another program") from None
