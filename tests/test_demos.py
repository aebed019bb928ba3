"""Demonstrations: DAPG's files read as data only (a hostile pickle runs nothing), ``zoo demos``
round-trips a dataset that ``minari.load_dataset`` reads with ``zoo eval``'s episodes, bad datasets
are refused before training, and the replay buffer mixes its batches in the share asked."""

from __future__ import annotations

import os
import pickle
from pathlib import Path

import numpy as np
import pytest

from tests.conftest import assert_one_line_error, in_process
from zoo.demos import dapg

DOOR_POLICY = Path(__file__).parent.parent / "data" / "dapg" / "door-v0.pickle"
# the learners of the tests that only compare one SAC run with another: 64x64 networks on batches of
# 64 show the same effects as SAC's 256x256 on 256 at a third of the CPU time
SMALL = ("batch_size=64", "policy_kwargs.net_arch=[64,64]")


@pytest.fixture
def minari_root(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    root = tmp_path / "datasets"
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(root))
    return root


class _Runs:
    """A payload that, unpickled by a plain ``pickle.load``, calls ``os.system``."""

    def __init__(self, command: str) -> None:
        self.command = command

    def __reduce__(self):
        return os.system, (self.command,)


class _Evaluates:
    def __reduce__(self):
        return eval, ("__import__('os').system('touch /tmp/should-not-exist')",)


def test_dapgs_policy_is_read_as_arrays_and_a_hostile_pickle_runs_nothing(tmp_path: Path, capfd, minari_root: Path) -> None:
    policy = dapg.policy(dapg.read(DOOR_POLICY), DOOR_POLICY)
    assert (policy.obs_dim, policy.act_dim, policy.activation) == (39, 28, "tanh")
    assert [w.shape for w, _ in policy.layers] == [(32, 39), (32, 32), (28, 32)]
    action = policy.mean(np.zeros((1, 39), dtype=np.float32))
    assert action.shape == (1, 28) and np.isfinite(action).all()

    marker = tmp_path / "ran"
    hostile = {
        "os.system": _Runs(f"touch {marker}"),
        "eval": _Evaluates(),
        "a policy that hides a call": {"model": _Runs(f"touch {marker}"), "log_std": np.zeros(3)},
    }
    for what, payload in hostile.items():
        path = tmp_path / f"{what.replace(' ', '-')}.pickle"
        path.write_bytes(pickle.dumps(payload, protocol=3))
        with pytest.raises(dapg.Refused, match="refused"):
            dapg.read(path)
        result = in_process(["demos", "--import-dapg", str(path), "--task", "adroit-door", "--out", "x"], tmp_path, capfd)
        assert_one_line_error(result, "refused")
        assert not marker.exists(), f"{what} ran"
    assert not minari_root.exists() or not any(minari_root.iterdir())

    # a getattr the allow-list does not name (anything but torch's tanh and relu) is refused too
    sneaky = pickle.dumps(getattr, protocol=3)[:-1] + b"(cbuiltins\nopen\nS'x'\ntR."
    (tmp_path / "getattr.pickle").write_bytes(sneaky)
    with pytest.raises(dapg.Refused):
        dapg.read(tmp_path / "getattr.pickle")
    # a pickle of plain data that is not DAPG's is refused by shape, in one line
    (tmp_path / "list.pickle").write_bytes(pickle.dumps([{"actions": np.zeros(3)}], protocol=3))
    result = in_process(["demos", "--import-dapg", str(tmp_path / "list.pickle"), "--task", "adroit-door",
                         "--out", "x"], tmp_path, capfd)
    assert_one_line_error(result, "not DAPG's demonstrations")


