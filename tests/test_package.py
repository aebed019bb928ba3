"""The suite as a package: a wheel built from the source tree carries the configs, records and trained
policies, installs into a fresh virtual environment away from the checkout and trains and evaluates
there; a missing extra is one line naming it; a user's config folder adds or replaces blocks."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
import tomllib
import zipfile
from pathlib import Path

import pytest

from tasks.extras import EXTRAS
from tests.conftest import ROOT, assert_one_line_error, run_zoo
from zoo.config import loading

PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
# what the wheel is built from: the files pyproject.toml names, copied so the build leaves the checkout clean
SOURCES = ("pyproject.toml", "README.md", "LICENSE", "zoo", "tasks", "hyperparams", "policies")


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Path:
    src = tmp_path_factory.mktemp("src")
    for name in SOURCES:
        copy = shutil.copytree if (ROOT / name).is_dir() else shutil.copy2
        copy(ROOT / name, src / name, **({"ignore": shutil.ignore_patterns("__pycache__")}
                                         if (ROOT / name).is_dir() else {}))
    out = tmp_path_factory.mktemp("dist")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", str(out), str(src)],
                   check=True, capture_output=True, text=True, timeout=600)
    (found,) = out.glob("robot_zoo-*.whl")
    return found


def test_the_wheel_holds_every_package_and_the_data(wheel: Path) -> None:
    names = set(zipfile.ZipFile(wheel).namelist())
    packages = {str(p.parent.relative_to(ROOT)).replace("/", ".") for top in ("zoo", "tasks")
                for p in (ROOT / top).rglob("__init__.py")}
    assert packages <= set(PYPROJECT["tool"]["setuptools"]["packages"]), "a package pyproject.toml does not list"
    for package in packages:
        assert f"{package.replace('.', '/')}/__init__.py" in names, package
    shipped = {f"zoo/hyperparams/{p.relative_to(ROOT / 'hyperparams')}" for p in (ROOT / "hyperparams").rglob("*.yml")}
    assert shipped and shipped <= names, sorted(shipped - names)[:5]
    policies = {f"zoo/policies/{p.relative_to(ROOT / 'policies')}" for p in (ROOT / "policies").glob("*/*")}
    assert policies <= names, sorted(policies - names)[:5]
    assert "zoo/hyperparams/records/hand-manipulate.tqc.yml" in names
    assert not any(n.startswith(("tests/", "benchmarks/")) for n in names)


@pytest.fixture(scope="module")
def installed(wheel: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A fresh venv with the wheel installed; the dependencies come from this venv's site-packages
    through a .pth line (installing torch, MuJoCo and JAX again would take minutes), which adds the
    folder to the path without running its .pth files, so the checkout's editable install stays out."""
    venv = tmp_path_factory.mktemp("venv")
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True, timeout=120)
    site = next((venv / "lib").glob("python3*/site-packages"))
    (site / "deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    subprocess.run([sys.executable, "-m", "pip", "--python", str(venv / "bin" / "python"), "install", "-q",
                    "--no-deps", "--no-index", str(wheel)], check=True, capture_output=True, timeout=300)
    return venv


