"""The tabular learner: the grid worlds' solvers and sampling learners through the same CLI and run
folders as SB3. A run holds the learned table (``q_table.npy``, NumPy's own format, loaded without
pickle), ``evaluations.csv`` (true and shaped return) and ``status.yml``; ``zoo eval`` rolls the
greedy policy out on fresh episodes."""

from __future__ import annotations

import contextlib
import time
from collections.abc import Iterator

import numpy as np

import tasks
from tasks import Task, TrueReward
from tasks.shaping import Shaped, shaped_rewards
from zoo.config.algos import Algo, get_algo
from zoo.config.schema import TabularHyperparams
from zoo.core.atomic import atomic_path
from zoo.core.errors import ZooError
from zoo.core.results import EvalResult, TrainResult
from zoo.core.timing import Phases
from zoo.learners.alarm import HackingAlarm
from zoo.learners.base import OnEval
from zoo.learners.tabular import methods
from zoo.learners.tabular.methods import Exploration, Learner, greedy, optimal_policy, q_values, rollout_return
from zoo.runs import layout

Q_TABLE = "q_table.npy"
RECENT_EPISODES = 20  # training episodes averaged into the shaped return beside each evaluation


def make_env(task: Task, hp: TabularHyperparams, gamma: float):
    from stable_baselines3.common.monitor import Monitor

    env = task.make(monitor=lambda e: TrueReward(Monitor(e)))
    if hp.shaping is not None:
        env = Shaped(env, hp.shaping.to_shaping(), gamma)
    return env


def evaluate_table(task: Task, Q: np.ndarray, episodes: int, seed: int, algo: Algo) -> EvalResult:
    """Greedy rollouts on the unshaped env: true returns.

    A solver's table is exact, so its ties are real: the policy breaks them toward finishing
    (``optimal_policy``; on the chain, "stay" and "go" are worth the same at gamma 1). A learner's
    table is evaluated with the plain greedy argmax, without the model."""
    env = task.make()
    pi = optimal_policy(task.tables(), Q) if algo.solver else greedy(Q)
    returns, lengths = zip(*(rollout_return(env, pi, seed=seed + k) for k in range(episodes)))
    return EvalResult(tuple(returns), tuple(lengths), ())


class Job:
    """One tabular run: solving or learning takes seconds, so there are no checkpoints."""

    device, backend, start = "cpu", "numpy", 0

    def __init__(self, task: Task, algo: Algo, hp: TabularHyperparams) -> None:
        self.task, self.algo, self.hp = task, algo, hp

    def learn(self, spec: layout.RunSpec, quiet: bool, on_eval: OnEval | None, phases: Phases) -> TrainResult:
        task, algo, hp, run, seed = self.task, self.algo, self.hp, spec.path, spec.seed
        mdp = task.tables()
        gamma = hp.gamma if hp.gamma is not None else mdp.gamma
        rows: list[dict] = []
        alarm = HackingAlarm(run, hp.shaping.alarm_window) if hp.shaping else None
        start = time.monotonic()
        training_returns: list[float] = []
        evaluations: list[tuple[int, EvalResult]] = []
        solved = timed_out = None
        phases.loop_started()

        def record(step: int, Q: np.ndarray) -> None:
            with phases("evaluation"):
                result = evaluate_table(task, Q, hp.eval_episodes, seed + layout.FRESH_SEED, algo)
            evaluations.append((step, result))
            recent = training_returns[-RECENT_EPISODES:]
            shaped = float(np.mean(recent)) if recent else float("nan")
            rows.append({"timesteps": step, "mean_return": result.mean, "std_return": result.std,
                         "success_rate": "", "episodes": len(result.returns),
                         "wall_s": round(time.monotonic() - start, 3),
                         "shaped_return": round(shaped, 4) if hp.shaping else ""})
            if alarm is not None and np.isfinite(shaped):
                alarm.update(step, shaped, result.mean)
            if not quiet:
                print(f"eval @ {step:>9,d} steps: {result.line()}", flush=True)
            if on_eval is not None:
                on_eval(result, step)
            if hp.stop_when is not None and hp.stop_when.reached(rows):
                raise _Solved(Q)
            if hp.stop_when is not None and (hp.stop_when.out_of_time(time.monotonic() - start)
                                             or hp.stop_when.out_of_steps(step)):
                raise _Solved(Q, timed_out=True)  # checked at evaluations: a table's updates are cheap

        if algo.solver:
            R = shaped_rewards(mdp, hp.shaping.to_shaping(), gamma) if hp.shaping else None
            V, _ = getattr(methods, algo.cls)(mdp, R=R, gamma=gamma)
            Q = q_values(mdp, V, R, gamma)
            record(0, Q)
        else:
            env = _EpisodeReturns(make_env(task, hp, gamma), training_returns)
            next_eval = hp.eval_freq

            def hook(step: int, Q: np.ndarray) -> None:
                nonlocal next_eval
                if step >= next_eval or step >= hp.n_timesteps or (
                        hp.stop_when is not None and hp.stop_when.out_of_steps(step)):
                    next_eval += hp.eval_freq
                    record(step, Q)

            e = hp.exploration
            learner = Learner(steps=hp.n_timesteps, alpha=hp.alpha, gamma=gamma, n=hp.n, lam=hp.lam,
                              explore=Exploration(e.kind, e.epsilon, e.epsilon_final, e.decay_fraction,
                                                  e.temperature))
            try:
                Q = getattr(methods, algo.cls)(env, learner, seed=seed, hook=hook)
            except _Solved as stop:
                Q, when = stop.Q, hp.stop_when
                assert when is not None  # only stop_when raises _Solved
                if stop.timed_out:
                    timed_out = when.describe_limit(int(rows[-1]["timesteps"]))
                else:
                    solved = when.describe()
        phases.loop_ended()
        with phases("model_saves"), atomic_path(run / Q_TABLE) as tmp, tmp.open("wb") as fh:
            np.save(fh, Q, allow_pickle=False)
        layout.write_csv(run / layout.EVALUATIONS, rows)
        steps = int(rows[-1]["timesteps"])
        layout.write_status(run, "finished", steps, solved, phases, timed_out)
        final = evaluate_table(task, Q, hp.eval_episodes, seed + layout.FRESH_SEED, algo)
        return TrainResult(run=run, steps=steps, final=final, interrupted=False,
                           evaluations=tuple(evaluations), solved=solved, timed_out=timed_out)


