"""Run folders: one writer for both kinds of learner, and a command.txt that reproduces the run."""

from __future__ import annotations

import os
import shlex
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import psutil
import pytest
import yaml

from tests.conftest import assert_accounted
from zoo.cli import main
from zoo.core import timing
from zoo.core.errors import ZooError
from zoo.runs import layout
from zoo.train import evaluate_run, resume, train


def test_a_tabular_run_folder_is_complete_and_its_command_retrains_it(tmp_path: Path, capsys) -> None:
    argv = ["train", "mine-field", "--algo", "q-learning", "--steps", "3000", "--seed", "3",
            "--set", "alpha=0.3", "--runs-dir", str(tmp_path / "a b"), "--quiet"]  # a space: quoting
    assert main(argv) == 0
    run = Path(capsys.readouterr().out.strip().splitlines()[-1])
    for name in (layout.CONFIG, layout.COMMAND, layout.META, layout.STATUS, layout.EVALUATIONS, "q_table.npy"):
        assert (run / name).is_file(), name
    assert shlex.split((run / layout.COMMAND).read_text()) == ["zoo", *argv]
    meta = yaml.safe_load((run / layout.META).read_text())
    assert meta["seed"] == 3 and meta["backend"] == "numpy" and "numpy" in meta["packages"]
    status = layout.read_status(run)
    assert_accounted(status.pop("seconds"), {"start_up", "training", "evaluation", "model_saves"})
    machine = status.pop("machine")
    assert machine["cpus"] == os.cpu_count() and machine["others_busy_cpus"] >= 0
    assert machine["alone"] == (machine["others_busy_cpus"] < timing.ALONE_BELOW_CPUS)
    assert machine["core_gflops"] is None  # a run of seconds never pays for the core-speed probe
    assert machine["cpu"] == timing.cpu_model() and "(" in machine["cpu"]  # which CPU, and its vector unit
    assert status == {"status": "finished", "steps": 3000}
    saved = yaml.safe_load((run / layout.CONFIG).read_text())
    assert saved["hyperparams"]["alpha"] == 0.3 and saved["hyperparams"]["n_timesteps"] == 3000

    assert main(shlex.split((run / layout.COMMAND).read_text())[1:]) == 0  # the command, run again
    again = Path(capsys.readouterr().out.strip().splitlines()[-1])
    assert again != run
    assert yaml.safe_load((again / layout.CONFIG).read_text()) == saved
    assert np.array_equal(np.load(again / "q_table.npy"), np.load(run / "q_table.npy"))


def test_a_tabular_run_is_refused_what_it_does_not_have(tmp_path: Path) -> None:
    run = train("chain", "value-iteration", runs_dir=tmp_path, quiet=True).run
    assert evaluate_run(run, 2).mean == 7.0  # the solver's table, from the folder alone
    with pytest.raises(ZooError, match="keeps one table"):
        evaluate_run(run, 2, layout.BEST_MODEL)
    (run / layout.STATUS).unlink()  # as if it had been killed
    with pytest.raises(ZooError, match="no checkpoints"):
        resume(run)


def test_csv_and_status_helpers(tmp_path: Path) -> None:
    rows = [{"timesteps": 1, "mean_return": 2.5}, {"timesteps": 2, "mean_return": ""}]
    layout.write_csv(tmp_path / "a.csv", rows, ["timesteps", "mean_return"])
    assert (tmp_path / "a.csv").read_text().splitlines() == ["timesteps,mean_return", "1,2.5", "2,"]
    assert layout.read_status(tmp_path) == {}
    layout.write_status(tmp_path, "interrupted", np.int64(40))
    assert layout.read_status(tmp_path) == {"status": "interrupted", "steps": 40}
    assert not list(tmp_path.glob(".*"))  # atomic writes leave no temporaries


