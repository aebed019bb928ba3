"""Property-based tests (hypothesis): generated config values, config files and CLI arguments.

Whatever they are, the suite either accepts them or refuses them in one line: no traceback (an
exception other than the suite's own errors, or argparse's exit), and nothing written on refusal.
``zoo train`` runs in-process up to the point where it would build the environments, where a
stand-in learner ends it; 1,150 inputs in all, about a minute.
"""

from __future__ import annotations

import contextlib
import io
import string
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from zoo import cli
from zoo.cli import arguments, commands
from zoo.config import loading, schema
from zoo.config.algos import get_algo
from zoo.core.errors import KNOWN_ERRORS

TASKS = ("cartpole", "hand-manipulate", "fetch-push", "walker-walk", "pong", "mine-field")
KEYS = sorted({*schema.Hyperparams.model_fields, "stop_when.minutes", "stop_when.steps", "stop_when.mean_return",
               "stop_when.success_rate", "stop_when.evaluations", "policy_kwargs.net_arch",
               "policy_kwargs.activation_fn", "env_kwargs.dense", "env_kwargs.action_repeat",
               "normalize.clip_obs", "shaping.action_penalty", "randomize.mass"})
YAML_TEXT = st.text(alphabet=string.printable + "äß€\u00a0", max_size=40)
SCALARS = st.one_of(st.integers(min_value=-10**30, max_value=10**30), st.floats(allow_nan=True), st.booleans(),
                    st.none(), st.text(max_size=20))
VALUES = st.recursive(SCALARS, lambda inner: st.lists(inner, max_size=4) |
                      st.dictionaries(st.text(max_size=10), inner, max_size=4), max_leaves=12)
# derandomized (the same inputs on every run: CI cannot fail by luck) and no example database in the tree
QUICK = settings(deadline=None, derandomize=True, database=None,
                 suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])


class Accepted(Exception):
    """Raised where ``zoo train`` would start building environments: the input was accepted."""


@pytest.fixture
def stand_in_learner(monkeypatch: pytest.MonkeyPatch):
    import zoo.train

    def learner(algo):
        raise Accepted

    monkeypatch.setattr(zoo.train, "learner", learner)


def _zoo_in_process(argv: list[str]) -> tuple[str, str]:
    """(outcome, stderr): 'accepted', 'refused' (exit 1 or 2); anything else raises."""
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        try:
            code = cli.main(argv)
        except Accepted:
            return "accepted", err.getvalue()
        except SystemExit as exc:  # argparse: usage errors exit 2, --help 0
            code = exc.code
    assert code in (0, 1, 2), (argv, code, err.getvalue())
    return ("accepted" if code == 0 else "refused"), err.getvalue()


def _assert_refused_in_one_line(argv: list[str], err: str, runs_dir: Path) -> None:
    lines = [line for line in err.splitlines() if line.strip() and not line.startswith(("note:", "validated"))]
    assert len(lines) == 1 and "error:" in lines[0] and "Traceback" not in err, (argv, err)
    assert not runs_dir.exists() or not any(runs_dir.rglob("*")), (argv, list(runs_dir.rglob("*")))


@settings(QUICK, max_examples=400)
@given(key=st.sampled_from(KEYS) | st.text(alphabet=string.ascii_letters + "._", min_size=1, max_size=20),
       value=YAML_TEXT, task=st.sampled_from(TASKS))
def test_any_set_override_is_accepted_or_a_known_error(key: str, value: str, task: str) -> None:
    """``--set KEY=VALUE`` with any text: a validated config or one of the suite's errors."""
    import tasks

    t = tasks.get(task)
    try:
        loading.resolve(t.name, get_algo(t.default_algo), [f"{key}={value}"])
    except KNOWN_ERRORS as exc:
        assert str(exc) and "\n" not in str(exc).strip(), str(exc)


@settings(QUICK, max_examples=250)
@given(block=st.dictionaries(st.sampled_from(KEYS) | st.text(max_size=12), VALUES, max_size=6),
       raw=st.booleans(), text=YAML_TEXT)
def test_any_config_file_is_accepted_or_refused_in_one_line(block: dict, raw: bool, text: str, tmp_path: Path,
                                                            stand_in_learner) -> None:
    """``zoo train cartpole --config FILE`` with a generated block (or raw text): accepted, or one
    line and no run folder."""
    path = tmp_path / "config.yml"
    path.write_text(text if raw else yaml.safe_dump({"cartpole": {"n_timesteps": 1000, "policy": "MlpPolicy",
                                                                  **block}}))
    runs_dir = tmp_path / "runs"
    argv = ["train", "cartpole", "--algo", "ppo", "--config", str(path), "--runs-dir", str(runs_dir), "--quiet"]
    outcome, err = _zoo_in_process(argv)
    if outcome == "refused":
        _assert_refused_in_one_line(argv, err, runs_dir)


OPTIONS = st.sampled_from(["--steps", "--seed", "--set", "--algo", "--device", "--record-every", "--backend",
                           "--resume", "--init-from", "--config"])


@settings(QUICK, max_examples=300)
@given(task=st.sampled_from([*TASKS, "cartpol", ""]) | st.text(max_size=12),
       pairs=st.lists(st.tuples(OPTIONS, YAML_TEXT), max_size=3))
def test_any_train_command_line_is_accepted_or_refused_in_one_line(task: str, pairs: list, tmp_path: Path,
                                                                   stand_in_learner) -> None:
    runs_dir = tmp_path / "runs"
    argv = ["train", task, *[part for pair in pairs for part in pair], "--runs-dir", str(runs_dir), "--quiet"]
    if any(part in ("-h", "--help") or part.startswith("--help") for part in argv):
        return  # help is not an input error
    outcome, err = _zoo_in_process(argv)
    if outcome == "refused":
        _assert_refused_in_one_line(argv, err, runs_dir)


@settings(QUICK, max_examples=200)
@given(text=YAML_TEXT | st.integers().map(str) | st.floats().map(str) | st.sampled_from(["²x16", "16x١٦", "1e400"]))
def test_argument_types_return_a_value_or_refuse_it(text: str) -> None:
    import argparse

    for parse in (arguments.positive_int, arguments.non_negative_int, arguments.positive_float, arguments.port,
                  arguments.size):
        try:
            value = parse(text)
        except argparse.ArgumentTypeError as exc:
            assert str(exc) and "\n" not in str(exc), (parse.__name__, str(exc))
        else:
            assert value is not None
    if text.strip() and not text.strip().startswith(("-", "#")):
        with contextlib.suppress(*KNOWN_ERRORS):
            commands._minutes(text)