def test_demos_round_trip_a_dataset_minari_reads_with_zoo_evals_episodes(tmp_path: Path, capfd, minari_root: Path) -> None:
    import minari

    made = in_process(["demos", "--pretrained", "inverted-pendulum/ppo", "--episodes", "3",
                       "--out", "pendulum/ppo"], tmp_path, capfd)
    assert made.returncode == 0, made.stderr
    assert "pendulum/ppo-v0" in made.stdout
    evaluated = in_process(["eval", "--pretrained", "inverted-pendulum/ppo", "--episodes", "3"], tmp_path, capfd)
    assert evaluated.returncode == 0, evaluated.stderr

    dataset = minari.load_dataset("pendulum/ppo-v0")
    assert dataset.total_episodes == 3
    assert dataset.spec.env_spec.id == "InvertedPendulum-v5"
    episodes = list(dataset.iterate_episodes())
    returns = [float(np.sum(e.rewards)) for e in episodes]
    mean = float(evaluated.stdout.split("return ")[1].split(" ")[0])
    assert np.mean(returns) == pytest.approx(mean, abs=0.01)  # the same fresh episodes as zoo eval
    for episode in episodes:
        assert len(episode.observations) == len(episode.actions) + 1
        assert episode.observations.shape[1:] == (4,)
        assert np.abs(episode.actions).max() <= 3.0  # applied actions, inside the task's bounds

    listed = in_process(["demos", "--list"], tmp_path, capfd)
    assert "pendulum/ppo-v0: InvertedPendulum-v5, 3 episodes" in listed.stdout
    again = in_process(["demos", "--pretrained", "inverted-pendulum/ppo", "--out", "pendulum/ppo-v0"], tmp_path, capfd)
    assert_one_line_error(again, "that dataset exists")
    once = in_process(["demos", "--pretrained", "inverted-pendulum/ppo", "--out", "pendulum/ppo", "--if-missing"],
                      tmp_path, capfd)
    assert once.returncode == 0 and "pendulum/ppo-v0 exists: nothing written" in once.stdout
    assert minari.load_dataset("pendulum/ppo-v0").total_episodes == 3  # the first one untouched

    expert = in_process(["demos", "--import-dapg", str(DOOR_POLICY), "--task", "adroit-door", "--episodes", "2",
                         "--out", "door/expert"], tmp_path, capfd)
    assert expert.returncode == 0, expert.stderr
    assert "success 1.00" in expert.stdout  # DAPG's door policy opens the door in the suite's env
    wrong = in_process(["demos", "--import-dapg", str(DOOR_POLICY), "--task", "adroit-pen", "--out", "pen/x"],
                       tmp_path, capfd)
    assert_one_line_error(wrong, "the DAPG policy's are (39,) and (28,)")


def test_bad_datasets_are_refused_before_training(tmp_path: Path, capfd, minari_root: Path) -> None:
    assert in_process(["demos", "--pretrained", "inverted-pendulum/ppo", "--episodes", "1", "--out", "ip"],
                      tmp_path, capfd).returncode == 0
    runs = tmp_path / "train-runs"
    cases = {
        "recorded in InvertedPendulum-v5, not in this task's": ["hopper", "--set", "demos.dataset=ip"],
        "dataset ip-v1: not in": ["inverted-pendulum", "--algo", "sac", "--set", "demos.dataset=ip-v1"],
        "demos: is for off-policy algorithms": ["inverted-pendulum", "--algo", "ppo", "--set", "demos.dataset=ip"],
        "share": ["inverted-pendulum", "--algo", "sac", "--set", "demos.dataset=ip", "--set", "demos.share=1.5"],
        "q_filter filters the cloning steps": ["inverted-pendulum", "--algo", "sac", "--set", "demos.dataset=ip",
                                               "--set", "demos.q_filter=true"],
    }
    for expected, args in cases.items():
        result = in_process(["train", *args, "--steps", "200", "--runs-dir", str(runs)], tmp_path, capfd)
        assert_one_line_error(result, expected)
    assert not runs.exists() or not any(runs.rglob("config.yml")), "a refused run left a run folder"


