"""The optional packages, each with the install extra that brings it (pyproject.toml's
``[project.optional-dependencies]``): code that needs one calls ``need`` first, so a missing one is a
one-line error that names the extra to install instead of a traceback, then imports it itself by its
fixed name (nothing is imported by a name held in a variable)."""

from __future__ import annotations

import importlib.util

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
    "ray": "campaign",
    "minari": "demos",
}


class MissingExtra(TaskError):
    """An optional package is not installed."""


def install_hint(extra: str) -> str:
    return f"pip install 'robot-zoo[{extra}]' (or make install, which installs every extra)"


def need(module: str, what: str) -> None:
    """Check that ``module`` (a key of ``EXTRAS``) is installed for ``what`` (``"the Atari tasks"``,
    ``"zoo video"``), or raise ``MissingExtra`` naming the extra that installs it. Only the module's
    spec is looked up: nothing of it runs here."""
    extra = EXTRAS[module]
    try:
        found = importlib.util.find_spec(module) is not None
    except ImportError:  # an import hook that refuses it
        found = False
    if not found:
        raise MissingExtra(f"{what} need the {extra!r} extra, which is not installed: {install_hint(extra)}")
