"""The course notes' claims, checked against exact answers on the grid worlds."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tasks.grids import WORLDS, TabularEnv, mdp_of
from tasks.shaping import Shaping, shaped_rewards
from tests.conftest import ZooCli
from zoo.config import loading
from zoo.config.algos import get_algo
from zoo.learners.tabular import methods
from zoo.learners.tabular.methods import (
    Exploration,
    Learner,
    discounted_return,
    greedy,
    policy_iteration,
    q_values,
    rollout_return,
    value_iteration,
)
from zoo.runs import layout
from zoo.train import evaluate_run, train


@pytest.mark.parametrize("world", sorted(WORLDS))
def test_value_and_policy_iteration_agree(world: str) -> None:
    mdp = mdp_of(world)
    v_vi, pi_vi = value_iteration(mdp)
    v_pi, pi_pi = policy_iteration(mdp)
    assert np.allclose(v_vi, v_pi, atol=1e-6)
    assert np.array_equal(pi_vi, pi_pi)


def test_the_notes_returns_and_discounting() -> None:
    mdp = mdp_of("chain")
    v, pi = value_iteration(mdp)
    env = TabularEnv(mdp)
    s, _ = env.reset(seed=0)
    rewards, states = [], [s]
    done = False
    while not done:
        s, r, terminated, truncated, _ = env.step(int(pi[s]))
        rewards.append(r)
        states.append(s)
        done = terminated or truncated
    assert rewards == [0.0, 2.0, 0.0, 5.0]
    assert discounted_return(rewards, 1.0) == 7.0 == pytest.approx(v[mdp.start])
    assert discounted_return(rewards[3:], 1.0) == 5.0  # from t = 3
    assert discounted_return([0.0] * 29 + [10_000.0], 0.9) == pytest.approx(10_000 * 0.9**29)
    assert discounted_return([0.0] * 30 + [10_000.0], 0.9) == pytest.approx(423.9, abs=0.05)
    # the notes: "about +7,397" (10000 * 0.99**30 = 7397.004; the 7397.2 is a rounding slip)
    assert discounted_return([0.0] * 30 + [10_000.0], 0.99) == pytest.approx(7397.0, abs=0.01)


def _optimal_return(world: str) -> float:
    mdp = mdp_of(world)
    return rollout_return(TabularEnv(mdp), value_iteration(mdp)[1])[0]


@pytest.mark.parametrize("algo", ["q-learning", "sarsa", "sarsa-lambda"])
@pytest.mark.parametrize("world", ["mine-field", "maze"])
def test_learners_reach_the_optimal_true_return(algo: str, world: str) -> None:
    mdp = mdp_of(world)
    hp = loading.load(world, algo)  # the shipped config
    e = hp.exploration
    learner = Learner(steps=hp.n_timesteps, alpha=hp.alpha, gamma=mdp.gamma, n=hp.n, lam=hp.lam,
                      explore=Exploration(e.kind, e.epsilon, e.epsilon_final, e.decay_fraction))
    Q = getattr(methods, get_algo(algo).cls)(TabularEnv(mdp), learner, seed=0)
    assert rollout_return(TabularEnv(mdp), greedy(Q))[0] == _optimal_return(world)


def test_a_solvers_run_finishes_where_stay_ties_go(tmp_path: Path, zoo_cli: ZooCli) -> None:
    """On the chain (gamma 1, free moves) "stay" is worth as much as "go"; the saved table must
    still be evaluated as the policy that arrives: 7, not 0."""
    result = zoo_cli("train", "chain", "--algo", "value-iteration", "--runs-dir", str(tmp_path), "--quiet")
    assert result.returncode == 0, result.stderr
    evaluated = zoo_cli("eval", result.stdout.strip().splitlines()[-1], "--episodes", "3")
    assert evaluated.returncode == 0, evaluated.stderr
    assert evaluated.stdout.startswith(f"return {_optimal_return('chain'):.2f} ± 0.00")
    assert _optimal_return("chain") == 7.0


def test_a_learner_stops_once_solved_and_keeps_the_optimal_table(tmp_path: Path) -> None:
    best = _optimal_return("maze")
    result = train("maze", "q-learning", runs_dir=tmp_path, quiet=True,
                   overrides=[f"stop_when.mean_return={best}"])
    assert result.solved == f"mean_return >= {best:g} in 3 evaluations in a row"
    assert result.steps < loading.load("maze", get_algo("q-learning")).n_timesteps
    assert [r.mean for _, r in result.evaluations[-3:]] == [best] * 3
    assert layout.read_status(result.run)["solved"] == result.solved
    assert evaluate_run(result.run, episodes=5, seed=777).mean == best  # the saved table, fresh episodes


def test_a_learner_stops_at_a_step_limit_with_its_exploration_over_the_whole_budget(tmp_path: Path) -> None:
    """``stop_when.steps`` on a table learner: it stops at the first episode end at or past the limit,
    evaluates there, and says so; its exploration schedule is still that of the config's 2,000 steps."""
    result = train("chain", "q-learning", runs_dir=tmp_path, quiet=True, overrides=["stop_when.steps=700"])
    assert result.timed_out == "step limit: 700 env steps (stop_when.steps)" and result.solved is None
    assert 700 <= result.steps < 2000
    assert result.evaluations[-1][0] == result.steps  # the evaluation at the limit
    assert layout.read_status(result.run)["timed_out"] == result.timed_out
    assert loading.read_yaml(result.run / layout.CONFIG)["hyperparams"]["n_timesteps"] == 2000