def test_the_replay_buffer_mixes_the_share_asked_and_a_run_trains_with_it(tmp_path: Path, capfd,
                                                                            minari_root: Path) -> None:
    from gymnasium import spaces

    from zoo.demos.datasets import Transitions
    from zoo.learners.sb3.demos import DemoReplayBuffer

    obs_space = spaces.Box(-10, 10, (3,), np.float32)
    act_space = spaces.Box(-2, 2, (1,), np.float32)
    buffer = DemoReplayBuffer(100, obs_space, act_space, "cpu")
    for _ in range(50):
        buffer.add(np.zeros((1, 3)), np.zeros((1, 3)), np.zeros((1, 1)), np.zeros(1), np.zeros(1), [{}])
    n = 40
    buffer.add_demonstrations(Transitions(np.ones((n, 3), np.float32), np.ones((n, 3), np.float32),
                                          np.full((n, 1), 2.0, np.float32), np.ones(n, np.float32),
                                          np.zeros(n, np.float32), 1), share=0.25)
    batch = buffer.sample(64)
    from_demos = batch.observations[:, 0] == 1.0
    assert int(from_demos.sum()) == 16
    assert not bool(from_demos[:16].all())  # shuffled: an SBX learner's gradient steps each get the share
    assert (batch.actions[from_demos] == 1.0).all()  # 2.0 of a [-2, 2] action in the policy's scale
    assert (batch.rewards[from_demos] == 1.0).all() and (batch.rewards[~from_demos] == 0.0).all()

    # behaviour cloning alone (no learner update before learning_starts, 10k) learns to open the door
    # from 10 episodes of DAPG's policy, with SB3's torch actor and with SBX's JAX one
    # (batches of 64 clone as well as 256 here at two thirds of the CPU time; one evaluation, the final)
    assert in_process(["demos", "--import-dapg", str(DOOR_POLICY), "--task", "adroit-door", "--episodes", "10",
                       "--out", "door10"], tmp_path, capfd).returncode == 0
    for backend in ("sb3", "sbx"):
        trained = in_process(["train", "adroit-door", "--steps", "200", "--backend", backend, "--set", "demos.dataset=door10",
                              "--set", "demos.bc_steps=2000", "--set", "batch_size=64",
                              "--set", "eval_freq=1000", "--set", "eval_episodes=5",
                              "--runs-dir", str(tmp_path / "runs")], tmp_path, capfd)
        assert trained.returncode == 0, trained.stderr
        success = float(trained.stdout.split("final: ")[1].split("success ")[1].split(" ")[0])
        assert success >= 0.8, f"{backend}: behaviour cloning reached success {success} (DAPG's policy: 1.00)"
        run = Path(trained.stdout.strip().splitlines()[-1])
        assert "dataset: door10" in (run / "config.yml").read_text()


def test_a_search_over_a_config_with_demos_also_samples_its_share() -> None:
    import optuna

    from zoo.config import loading
    from zoo.config.schema import Hyperparams
    from zoo.search import spaces

    assert "demos_share" not in spaces.distributions(spaces.sac)
    assert "demos_share" in spaces.distributions(spaces.tqc, demos=True)
    trial = optuna.create_study(sampler=optuna.samplers.RandomSampler(seed=1)).ask()
    sampled = spaces.sac(trial, 1, False, demos=True)
    block = {"n_timesteps": 1000, "policy": "MlpPolicy", "demos": {"dataset": "adroit-door/dapg-human-v0"}}
    hp = Hyperparams(**loading.merge(block, sampled))
    assert hp.demos is not None and hp.demos.dataset == "adroit-door/dapg-human-v0"
    assert 0.1 <= hp.demos.share <= 0.9 and hp.demos.share == sampled["demos"]["share"]
    spaces.check_fixed({"demos_share": 0.5}, spaces.sac, False, "sac", demos=True)


def test_the_demonstration_configs_validate_and_name_datasets_make_demos_writes() -> None:
    from zoo.config import loading

    makefile = (Path(__file__).parent.parent / "Makefile").read_text()
    folders = sorted((Path(__file__).parent.parent / "hyperparams" / "demos").iterdir())
    assert [f.name for f in folders] == ["expert", "human"]
    for folder in folders:
        blocks = loading.read_yaml(folder / "sac.yml")
        for task in blocks:
            hp = loading.load(task, "sac", directory=folder)
            assert hp.demos is not None and hp.demos.dataset.endswith(f"dapg-{folder.name}-v0"), (folder, task)
            assert hp.demos.dataset.startswith(f"{task}/")
    assert "--out adroit-$$t/dapg-expert" in makefile and "--out adroit-door/dapg-human" in makefile


