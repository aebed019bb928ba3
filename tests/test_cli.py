"""Bad input through the real CLI: one line on stderr, no traceback, non-zero exit, no run folder."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from tests.conftest import run_zoo

BAD_TRAIN = [
    (["train", "cartpol"], "unknown task 'cartpol' (did you mean: cartpole"),
    (["train", "cartpole", "--algo", "ppo2"], "unknown algorithm 'ppo2' (did you mean: ppo"),
    (["train", "half-cheetah", "--algo", "dqn"], "dqn cannot act in half-cheetah's Box action space"),
    (["train", "cartpole", "--algo", "sac"], "sac cannot act in cartpole's Discrete action space"),
    (["train", "cartpole", "--steps", "0"], "expected a positive whole number, got '0'"),
    (["train", "cartpole", "--steps", "-5"], "expected a positive whole number, got '-5'"),
    (["train", "cartpole", "--steps", "abc"], "expected a positive whole number, got 'abc'"),
    (["train", "cartpole", "--steps", "1.5"], "expected a positive whole number, got '1.5'"),
    (["train", "cartpole", "--set", "n_step=8"], "unknown key 'n_step' (did you mean: n_steps"),
    (["train", "cartpole", "--set", "learning_rate"], "expected key=value"),
    (["train", "fetch-reach", "--set", "env_kwargs.dens=true"], "has no option 'dens'"),
]


def assert_one_line_error(result, expected: str) -> None:
    assert result.returncode != 0, result.stdout
    lines = result.stderr.strip().splitlines()
    errors = [line for line in lines if "error" in line]
    assert "Traceback" not in result.stderr, result.stderr
    assert len(errors) == 1, result.stderr
    assert expected in errors[0], errors[0]


@pytest.mark.parametrize(("args", "expected"), BAD_TRAIN, ids=[" ".join(a) for a, _ in BAD_TRAIN])
def test_bad_train_input(args: list[str], expected: str, runs_dir: Path) -> None:
    result = run_zoo(*args, "--runs-dir", str(runs_dir))
    assert_one_line_error(result, expected)
    assert not runs_dir.exists() or not any(runs_dir.rglob("config.yml"))


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A real run folder from a tiny budget, trained through the CLI."""
    runs = tmp_path_factory.mktemp("runs")
    result = run_zoo("train", "cartpole", "--steps", "512", "--runs-dir", str(runs), "--quiet")
    assert result.returncode == 0, result.stderr
    run = Path(result.stdout.strip().splitlines()[-1])  # the run folder is the last line
    assert run.is_dir() and run.parent.parent.parent == runs
    return run


def test_run_folder_anatomy(tiny_run: Path) -> None:
    for name in ["config.yml", "command.txt", "meta.yml", "model.zip", "best_model.zip",
                 "evaluations.csv"]:
        assert (tiny_run / name).is_file(), name
    assert any((tiny_run / "tb").rglob("events.out.tfevents.*"))
    header, *rows = (tiny_run / "evaluations.csv").read_text().splitlines()
    assert header == "timesteps,mean_return,std_return,success_rate,episodes,wall_s"
    assert rows and rows[-1].startswith("512,")
    assert "zoo train cartpole --steps 512" in (tiny_run / "command.txt").read_text()
    assert not list(tiny_run.rglob(".*.tmp*")), "temporary files left behind"


def test_eval_from_the_folder_alone(tiny_run: Path, tmp_path: Path) -> None:
    moved = tmp_path / "elsewhere"
    shutil.copytree(tiny_run, moved)
    result = run_zoo("eval", str(moved), "--episodes", "3", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "over 3 episodes" in result.stdout


def _snapshot(path: Path) -> dict[str, float]:
    return {str(p): p.stat().st_mtime for p in path.rglob("*")}


def test_bad_eval_input(tiny_run: Path, tmp_path: Path) -> None:
    not_a_run = tmp_path / "empty"
    not_a_run.mkdir()
    no_model = tmp_path / "no-model"
    shutil.copytree(tiny_run, no_model)
    (no_model / "model.zip").unlink()
    corrupt = tmp_path / "corrupt"
    shutil.copytree(tiny_run, corrupt)
    (corrupt / "model.zip").write_bytes(b"this is not a zip file")
    before = _snapshot(tmp_path)
    cases = [
        ([str(tmp_path / "missing")], "does not exist"),
        ([str(not_a_run)], "is not a run folder (no config.yml)"),
        ([str(no_model)], "has no model.zip"),
        ([str(corrupt)], "could not be loaded"),
        ([str(tiny_run), "--episodes", "0"], "expected a positive whole number, got '0'"),
    ]
    for args, expected in cases:
        assert_one_line_error(run_zoo("eval", *args), expected)
    assert _snapshot(tmp_path) == before, "a failed eval changed files"


def test_tasks_table_lists_every_task() -> None:
    result = run_zoo("tasks")
    assert result.returncode == 0, result.stderr
    header, *rows = result.stdout.splitlines()
    assert header.split()[:3] == ["task", "family", "source"]
    assert len(rows) == 22
    hand = next(r for r in rows if r.startswith("hand-manipulate "))
    assert "HandManipulateBlockRotateZ-v1" in hand and "yes" in hand and "tqc" in hand
    assert "Box(84, 84, 4)" in next(r for r in rows if r.startswith("pong "))