def test_resuming_appends_the_resume_command(tmp_path: Path) -> None:
    run = layout.new_run_dir(tmp_path, "cartpole", "ppo", 0)
    layout.write_text(run / layout.COMMAND, "zoo train cartpole\n")
    layout.append_command(run, "# resumed at step 5: zoo train --resume x")
    assert (run / layout.COMMAND).read_text() == "zoo train cartpole\n# resumed at step 5: zoo train --resume x\n"


# Spins until it has used 1.5 s of CPU (at most 30 s of wall-clock): on a machine busy with the rest
# of the suite it gets less than a core, so the tests wait for CPU time, never for a fixed sleep.
SPIN = [sys.executable, "-c",
        "import time\nend = time.time() + 30\nwhile time.process_time() < 1.5 and time.time() < end: pass"]


def _wait_for(used: Callable[[], float], cpu_s: float, timeout_s: float = 25.0) -> float:
    """Polls ``used()`` (CPU-seconds) until it reaches ``cpu_s`` or ``timeout_s`` passes; returns the last read."""
    deadline = time.monotonic() + timeout_s
    while (now := used()) < cpu_s and time.monotonic() < deadline:
        time.sleep(0.1)
    return now


def test_a_run_reads_its_core_speed_at_checkpoints_and_leaves_torch_s_threads_alone(
        tmp_path: Path, capsys, monkeypatch: pytest.MonkeyPatch) -> None:
    """The reading a record's wall-clock is read beside: taken at a checkpoint (here every 512 steps,
    with the probe's 5-minute spacing switched off), the median in status.yml."""
    import torch

    readings: list[float] = []
    probe = timing.core_gflops
    monkeypatch.setattr(timing, "PROBE_EVERY_S", 0.0)
    monkeypatch.setattr(timing, "core_gflops", lambda: readings.append(probe(0.05)) or readings[-1])
    argv = ["train", "cartpole", "--steps", "2048", "--set", "checkpoint_freq=512", "--set", "stop_when=null",
            "--runs-dir", str(tmp_path), "--quiet"]
    assert main(argv) == 0
    run = Path(capsys.readouterr().out.strip().splitlines()[-1])
    assert len(readings) >= 3 and all(1.0 < r < 10_000.0 for r in readings), readings  # one per checkpoint
    assert layout.read_status(run)["machine"]["core_gflops"] == round(sorted(readings)[len(readings) // 2], 1)
    threads = torch.get_num_threads()
    torch.set_num_threads(2)
    try:
        assert probe(0.02) > 1.0 and torch.get_num_threads() == 2  # one thread to read, the run's back after
    finally:
        torch.set_num_threads(threads)
    torch.manual_seed(0)
    expected = torch.rand(4)
    torch.manual_seed(0)
    probe(0.02)
    assert torch.equal(torch.rand(4), expected)  # a reading leaves the run's own random draws as they were


def test_a_run_tells_another_process_s_load_from_its_own() -> None:
    """What makes a record's wall-clock "alone": a process that is not ours (here a spinning one whose
    parent has exited) counts as other load; a child of ours (a subprocess env) counts as our own."""
    started, share = time.monotonic(), timing.MachineShare()
    shell = subprocess.run(["sh", "-c", f"{shlex.join(SPIN)} >/dev/null 2>&1 & echo $!"], check=True,
                           capture_output=True, text=True)  # the spinner outlives its shell: not our child
    stranger = psutil.Process(int(shell.stdout))
    spun = _wait_for(lambda: sum(stranger.cpu_times()[:2]), 1.0)  # user + system: what it really used
    others, elapsed = share.others_busy_cpus(), time.monotonic() - started
    assert spun >= 1.0, spun  # it ran (a neighbour's load alone cannot pass this test)
    assert others * elapsed >= 0.9 * spun, (others, elapsed, spun)  # and all of it counts as other load

    before = timing._own_busy_s()
    child = subprocess.Popen(SPIN)
    try:
        assert _wait_for(lambda: timing._own_busy_s() - before, 0.5) >= 0.5  # a living child's CPU is ours
    finally:
        child.kill()
        child.wait()