def test_the_critic_warmup_holds_the_cloned_actor_while_the_critics_learn(tmp_path: Path, capfd,
                                                                          minari_root: Path) -> None:
    """With ``critic_warmup_steps`` past the run's end, the actor after 300 updates is the cloned one
    to the bit (the same seed clones the same weights) while the critics have moved."""
    import torch

    from zoo import api

    assert in_process(["demos", "--pretrained", "inverted-pendulum/ppo", "--episodes", "1", "--out", "ip"],
                      tmp_path, capfd).returncode == 0
    common = ["demos.dataset=ip", "demos.bc_steps=300", "eval_freq=400", "eval_episodes=1", "backend=sb3", *SMALL]

    def networks(*extra: str) -> tuple[dict[str, torch.Tensor], dict[str, torch.Tensor]]:
        result = api.train("inverted-pendulum", "sac", steps=400, runs_dir=tmp_path / "runs", overrides=[*common, *extra])
        model = api.load(result.run).model
        return model.actor.state_dict(), model.critic.state_dict()

    cloned, untrained = networks("learning_starts=1000")  # no update of the learner: the cloned actor itself
    held, critic = networks("learning_starts=100", "demos.critic_warmup_steps=1000")
    assert all(torch.equal(cloned[k], held[k]) for k in cloned), "the warm-up let the actor move"
    assert not all(torch.equal(untrained[k], critic[k]) for k in critic), "the critics did not learn"


def test_the_bc_term_keeps_the_actor_on_the_demonstrations_while_it_learns(tmp_path: Path, capfd,
                                                                          minari_root: Path) -> None:
    """``bc_steps_per_update``: after the same 300 updates from the same cloned start, the actor that
    took a cloning step after each of them gives the dataset's actions a higher likelihood than the
    one that did not (the RL updates alone pull it off the demonstrations)."""
    import torch

    from zoo import api
    from zoo.demos import datasets

    assert in_process(["demos", "--pretrained", "inverted-pendulum/ppo", "--episodes", "1", "--out", "ip"],
                      tmp_path, capfd).returncode == 0
    common = ["demos.dataset=ip", "demos.bc_steps=300", "eval_freq=400", "eval_episodes=1", "backend=sb3",
              "learning_starts=100", *SMALL]

    def likelihood(*extra: str) -> float:
        result = api.train("inverted-pendulum", "sac", steps=400, runs_dir=tmp_path / "runs", overrides=[*common, *extra])
        model = api.load(result.run).model
        data = datasets.transitions("ip", "InvertedPendulum-v5", model.observation_space, model.action_space)
        low, high = model.action_space.low, model.action_space.high
        actions = np.clip(2 * (data.actions - low) / (high - low) - 1, -0.999, 0.999)
        with torch.no_grad():
            mean, log_std, kwargs = model.actor.get_action_dist_params(torch.as_tensor(data.observations))
            dist = model.actor.action_dist.proba_distribution(mean, log_std, **kwargs)
            return float(dist.log_prob(torch.as_tensor(actions, dtype=torch.float32)).mean())

    alone, regularised = likelihood(), likelihood("demos.bc_steps_per_update=1")
    assert regularised > alone + 1.0, (alone, regularised)  # measured: -0.75 and 3.33 (-0.80 and 2.93 at SAC's 256x256, batch 256)


