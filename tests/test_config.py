"""Every shipped config validates; mistakes give the documented one-line errors."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

import tasks
from zoo.config import loading
from zoo.config.algos import get_algo
from zoo.core.errors import ZooError

SHIPPED = [(path.stem, task) for folder in (loading.HYPERPARAMS_DIR, loading.HYPERPARAMS_DIR / loading.UNVALIDATED)
           for path in sorted(folder.glob("*.yml"))
           for task in yaml.safe_load(path.read_text())]


@pytest.mark.parametrize(("algo", "task"), SHIPPED, ids=[f"{a}-{t}" for a, t in SHIPPED])
def test_every_shipped_config_validates(algo: str, task: str) -> None:
    get_algo(algo)  # every file is named for a registered algorithm
    tasks.get(task)  # keyed by a registered task name
    loading.load(task, algo)  # validates against the algorithm's schema and class


def test_every_task_has_a_config_for_its_default_algorithm() -> None:
    have = loading.tasks_with_config()
    for task in tasks.all_tasks():
        assert task.default_algo in have.get(task.name, []), task.name


def _write(tmp_path: Path, text: str, algo: str = "ppo") -> Path:
    (tmp_path / f"{algo}.yml").write_text(text)
    return tmp_path


def test_misspelled_key_names_file_key_and_nearest(tmp_path: Path) -> None:
    d = _write(tmp_path, "cartpole:\n  n_timesteps: 1000\n  policy: MlpPolicy\n  learning_rat: 0.001\n")
    with pytest.raises(ZooError, match=r"ppo\.yml: cartpole: unknown key 'learning_rat' "
                                       r"\(did you mean: learning_rate"):
        loading.load("cartpole", "ppo", directory=d)


def test_misspelled_nested_key(tmp_path: Path) -> None:
    d = _write(tmp_path, "cartpole:\n  n_timesteps: 1000\n  policy: MlpPolicy\n"
                         "  policy_kwargs: {net_arc: [64]}\n")
    with pytest.raises(ZooError, match=r"unknown key policy_kwargs\.net_arc \(did you mean: net_arch"):
        loading.load("cartpole", "ppo", directory=d)


def test_eval_style_string_is_refused(tmp_path: Path) -> None:
    d = _write(tmp_path, "cartpole:\n  n_timesteps: 1000\n  policy: MlpPolicy\n"
                         "  policy_kwargs: \"dict(net_arch=[64, 64], activation_fn=nn.ReLU)\"\n")
    with pytest.raises(ZooError, match="policy_kwargs must be a YAML mapping.*never evaluated"):
        loading.load("cartpole", "ppo", directory=d)


def test_unknown_activation_lists_the_choices(tmp_path: Path) -> None:
    d = _write(tmp_path, "cartpole:\n  n_timesteps: 1000\n  policy: MlpPolicy\n"
                         "  policy_kwargs: {activation_fn: nn.ReLU}\n")
    with pytest.raises(ZooError, match=r"policy_kwargs\.activation_fn: Input should be 'tanh', 'relu'"):
        loading.load("cartpole", "ppo", directory=d)


def test_python_tags_are_refused(tmp_path: Path) -> None:
    d = _write(tmp_path, "cartpole: !!python/object/apply:os.system ['echo owned']\n")
    with pytest.raises(ZooError, match=r"ppo\.yml: not valid YAML"):
        loading.load("cartpole", "ppo", directory=d)


def test_parameter_the_algorithm_lacks(tmp_path: Path) -> None:
    d = _write(tmp_path, "cartpole:\n  n_timesteps: 1000\n  policy: MlpPolicy\n  buffer_size: 100\n")
    with pytest.raises(ZooError, match="'buffer_size' is not a parameter of PPO"):
        loading.load("cartpole", "ppo", directory=d)


def test_policy_option_the_backend_lacks_names_the_backend_that_has_it() -> None:
    with pytest.raises(ZooError, match=r"policy_kwargs\.layer_norm is not an option of SAC's "
                                       r"MultiInputPolicy \(it is SBX's: set backend: sbx\)"):
        loading.load("fetch-push", "sac", ["backend=sb3", "policy_kwargs.layer_norm=true"])
    assert loading.load("fetch-push", "sac", ["policy_kwargs.layer_norm=true"]).policy_kwargs.layer_norm


def test_wrong_type_names_the_key(tmp_path: Path) -> None:
    d = _write(tmp_path, "cartpole:\n  n_timesteps: lots\n  policy: MlpPolicy\n")
    with pytest.raises(ZooError, match="cartpole: n_timesteps: .*got 'lots'"):
        loading.load("cartpole", "ppo", directory=d)


def test_missing_config_lists_algorithms_that_have_one() -> None:
    with pytest.raises(ZooError, match="no td3 config for task 'hand-manipulate'.*: tqc, sac"):
        loading.load("hand-manipulate", "td3")


def test_overrides_apply_and_nest() -> None:
    hp = loading.load("cartpole", "ppo", ["learning_rate=3e-4", "policy_kwargs.net_arch=[32, 32]",
                                         "n_envs=2"])
    assert hp.learning_rate == pytest.approx(3e-4)
    assert hp.policy_kwargs.net_arch == [32, 32]
    assert hp.n_envs == 2
    assert loading.load("cartpole", "ppo", ["learning_rate=lin_0.01"]).learning_rate == "lin_0.01"


@pytest.mark.parametrize(("raw", "value"), [("1e-8", 1e-8), ("-3E5", -3e5), ("2.5e-4", 2.5e-4), ("0.25", 0.25),
                                          ("medium", "medium"), ("[64, 64]", [64, 64]), ("true", True), ("7", 7)])
def test_command_line_values_read_as_users_mean_them(raw: str, value: object) -> None:
    """PyYAML reads ``1e-8`` (no dot) as a string; ``zoo tune --fix ent_coef=1e-8`` was refused as
    outside the search space because of it."""
    assert loading.cli_value(raw, "--fix") == value
    assert type(loading.cli_value(raw, "--fix")) is type(value)


def test_tune_fix_takes_an_exponent_as_the_number() -> None:
    from zoo.cli.commands import _fixed
    from zoo.search import spaces

    fixed = dict(_fixed(["ent_coef=1e-8", "net_arch=small"]))
    assert fixed == {"ent_coef": 1e-8, "net_arch": "small"}
    spaces.check_fixed(fixed, spaces.ppo, False, "ppo")  # inside the space: no error


def test_unknown_override_key_suggests_nearest() -> None:
    with pytest.raises(ZooError, match=r"--set 'n_step=64': unknown key 'n_step' \(did you mean: n_steps"):
        loading.load("cartpole", "ppo", ["n_step=64"])


@pytest.mark.parametrize(("ratio", "n_envs", "sb3"), [(0.05, 4, (5, 1)), (0.05, 1, (20, 1)), (0.05, 3, (20, 3)),
                                                      (0.5, 8, (1, 4)), (2.5, 1, (2, 5))])
def test_updates_per_step_means_the_same_for_any_n_envs(ratio: float, n_envs: int, sb3: tuple) -> None:
    """SB3 counts train_freq per vectorised step: the ratio fixes updates per env step over all envs."""
    from zoo.learners.sb3.model import resolve_kwargs

    hp = loading.load("fetch-push", "tqc", [f"updates_per_step={ratio}", f"n_envs={n_envs}"])
    kwargs = resolve_kwargs(hp, env=None)
    assert (kwargs["train_freq"], kwargs["gradient_steps"]) == sb3
    assert kwargs["gradient_steps"] / (kwargs["train_freq"] * n_envs) == pytest.approx(ratio)
    assert "updates_per_step" not in kwargs  # a suite key: SB3 never sees it


def test_an_arbitrary_ratio_gets_the_shortest_cadence_within_one_percent() -> None:
    """A searched float is updates spread as evenly as SB3 allows, not the exact fraction with a
    train_freq in the hundreds (hand-reach's trial 5 ran 415 updates every 373 vectorised steps)."""
    from zoo.config.cadence import cadence

    assert cadence(0.2781501317417715, 4) == (9, 10)  # 0.2778 per env step, 0.13 % from the draw
    assert cadence(0.334, 1) == (3, 1) and cadence(0.9, 2) == (5, 9)
    for ratio, n_envs in [(0.05, 4), (0.25, 4), (0.1, 2), (1 / 64, 1), (0.0123, 3)]:
        train_freq, gradient_steps = cadence(ratio, n_envs)
        assert gradient_steps / (train_freq * n_envs) == pytest.approx(ratio, rel=0.01)
        assert all(abs(round(ratio * n_envs * f) / f - ratio * n_envs) > 0.01 * ratio * n_envs
                   for f in range(1, train_freq))  # no shorter train_freq comes as close


def test_a_cadence_set_one_way_replaces_the_other(tmp_path: Path) -> None:
    """--set updates_per_step over a block with train_freq replaces it (and back); in one block,
    both at once is refused."""
    hp = loading.load("fetch-push", "tqc", ["train_freq=4", "gradient_steps=2", "updates_per_step=0.1"])
    assert hp.updates_per_step == 0.1 and hp.train_freq is None and hp.gradient_steps is None
    assert loading.load("fetch-push", "tqc", ["updates_per_step=0.1", "train_freq=8"]).updates_per_step is None
    d = _write(tmp_path, "fetch-push:\n  n_timesteps: 1000\n  policy: MultiInputPolicy\n  updates_per_step: 0.1\n"
                         "  gradient_steps: 2\n", algo="tqc")
    with pytest.raises(ZooError, match="tqc.yml: fetch-push: set updates_per_step or gradient_steps, not both"):
        loading.load("fetch-push", "tqc", directory=d)


@pytest.mark.parametrize(("task", "algo", "sets", "message"), [
    ("fetch-push", "tqc", ["updates_per_step=0.00001"], "is below 1/2000 per env step with n_envs 2"),
    ("cartpole", "ppo", ["updates_per_step=0.1"], "updates_per_step is for off-policy algorithms"),
    ("fetch-push", "tqc", ["updates_per_step=0"], "updates_per_step: Input should be greater than 0"),
])
def test_bad_update_cadence_is_one_line(task: str, algo: str, sets: list[str], message: str) -> None:
    with pytest.raises(ZooError, match=re.escape(message)):
        loading.load(task, algo, sets)


def test_a_her_recipe_resolves_for_a_bigger_machine_and_a_gpu() -> None:
    """The knobs README gives for more cores and a GPU: more envs in subprocesses keep the shipped
    update-to-data ratio (updates_per_step), on either backend, with the updates on CUDA."""
    from zoo.learners.sb3.model import resolve_kwargs

    shipped = loading.load("hand-reach", "sac")
    for backend in ("sbx", "sb3"):
        big = loading.load("hand-reach", "sac", ["n_envs=16", "vec_env=subproc", f"backend={backend}",
                                                "device=cuda", "batch_size=2048"])
        kwargs = resolve_kwargs(big, env=None)
        assert kwargs["gradient_steps"] / (kwargs["train_freq"] * 16) == pytest.approx(shipped.updates_per_step)
        assert (big.vec_env, big.device, kwargs["batch_size"]) == ("subproc", "cuda", 2048)


def test_stop_when_counts_evaluations_in_a_row_as_the_csv_holds_them() -> None:
    from zoo.config.sections import StopWhen

    stop = StopWhen(success_rate=0.9, evaluations=2)
    rows = [{"success_rate": "0.95"}, {"success_rate": "0.85"}, {"success_rate": "0.9"}]  # read back
    assert not stop.reached(rows) and stop.reached([*rows, {"success_rate": 1.0}])
    assert not stop.reached([{"success_rate": ""}, {"success_rate": ""}])  # a task without the signal
    assert not StopWhen(mean_return=0, evaluations=3).reached([{"mean_return": 1}] * 2)  # too few yet


@pytest.mark.parametrize("task", ["hand-egg", "hand-pen", "hand-block"])
def test_the_sparse_in_hand_recipes_differ_from_the_shipped_in_the_dense_term_alone(task: str, monkeypatch) -> None:
    """hyperparams/sparse/: each task's sparse recipe is its shipped one with ``distance_reward: 0``."""
    shipped = loading.load(task, "tqc").model_dump()
    monkeypatch.setenv(loading.CONFIG_DIR_ENV, str(loading.HYPERPARAMS_DIR / "sparse"))
    sparse = loading.load(task, "tqc").model_dump()
    assert shipped.pop("env_kwargs") == {"distance_reward": 1.0} and sparse.pop("env_kwargs") == {"distance_reward": 0.0}
    assert sparse == shipped
