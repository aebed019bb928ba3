"""The SB3 learner: SB3, SB3-contrib and SBX models trained with the suite's callbacks (progress,
evaluations, checkpoints, divergence guard, Rerun recordings), resumable from their checkpoints."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from pathlib import Path

import torch
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.vec_env import VecEnv

import tasks
from tasks import Task
from zoo.config.algos import Algo, get_algo
from zoo.config.schema import Hyperparams
from zoo.core.bounds import thread_budget, usable_cpus
from zoo.core.errors import DiskFull, Diverged, ZooError
from zoo.core.results import EvalResult, TrainResult
from zoo.core.timing import Phases
from zoo.learners.alarm import HackingAlarm
from zoo.learners.base import OnEval
from zoo.learners.sb3 import overlap
from zoo.learners.sb3.callbacks import DivergenceGuard, Progress, ShapedReturns, TensorBoardClock, TrainingEpisodes
from zoo.learners.sb3.envs import make_vec_env
from zoo.learners.sb3.evaluate import evaluate as evaluate_model
from zoo.learners.sb3.evaluate import load_model, put_weights
from zoo.learners.sb3.model import build_model, check_compatible
from zoo.learners.sb3.saving import Checkpoint
from zoo.learners.sb3.scorekeeping import Evaluation
from zoo.learners.sb3.settings import torch_settings
from zoo.learners.sb3.signals import StopOnSignal
from zoo.runs import checkpoint, layout

MAX_EVAL_ENVS = 10
SUBPROC_EVAL_ENVS_PER_CPU = 2
# what torch says when a policy's outputs are no longer finite: with argument validation (SB3's
# default) a distribution refuses NaN parameters; without it, sampling a NaN categorical fails
NON_FINITE = ("invalid values", "probability tensor contains either `inf`, `nan` or element < 0")


def eval_envs(hp: Hyperparams) -> int:
    """Evaluation episodes run side by side, one policy forward pass for all of them: on
    CartPole this makes an evaluation several times cheaper than one env at a time. In worker
    processes (``vec_env: subproc``) two per core the run may use: more only wait, and each is a
    process to start and hold."""
    side_by_side = min(hp.eval_episodes, MAX_EVAL_ENVS)
    return min(side_by_side, SUBPROC_EVAL_ENVS_PER_CPU * usable_cpus()) if hp.vec_env == "subproc" else side_by_side


def default_threads(algo: Algo, hp: Hyperparams) -> int:
    """Measured on 2 cores: small on-policy MLPs run fastest on one thread, SAC-style updates and
    CNNs on two (of the cores the process may use, and no more than ``OMP_NUM_THREADS``: a run
    pinned to one core gets one thread). An SBX run computes in JAX, on XLA's threads: torch only
    copies each replay batch into tensors, and with two threads its OpenMP workers wait for cores
    that XLA and the env workers hold (a hand-manipulate HER batch's copy, on a busy 2-core
    machine: 790 us with two threads, 44 us with one), so it gets one."""
    if hp.backend == "sbx" or (not algo.off_policy and hp.policy != "CnnPolicy"):
        return 1
    return max(1, min(2, thread_budget()))


def resolve_device(requested: str) -> str:
    """``auto`` uses a CUDA GPU where there is one; nothing requires it."""
    if requested == "auto":
        return "cuda" if torch.cuda.is_available() else "cpu"
    if requested == "cuda" and not torch.cuda.is_available():
        raise ZooError("device: cuda was asked for but no CUDA GPU is available; use device: auto")
    return requested


class Job:
    """An SB3 model with its evaluation env, built and checked; ``learn`` trains it."""

    def __init__(self, algo: Algo, hp: Hyperparams, model: BaseAlgorithm, eval_env: VecEnv,
                 device: str, state: dict | None = None) -> None:
        self.algo, self.hp, self.model, self.eval_env = algo, hp, model, eval_env
        self.device, self.backend, self.state = device, hp.backend, state or {}

    @property
    def start(self) -> int:
        return self.model.num_timesteps

    def learn(self, spec: layout.RunSpec, quiet: bool, on_eval: OnEval | None, phases: Phases) -> TrainResult:
        """Train into the run folder ``spec.path``, from ``state`` when resuming. Ctrl-C (or
        SIGTERM) stops training at the next env step with a checkpoint to resume from."""
        run, hp, algo, model = spec.path, self.hp, self.algo, self.model
        start = model.num_timesteps
        model.tensorboard_log = str(run / "tb")
        limit = hp.stop_when.steps if hp.stop_when is not None else None
        progress = Progress(limit or hp.n_timesteps, disable=quiet)  # a step limit is where this run ends
        shaped = ShapedReturns() if hp.shaping else None
        alarm = HackingAlarm(run, hp.shaping.alarm_window) if hp.shaping else None
        evaluation = Evaluation(self.eval_env, run, every=min(hp.eval_freq, hp.n_timesteps),
                                episodes=hp.eval_episodes, progress=progress, on_eval=on_eval,
                                shaped=shaped, alarm=alarm, stop_when=hp.stop_when, phases=phases)
        evaluation.restore(self.state, start)
        saver = Checkpoint(run, hp.checkpoint_freq, hp.checkpoint_minutes, evaluation, start)
        stop = StopOnSignal()
        callbacks = [stop, progress, DivergenceGuard(), TrainingEpisodes(), *([shaped] if shaped else []),
                     evaluation, saver, TensorBoardClock(phases)]
        if hp.demos is not None and hp.demos.critic_warmup_steps > start:  # not past it on a resume
            from zoo.learners.sb3.demos import HoldActor

            callbacks.append(HoldActor(hp.demos.critic_warmup_steps))
        recorder = None
        if hp.record_every:
            from zoo.learners.sb3.record_every import RecordEvery

            recorder = RecordEvery(run, hp.record_every, spec.seed + layout.RECORD_EVERY_SEED)
            recorder.last = start
            callbacks.append(recorder)
        status = "finished"
        phases.loop_started()
        with contextlib.ExitStack() as saving:  # from the end of training on, a signal waits for the saves
            try:
                with stop:
                    model.learn(total_timesteps=hp.n_timesteps - start, callback=callbacks, tb_log_name=algo.cls,
                                reset_num_timesteps=start == 0)
                    overlap.finish(model)  # the last collection's updates, queued (overlap_updates)
                if stop.requested:
                    status = "interrupted"
            except KeyboardInterrupt:
                status = "interrupted"
            except DiskFull as exc:  # the files before the write that failed are intact: say so in status.yml
                with contextlib.suppress(OSError, ZooError):
                    layout.write_status(run, "disk full", model.num_timesteps, phases=phases)
                said = str(exc)
                raise DiskFull(said if "--resume" in said else
                               said.replace("then try again", f"then resume with: zoo train --resume {run}")) from None
            except (Diverged, ValueError, RuntimeError) as exc:
                if not isinstance(exc, Diverged) and not any(sign in str(exc) for sign in NON_FINITE):
                    raise
                status = "diverged"
                reason = str(exc).splitlines()[0]
            finally:
                saving.enter_context(stop.shielded())
                phases.loop_ended()
                progress._on_training_end()
                if recorder is not None:
                    recorder.wait()
            if status == "diverged":
                layout.write_status(run, status, model.num_timesteps, phases=phases)
                good = checkpoint.latest(run)
                raise Diverged(f"training diverged ({reason}); the last good checkpoint is "
                               f"{good or 'none (diverged before the first)'}: lower the learning rate, "
                               f"or resume from it with zoo train --resume {run}")
            if status == "interrupted":
                if not hasattr(saver, "model"):  # a second signal before SB3 handed the callbacks the model
                    saver.init_callback(model)
                saver.save()
                layout.write_status(run, status, model.num_timesteps, phases=phases)
            else:
                with phases("model_saves"):
                    checkpoint.save_model(model, run)
                if evaluation.last_eval != model.num_timesteps:
                    evaluation.run_evaluation()
                layout.write_status(run, status, model.num_timesteps, evaluation.solved, phases, evaluation.timed_out)
            return TrainResult(run=run, steps=model.num_timesteps, final=evaluation.latest, solved=evaluation.solved,
                               timed_out=evaluation.timed_out,
                               interrupted=status == "interrupted", evaluations=tuple(evaluation.history),
                               record_seconds=recorder.seconds if recorder else 0.0,
                               updates=int(getattr(model, "_n_updates", 0)))


@contextlib.contextmanager
def _envs(task: Task, algo: Algo, hp: Hyperparams, seed: int, step: int = 0,
          stats: Path | None = None) -> Iterator[tuple[VecEnv, VecEnv, str]]:
    """The training and evaluation envs of a run of ``seed`` from ``step`` on, closed afterwards;
    torch's threads and checks set for the run (``torch_settings``) and the device resolved. The training seed moves on with the step, so a
    resumed run does not replay its first episodes; evaluations always see the same ones."""
    with torch_settings(hp.torch_threads or default_threads(algo, hp)):
        device = resolve_device(hp.device)
        env = make_vec_env(task, hp, seed + step, stats=stats, training=True)
        try:
            eval_env = make_vec_env(task, hp, seed + layout.EVAL_SEED, n_envs=eval_envs(hp), training=False)
        except BaseException:
            env.close()
            raise
        try:
            yield env, eval_env, device
        finally:
            env.close()
            eval_env.close()

@contextlib.contextmanager
def prepare(task: Task, algo: Algo, hp: Hyperparams, seed: int, init: layout.RunSpec | None = None) -> Iterator[Job]:
    """A new run; from ``init``'s weights and normalisation statistics (which go on updating) when
    given: a fine-tuning start, with step counters at zero and, off-policy, an empty replay buffer."""
    stats = layout.stats_for(init) if init is not None else None
    with _envs(task, algo, hp, seed, stats=stats) as (env, eval_env, device):
        check_compatible(task, hp, env)
        model = build_model(algo, hp, env, seed, device)
        if init is not None:
            put_weights(model, init)
            model.num_timesteps, model._n_updates = 0, 0
        yield Job(algo, hp, _with_demos(model, algo, hp, env, fresh=True), eval_env, device)


def _with_demos(model: BaseAlgorithm, algo: Algo, hp: Hyperparams, env: VecEnv, fresh: bool = False) -> BaseAlgorithm:
    """A training model with its ``demos:`` dataset beside its replay buffer (evaluations and
    rollouts of the run never need the dataset); a ``fresh`` one (not resumed) first clones the
    dataset's actions for ``demos.bc_steps`` steps."""
    if hp.demos is None:
        return model
    if not algo.off_policy or not hasattr(model, "replay_buffer"):
        raise ZooError(f"demos: is for off-policy algorithms with a replay buffer (sac, tqc, td3, ddpg, crossq), "
                       f"not {algo.name}; drop the demos: block or pick one of those")
    if hp.shaping is not None:
        raise ZooError("demos: with shaping: the demonstrations hold the task's true reward, the run would learn "
                       "from two rewards; drop one of the two")
    from zoo.learners.sb3.demos import attach, behaviour_clone, regularise

    attach(model, hp.demos, env)
    if fresh and hp.demos.bc_steps:
        behaviour_clone(model, hp.demos.bc_steps, hp.batch_size or 256)
    if hp.demos.bc_steps_per_update:
        regularise(model, hp.demos.bc_steps_per_update, hp.batch_size or 256, bool(hp.demos.q_filter))
    if hp.demos.actor_loss == "awac":
        from zoo.learners.sb3 import awac

        awac.use(model, hp.demos.awac_lambda or 1.0, standardise=hp.demos.awac_advantage == "standardised",
                 max_weight=hp.demos.awac_max_weight)
    return model