@pytest.mark.parametrize("backend", ["sb3", "sbx"])
def test_the_q_filter_clones_only_the_demonstrations_the_critics_value_above_the_actor(backend: str) -> None:
    """``demos.q_filter``: with critics that value actions by their closeness to the demonstrated
    0.5, every demonstration is cloned and the actor moves toward it; with critics that value them
    the other way round, none is, and the actor stays as it was to the bit."""
    import gymnasium as gym

    from zoo.learners.sb3.demos import DemoReplayBuffer, behaviour_clone

    env = gym.make("InvertedPendulum-v5")
    if backend == "sbx":
        import jax
        import jax.numpy as jnp
        from sbx import SAC
    else:
        from stable_baselines3 import SAC
    model = SAC("MlpPolicy", env, seed=0, policy_kwargs={"net_arch": [16, 16]})
    buffer = DemoReplayBuffer(100, model.observation_space, model.action_space, "cpu")
    rng = np.random.default_rng(0)
    buffer.demos = {"obs": rng.normal(size=(64, 4)).astype(np.float32), "act": np.full((64, 1), 0.5, np.float32)}
    model.replay_buffer = buffer

    def critics(sign: float) -> None:  # Q(s, a) = sign * -|a - 0.5|, two critics
        if backend == "sbx":
            def apply(params, obs, act, rngs=None):
                return jnp.stack([sign * -jnp.abs(act - 0.5).sum(-1, keepdims=True)] * 2)

            model.policy.qf_state = model.policy.qf_state.replace(apply_fn=apply)
        else:
            model.critic = lambda obs, act: (sign * -(act - 0.5).abs().sum(1, keepdim=True),) * 2

    def actor() -> list[np.ndarray]:
        if backend == "sbx":
            return [np.asarray(leaf) for leaf in jax.tree_util.tree_leaves(model.policy.actor_state.params)]
        return [t.detach().numpy().copy() for t in model.actor.parameters()]

    def mean_action() -> float:
        return float(np.mean(model.predict(buffer.demos["obs"], deterministic=True)[0]))

    critics(-1.0)  # the demonstrations valued below the actor's own actions: nothing to clone
    before = actor()
    _, kept = behaviour_clone(model, 20, 32, q_filter=True)
    assert kept == 0.0 and all(np.array_equal(a, b) for a, b in zip(before, actor(), strict=True))
    critics(1.0)
    start = mean_action()
    _, kept = behaviour_clone(model, 50, 32, q_filter=True)
    assert kept == 1.0
    assert abs(mean_action() - 0.5) < abs(start - 0.5) - 0.1, (start, mean_action())
    if backend == "sb3":  # TQC's critics give quantiles, not one value to compare
        from sb3_contrib import TQC

        from zoo.core.errors import ZooError
        from zoo.learners.sb3.demos import regularise

        with pytest.raises(ZooError, match="the Q-filter compares SAC's critic values"):
            regularise(TQC("MlpPolicy", env, policy_kwargs={"net_arch": [16]}), 1, 32, q_filter=True)