def test_q_learning_through_the_cli_and_show(tmp_path: Path, zoo_cli: ZooCli) -> None:
    result = zoo_cli("train", "mine-field", "--algo", "q-learning", "--runs-dir", str(tmp_path), "--quiet")
    assert result.returncode == 0, result.stderr
    run = Path(result.stdout.strip().splitlines()[-1])
    assert (run / "q_table.npy").is_file() and (run / "evaluations.csv").is_file()
    evaluated = zoo_cli("eval", str(run), "--episodes", "5")
    assert evaluated.returncode == 0, evaluated.stderr
    assert evaluated.stdout.startswith(f"return {_optimal_return('mine-field'):.2f} ± 0.00")
    shown = zoo_cli("show", str(run))
    assert shown.returncode == 0, shown.stderr
    assert Path(shown.stdout.strip()).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# the shipped DQN and PPO configs stop once solved (seed 0: DQN at 20k of its 50k steps, PPO at
# 120k of its 200k)
@pytest.mark.parametrize("algo", ["dqn", "ppo"])
def test_sb3_reaches_the_optimal_true_return_on_mine_field(algo: str, tmp_path: Path, zoo_cli: ZooCli) -> None:
    """The shipped DQN and PPO configs, trained through the CLI, evaluated greedily afresh."""
    result = zoo_cli("train", "mine-field", "--algo", algo, "--runs-dir", str(tmp_path), "--quiet")
    assert result.returncode == 0, result.stderr
    run = Path(result.stdout.strip().splitlines()[-1])
    evaluated = zoo_cli("eval", str(run), "--episodes", "3", "--seed", "7")
    assert evaluated.returncode == 0, evaluated.stderr
    assert evaluated.stdout.startswith(f"return {_optimal_return('mine-field'):.2f} ± 0.00")


@pytest.mark.parametrize("world", sorted(WORLDS))
def test_potential_based_shaping_keeps_the_optimal_policy(world: str) -> None:
    mdp = mdp_of(world)
    shaping = Shaping(potential="grid-distance")
    R = shaped_rewards(mdp, shaping, mdp.gamma)
    v, pi = value_iteration(mdp)
    v_shaped, pi_shaped = value_iteration(mdp, R=R)
    q, q_shaped = q_values(mdp, v), q_values(mdp, v_shaped, R)
    gr, gc = mdp.goal
    phi = np.array([-(abs(r - gr) + abs(c - gc)) for r, c in mdp.cells], dtype=float)
    live = ~mdp.terminal
    assert np.allclose(q_shaped[live], (q - phi[:, None])[live], atol=1e-6)  # Ng et al.: Q' = Q - phi
    assert np.array_equal(pi_shaped[live], pi[live])


def test_a_coin_bonus_turns_the_optimal_policy_into_the_loop() -> None:
    mdp = mdp_of("coin-loop")
    _, pi = value_iteration(mdp)
    _, pi_coin = value_iteration(mdp, R=shaped_rewards(mdp, Shaping(bonuses={"coin": 0.5}), mdp.gamma))
    corridor = mdp.cells.index((0, 1))
    assert mdp.actions[pi[corridor]] == "right"  # unshaped: on to the flag
    assert mdp.actions[pi_coin[corridor]] == "down"  # shaped: into the coin, and back, forever
    assert rollout_return(TabularEnv(mdp), pi)[0] == 1.0
    assert rollout_return(TabularEnv(mdp), pi_coin) == (0.0, mdp.max_steps)


@pytest.mark.parametrize(("algo", "steps"), [("q-learning", "8000"), ("dqn", "6000")])
def test_the_hacking_alarm_fires_on_the_coin_loop(algo: str, steps: str, tmp_path: Path, zoo_cli: ZooCli) -> None:
    """Tabular and SB3 runs alike: a coin bonus makes the shaped return rise while the true one doesn't."""
    result = zoo_cli("train", "coin-loop", "--algo", algo, "--steps", steps,
                     "--set", "shaping={bonuses: {coin: 0.5}}", "--runs-dir", str(tmp_path), "--quiet")
    assert result.returncode == 0, result.stderr
    run = Path(result.stdout.strip().splitlines()[-1])
    assert "warning: reward hacking?" in result.stderr
    header, *rows = (run / "alerts.csv").read_text().splitlines()
    assert header == "timesteps,shaped_return,true_return,message" and rows
    evaluations = (run / "evaluations.csv").read_text().splitlines()
    assert evaluations[0].endswith(",shaped_return") and all(r.split(",")[-1] for r in evaluations[2:])
    assert "final: return 0.00" in result.stdout  # the true return: the flag is never reached


def test_shaped_mujoco_env_keeps_the_true_reward_in_info() -> None:
    from stable_baselines3.common.monitor import Monitor

    import tasks
    from tasks._gym import TrueReward
    from tasks.shaping import Shaped

    task = tasks.get("half-cheetah")
    shaped = Shaped(task.make(monitor=lambda e: TrueReward(Monitor(e))),
                    Shaping(weights={"ctrl": 3.0}, time_penalty=0.1), gamma=0.99)
    plain = task.make()
    shaped.reset(seed=5)
    plain.reset(seed=5)
    rng = np.random.default_rng(0)
    for _ in range(50):
        action = rng.uniform(-1, 1, size=6).astype(np.float32)
        _, r_shaped, *_, info = shaped.step(action)
        _, r_plain, *_, plain_info = plain.step(action)
        assert info["reward_true"] == pytest.approx(r_plain)
        assert r_shaped == pytest.approx(r_plain + 2.0 * plain_info["reward_ctrl"] - 0.1)
        assert info["reward_shaping_time"] == -0.1
