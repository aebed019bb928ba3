"""What killed or interrupted workers leave in a study, put right when a worker starts.

A database storage fails a dead worker's trial after its heartbeat's grace period and re-queues it
(``zoo.search.storage``); a journal file has no heartbeats, so a SIGKILLed worker's trial would stay
RUNNING for ever. Each trial names its worker (host, pid and the process's start time, which a
reused pid does not share): a worker starting on that host fails the trials of a worker that is
gone and queues their parameters again. Workers on other hosts cannot be checked from here; for
searches across machines use a database URL, whose heartbeats cover them.

An ``--enqueue``d trial cut short (Ctrl-C, a kill) is queued again on the next run of the command:
an enqueued config counts as tried only once a trial with its values completed, was pruned, waits,
or runs in a live worker.
"""

from __future__ import annotations

import socket
from collections.abc import Iterable
from typing import Any

import optuna
import psutil
from optuna.trial import FrozenTrial, TrialState

WORKER, STARTED = "worker", "worker_started"
TRIED = (TrialState.COMPLETE, TrialState.PRUNED, TrialState.WAITING, TrialState.RUNNING)


def mark(trial: optuna.Trial) -> None:
    """Name this process as the trial's worker."""
    me = psutil.Process()
    trial.set_user_attr(WORKER, f"{socket.gethostname()}:{me.pid}")
    trial.set_user_attr(STARTED, round(me.create_time(), 2))


def _gone(trial: FrozenTrial) -> bool:
    """Is the trial's worker a process of this host that no longer runs?"""
    host, _, pid = str(trial.user_attrs.get(WORKER, "")).rpartition(":")
    started = trial.user_attrs.get(STARTED)
    if host != socket.gethostname() or not pid.isdigit() or not isinstance(started, int | float):
        return False  # another host's, or made before workers were named: cannot tell
    try:
        return abs(psutil.Process(int(pid)).create_time() - started) > 1.0  # the pid, reused
    except psutil.NoSuchProcess:
        return True


def reclaim(study: optuna.Study) -> list[int]:
    """Fail the RUNNING trials of this host's dead workers and queue their parameters again;
    returns the numbers of the trials failed."""
    failed = []
    for trial in study.get_trials(deepcopy=False, states=(TrialState.RUNNING,)):
        if _gone(trial):
            study._storage.set_trial_user_attr(trial._trial_id, "reason", "its worker died")
            study._storage.set_trial_state_values(trial._trial_id, state=TrialState.FAIL)
            study.enqueue_trial(trial.params, user_attrs={"retried_from": trial.number})
            failed.append(trial.number)
    return failed


def enqueue(study: optuna.Study, configs: Iterable[dict[str, Any]]) -> None:
    """Queue each config unless a trial with its values was tried (``TRIED``)."""
    for values in configs:
        tried = [t for t in study.get_trials(deepcopy=False, states=TRIED)
                 if all(t.params.get(k, t.system_attrs.get("fixed_params", {}).get(k)) == v
                        for k, v in values.items())]
        if not tried:
            study.enqueue_trial(values)