def test_awac_weights_favour_the_better_actions_and_average_one() -> None:
    import jax.numpy as jnp

    from zoo.learners.sb3.awac import effective_share, weights

    w = np.asarray(weights(jnp.array([-1.0, 0.0, 1.0, 2.0]), 1.0))
    assert w.mean() == pytest.approx(1.0) and list(np.argsort(w)) == [0, 1, 2, 3]
    sharp, soft = np.asarray(weights(jnp.array([0.0, 1.0]), 0.1)), np.asarray(weights(jnp.array([0.0, 1.0]), 10.0))
    assert sharp[1] > 1.99 and abs(soft[1] - 1.0) < 0.1  # a small lambda clones the better action alone
    # the effective share of the batch: about one transition of the two when sharp, both when soft
    assert float(effective_share(sharp)) == pytest.approx(0.5, abs=0.01)
    assert float(effective_share(soft)) == pytest.approx(1.0, abs=0.01)
    # standardised, the weights are those of the advantages in standard deviations: the same at any scale
    spread = jnp.array(np.random.default_rng(0).normal(size=4096), dtype=jnp.float32)
    for scale in (0.01, 1000.0):
        assert np.allclose(weights(scale * spread, 1.0, standardise=True), weights(spread / spread.std(), 1.0),
                           rtol=1e-3, atol=1e-3)
    assert float(effective_share(weights(spread, 1.0))) == pytest.approx(np.exp(-1.0), abs=0.05)  # e^-sigma^2
    # one outlier 40 deviations out takes a batch's weight unless each exp(A / lambda) is capped
    outlier = spread.at[0].set(40.0)
    assert float(effective_share(weights(outlier, 1.0, standardise=True))) < 0.01
    capped = np.asarray(weights(outlier, 1.0, standardise=True, max_weight=20.0))
    assert float(effective_share(capped)) > 0.3 and capped[0] == pytest.approx(capped.max())


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_the_awac_actor_moves_toward_the_actions_its_critics_value(sign: float) -> None:
    """``demos.actor_loss: awac``: the actor regresses onto the batch's own actions, weighted by their
    advantage. With every stored action in [-1, 0] and critics that value actions by their closeness
    to 0.5, the actor goes to the best stored ones, about 0, not on to 0.5 as SAC's gradient through
    its own actions would; valued the other way round, toward those near -1. The critics (their values
    here ignore their weights) and the rest of SAC's update run as SBX runs them."""
    import gymnasium as gym
    import jax.numpy as jnp
    from sbx import SAC

    from zoo.learners.sb3 import awac

    env = gym.make("InvertedPendulum-v5")
    model = SAC("MlpPolicy", env, seed=0, learning_starts=0, ent_coef=0.001, policy_kwargs={"net_arch": [16, 16]})
    model.learn(1)  # sets up the logger and the buffer's first transition
    rng = np.random.default_rng(0)
    for _ in range(512):
        model.replay_buffer.add(rng.normal(size=(1, 4)), rng.normal(size=(1, 4)), rng.uniform(-1, 0, (1, 1)),
                                np.zeros(1), np.zeros(1), [{}])

    def apply(params, obs, act, rngs=None):  # Q(s, a) = sign * -|a - 0.5|, two critics
        return jnp.stack([sign * -jnp.abs(act - 0.5).sum(-1, keepdims=True)] * 2)

    model.policy.qf_state = model.policy.qf_state.replace(apply_fn=apply)
    probe, high = rng.normal(size=(64, 4)).astype(np.float32), float(env.action_space.high[0])

    def mean_action() -> float:  # in the policy's [-1, 1] scale, the critics' and the buffer's
        return float(np.mean(model.predict(probe, deterministic=True)[0])) / high

    start = mean_action()
    awac.use(model, 0.1)
    model.train(gradient_steps=200, batch_size=64)
    moved = mean_action()
    assert 1 / 64 <= model.logger.name_to_value["train/awac_effective_share"] <= 1.0
    if sign > 0:
        assert -0.25 < moved < 0.1, (start, moved)  # plain SAC here: 0.48
    else:
        assert moved < start - 0.3, (start, moved)


def test_awac_is_refused_off_sbx_sac_and_its_run_saves_and_loads_as_sac(tmp_path: Path, capfd,
                                                                       minari_root: Path) -> None:
    from stable_baselines3 import SAC

    from zoo import api
    from zoo.core.errors import ZooError
    from zoo.learners.sb3 import awac

    with pytest.raises(ZooError, match="awac is written for SBX's SAC"):
        awac.use(SAC("MlpPolicy", "InvertedPendulum-v5"), 1.0)
    assert in_process(["demos", "--pretrained", "inverted-pendulum/ppo", "--episodes", "1", "--out", "ip"],
                      tmp_path, capfd).returncode == 0
    bad = in_process(["train", "inverted-pendulum", "--algo", "sac", "--set", "demos.dataset=ip",
                      "--set", "demos.awac_lambda=2", "--steps", "200"], tmp_path, capfd)
    assert_one_line_error(bad, "awac_lambda shapes the weights of actor_loss: awac")
    bad = in_process(["train", "inverted-pendulum", "--algo", "sac", "--set", "demos.dataset=ip",
                      "--set", "demos.awac_advantage=standardised", "--steps", "200"], tmp_path, capfd)
    assert_one_line_error(bad, "awac_advantage shapes the weights of actor_loss: awac")
    result = api.train("inverted-pendulum", "sac", steps=300, runs_dir=tmp_path / "runs",
                       overrides=["backend=sbx", "demos.dataset=ip", "demos.actor_loss=awac", "learning_starts=100",
                                  "eval_freq=300", "eval_episodes=1"])
    loaded = api.load(result.run).model
    assert type(loaded).__name__ == "SAC" and "_train" not in vars(loaded) and loaded._n_updates > 0