class _Solved(Exception):
    """Raised by the evaluation hook to end a sampling learner's loop once ``stop_when`` holds;
    carries the table the learner is updating in place, and whether the time limit ended it."""

    def __init__(self, Q: np.ndarray, timed_out: bool = False) -> None:
        super().__init__()
        self.Q, self.timed_out = Q, timed_out


class _EpisodeReturns:
    """Collects the (shaped) return of every training episode for the alarm, passing all else."""

    def __init__(self, env, sink: list[float]) -> None:
        self._env, self._sink, self._total = env, sink, 0.0

    def __getattr__(self, name: str):
        return getattr(self._env, name)

    def reset(self, **kwargs):
        self._total = 0.0
        return self._env.reset(**kwargs)

    def step(self, action):
        obs, r, terminated, truncated, info = self._env.step(action)
        self._total += float(r)
        if terminated or truncated:
            self._sink.append(self._total)
        return obs, r, terminated, truncated, info


@contextlib.contextmanager
def prepare(task: Task, algo: Algo, hp: TabularHyperparams, seed: int, init: layout.RunSpec | None = None) -> Iterator[Job]:
    if init is not None:
        raise ZooError(f"{algo.name} is tabular: it learns its table from scratch in seconds; train without --init-from")
    yield Job(task, algo, hp)


def not_resumable(spec: layout.RunSpec) -> str:
    return (f"{spec.path} is a tabular run, which has no checkpoints (it trains in seconds); "
            f"start a new one with: zoo train {spec.task} --algo {spec.algo}")


def resume(spec: layout.RunSpec) -> Iterator[Job]:
    raise ZooError(not_resumable(spec))


def load(spec: layout.RunSpec, which: str = layout.MODEL) -> np.ndarray:
    """The run's learned table; a tabular run keeps one table, never a best model."""
    if which != layout.MODEL:
        raise ZooError(f"{spec.path} is a tabular run: it keeps one table ({Q_TABLE}), no {which}; "
                       f"evaluate it without --best")
    path = spec.path / Q_TABLE
    if not path.is_file():
        raise ZooError(f"{spec.path} has no {Q_TABLE}; the run may not have finished")
    try:
        return np.load(path, allow_pickle=False)
    except (ValueError, OSError) as exc:
        raise ZooError(f"{path} could not be loaded ({type(exc).__name__}); retrain the run") from None


def evaluate(spec: layout.RunSpec, episodes: int, which: str, seed: int, deterministic: bool = True) -> EvalResult:
    if not deterministic:
        raise ZooError(f"{spec.path}: a {spec.algo} table's policy is greedy, with no actions to sample; "
                       f"evaluate it without --stochastic")
    return evaluate_table(tasks.get(spec.task), load(spec, which), episodes, seed, get_algo(spec.algo))
