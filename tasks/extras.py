"""The optional packages, each with the install extra that brings it (pyproject.toml's
``[project.optional-dependencies]``), imported by a fixed name so a missing one is a one-line error
that names the extra to install instead of a traceback."""

from __future__ import annotations

import importlib
from types import ModuleType

from tasks.errors import TaskError

# import name -> extra; pyproject.toml lists what each extra installs (tests/test_package.py checks both agree)
EXTRAS = {
    "sbx": "sbx", "jax": "sbx",
    "ale_py": "atari", "cv2": "atari",
    "dm_control": "dmc", "shimmy": "dmc",
    "rerun": "rerun", "rerun_cli": "rerun", "pygame": "rerun",
    "imageio_ffmpeg": "video",  # imageio itself is Gymnasium's MuJoCo renderer's, in the base install
    "onnx": "onnx", "onnxruntime": "onnx",
    "psycopg": "postgres",
    "optuna_dashboard": "dashboard",
}


class MissingExtra(TaskError):
    """An optional package is not installed."""


def install_hint(extra: str) -> str:
    return f"pip install 'robot-zoo[{extra}]' (or make install, which installs every extra)"


def need(module: str, what: str) -> ModuleType:
    """Import ``module`` (a key of ``EXTRAS``) for ``what`` (``"the Atari tasks"``, ``"zoo video"``), or
    raise ``MissingExtra`` naming the extra that installs it."""
    extra = EXTRAS[module]
    try:
        return importlib.import_module(module)
    except ImportError:
        raise MissingExtra(f"{what} need the {extra!r} extra, which is not installed: "
                           f"{install_hint(extra)}") from None