@contextlib.contextmanager
def resume(spec: layout.RunSpec) -> Iterator[Job]:
    """From the run's newest complete checkpoint; from the start only when the run has nothing to lose
    (it stopped before its first checkpoint and its first evaluation), else refused in one line."""
    task, algo, hp = tasks.get(spec.task), get_algo(spec.algo), spec.deep
    layout.clean_temporaries(spec.path)
    ckpt = checkpoint.latest(spec.path)
    if ckpt is None and checkpoint.progress(spec.path):
        raise ZooError(checkpoint.no_resume(spec))
    saved = layout.RunSpec(ckpt, spec.task, spec.algo, spec.seed, hp) if ckpt is not None else None
    stats = layout.stats_for(saved, run=spec.path) if saved is not None else None
    step = checkpoint.step_of(ckpt) if ckpt is not None else 0
    with _envs(task, algo, hp, spec.seed, step, stats) as (env, eval_env, device):
        if saved is None:
            yield Job(algo, hp, _with_demos(build_model(algo, hp, env, spec.seed, device), algo, hp, env, fresh=True),
                      eval_env, device)
            return
        model = _with_demos(load_model(saved, env=env, device=device, run=spec.path), algo, hp, env)
        yield Job(algo, hp, model, eval_env, device, checkpoint.restore(saved.path, model))


def load(spec: layout.RunSpec, which: str = layout.MODEL, env: VecEnv | None = None) -> BaseAlgorithm:
    """The run's model; without ``env``, around an evaluation env built from its folder."""
    if env is not None:
        return load_model(spec, env=env, which=which)
    env = make_vec_env(tasks.get(spec.task), spec.deep, seed=spec.seed, n_envs=1, training=False,
                       stats=layout.stats_for(spec, which))
    try:
        return load_model(spec, env=env, which=which)
    finally:
        env.close()


def evaluate(spec: layout.RunSpec, episodes: int, which: str, seed: int, deterministic: bool = True) -> EvalResult:
    """Rebuild the run's environment from its folder alone (with the normalisation statistics
    that belong to ``which``) and evaluate its saved model on fresh episodes, taking the policy's
    most likely action or, without ``deterministic``, sampling it."""
    stats = layout.stats_for(spec, which)
    env = make_vec_env(tasks.get(spec.task), spec.deep, seed=seed, n_envs=1, training=False,
                       stats=stats)
    try:
        # HER models need the env at load time (the buffer is rebuilt around it)
        return evaluate_model(load(spec, which, env), env, episodes, deterministic)
    finally:
        env.close()