def _zoo(venv: Path, *args: str, cwd: Path, env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([str(venv / "bin" / "zoo"), *args], cwd=cwd, capture_output=True, text=True,
                          timeout=600, env={**os.environ, "PYTHONUNBUFFERED": "1", **(env or {})})


def test_the_installed_wheel_trains_and_evaluates_cartpole_away_from_the_checkout(installed: Path,
                                                                                 tmp_path: Path) -> None:
    where = subprocess.run([str(installed / "bin" / "python"), "-c",
                            "import zoo, zoo.config.loading as c; print(zoo.__file__); print(c.HYPERPARAMS_DIR)"],
                           cwd=tmp_path, capture_output=True, text=True, check=True).stdout.split()
    assert all(Path(p).is_relative_to(installed) for p in where), where  # the wheel's code and configs
    listed = _zoo(installed, "tasks", cwd=tmp_path)
    assert listed.returncode == 0, listed.stderr
    assert "hand-manipulate" in listed.stdout and "tqc" in listed.stdout
    trained = _zoo(installed, "train", "cartpole", "--runs-dir", "runs", cwd=tmp_path)
    assert trained.returncode == 0, trained.stderr[-2000:]
    assert "solved: mean_return >= 500" in trained.stderr, trained.stderr[-2000:]
    run = tmp_path / trained.stdout.strip().splitlines()[-1]
    assert run.is_dir() and run.is_relative_to(tmp_path)
    evaluated = _zoo(installed, "eval", str(run), "--episodes", "10", cwd=tmp_path)
    assert evaluated.returncode == 0, evaluated.stderr
    mean = float(evaluated.stdout.split("return ")[1].split()[0])
    assert mean >= 475, evaluated.stdout  # CartPole-v1's solved threshold, on 10 fresh episodes


# Run the CLI with every optional package made unimportable: the base install, as pip would leave it.
_WITHOUT_EXTRAS = """
import importlib.abc, sys
BLOCKED = {blocked!r}
class Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in BLOCKED:
            raise ModuleNotFoundError(f"No module named {{name!r}}")
sys.meta_path.insert(0, Block())
from zoo.cli import main
sys.exit(main(sys.argv[1:]))
"""


def _without_extras(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    code = _WITHOUT_EXTRAS.format(blocked=sorted(EXTRAS))
    return subprocess.run([sys.executable, "-c", code, *args], cwd=cwd, capture_output=True, text=True,
                          timeout=600, env={**os.environ, "PYTHONPATH": str(ROOT)})


def test_the_base_install_trains_and_names_each_missing_extra(tmp_path: Path) -> None:
    base = _without_extras("train", "cartpole", "--steps", "512", "--runs-dir", str(tmp_path), "--quiet",
                           cwd=tmp_path)
    assert base.returncode == 0, base.stderr[-2000:]
    run = base.stdout.strip().splitlines()[-1]
    for args, extra in ((["train", "pong"], "atari"), (["train", "walker-walk"], "dmc"),
                        (["train", "hand-reach"], "sbx"), (["record", run], "rerun"),
                        (["export", run], "onnx"), (["dashboard", str(tmp_path)], "dashboard"),
                        (["video", run, "--out", str(tmp_path / "a.mp4")], "video"), (["demos", "--list"], "demos"),
                        (["tune", "cartpole", "--storage", "postgresql+psycopg://u:p@127.0.0.1:1/x"], "postgres")):
        result = _without_extras(*args, cwd=tmp_path)
        assert_one_line_error(result, f"need the {extra!r} extra")
        assert f"robot-zoo[{extra}]" in result.stderr


def test_every_extra_named_in_code_is_an_extra_of_pyproject() -> None:
    extras = PYPROJECT["project"]["optional-dependencies"]
    assert set(EXTRAS.values()) <= set(extras), set(EXTRAS.values()) - set(extras)
    everything = extras["all"][0]
    assert all(name in everything for name in set(EXTRAS.values())), everything
    for module, extra in EXTRAS.items():  # the import name belongs to a distribution the extra installs
        dist = {"cv2": "opencv-python-headless", "ale_py": "ale-py", "dm_control": "dm-control",
                "rerun": "rerun-sdk", "rerun_cli": "rerun-sdk", "imageio_ffmpeg": "imageio-ffmpeg",
                "sbx": "sbx-rl", "optuna_dashboard": "optuna-dashboard"}.get(module, module)
        assert any(req.lower().startswith(dist.lower()) for req in extras[extra]), (module, extra)


def test_a_users_config_folder_adds_and_replaces_blocks(tmp_path: Path) -> None:
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "ppo.yml").write_text("cartpole:\n  policy: MlpPolicy\n  n_envs: 2\n  n_steps: 64\n  batch_size: 64\n"
                                  "  n_timesteps: 256\n  eval_freq: 128\n")
    result = run_zoo("train", "cartpole", "--config-dir", str(mine), "--runs-dir", str(tmp_path / "runs"),
                     cwd=tmp_path)
    assert result.returncode == 0, result.stderr[-2000:]
    assert f"comes from your {mine / 'ppo.yml'}" in result.stderr
    run = Path(result.stdout.strip().splitlines()[-1])
    assert "n_steps: 64" in (run / "config.yml").read_text()
    env = {"ZOO_CONFIG_DIR": str(mine)}  # the variable does the same, and adds a task's algorithm too
    (mine / "a2c.yml").write_text("inverted-pendulum:\n  policy: MlpPolicy\n  n_timesteps: 200\n"
                                  "  eval_freq: 100\n  eval_episodes: 2\n")
    assert "a2c" not in loading.tasks_with_config()["inverted-pendulum"]  # no shipped a2c config for it
    added = run_zoo("train", "inverted-pendulum", "--algo", "a2c", "--runs-dir", str(tmp_path / "runs"),
                    cwd=tmp_path, env=env)
    assert added.returncode == 0, added.stderr[-2000:]
    assert (Path(added.stdout.strip().splitlines()[-1]) / "config.yml").is_file()
    missing = run_zoo("train", "cartpole", "--runs-dir", str(tmp_path / "runs"), cwd=tmp_path,
                      env={"ZOO_CONFIG_DIR": str(tmp_path / "nowhere")})
    assert_one_line_error(missing, "ZOO_CONFIG_DIR")
    assert not (tmp_path / "runs" / "cartpole" / "ppo").exists() or len(list((tmp_path / "runs" / "cartpole"
                                                                               / "ppo").iterdir())) == 1
