"""zoo campaign: the file checked whole before anything runs; cells run as Ray tasks on the embedded
local cluster, skipped when done; and on a real two-node Ray cluster (``ray start``) that loses a
node mid-run, the lost cell resumes from its checkpoint on the other node instead of from zero."""

from __future__ import annotations

import contextlib
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import psutil
import pytest
import yaml

from benchmarks.learn import RECORDS
from tests.conftest import assert_one_line_error, run_zoo
from zoo.campaign import cells, plan
from zoo.core.errors import ZooError
from zoo.runs import layout


@pytest.fixture(autouse=True)
def _cores_of_their_own(tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch) -> None:
    """The cells of these tests lock cores in a folder of their own: a campaign training on this
    machine (its cells hold the machine's core locks) must not hold the suite up."""
    monkeypatch.setenv("ZOO_CAMPAIGN_CORES_DIR", str(tmp_path_factory.mktemp("cores")))


def _file(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "campaign.yml"
    path.write_text(text)
    return path


def test_a_campaign_file_is_checked_whole_before_anything_runs(tmp_path: Path) -> None:
    good = plan.read(_file(tmp_path, "runs_dir: out\nruns:\n  - {task: cartpole, algo: ppo, seeds: [0, 2]}\n"
                                     "  - {task: fetch-push, seeds: 2, set: {n_timesteps: 3000, learning_rate: 0.001}}\n"))
    assert [c.label for c in good.cells][:2] == ["cartpole/ppo/s0", "cartpole/ppo/s2"]
    push = good.cells[2:]
    assert [c.seed for c in push] == [0, 1] and push[0].algo == "sac"  # fetch-push's default algorithm
    assert push[0].overrides == ("n_timesteps=3000", "learning_rate=0.001") and push[0].name != "s0"
    assert good.runs_dir == (tmp_path / "out").resolve()
    bad = {"runs_dir: out\nruns:\n  - {task: cartpole, seed: 1}\n": "unknown key 'seed' (did you mean: seeds",
           "runs_dir: out\nrun:\n  - {task: cartpole}\n": "unknown key 'run' (did you mean: runs",
           "runs_dir: out\nruns:\n  - {task: cartpol}\n": "runs[0] (cartpol)",
           "runs_dir: out\nruns:\n  - {task: cartpole, set: {learning_rat: 0.1}}\n": "learning_rat",
           "runs_dir: out\nruns:\n  - {task: cartpole, algo: sac}\n": "runs[0] (cartpole)",
           "runs_dir: out\nruns:\n  - {task: cartpole, seeds: [1, 1]}\n": "distinct seeds",
           "runs_dir: out\nruns:\n  - {task: cartpole}\n  - {task: cartpole, seeds: [0]}\n": "already in the campaign",
           "runs_dir: out\nruns: []\n": "runs",
           "- a list\n": "expected a mapping"}
    for text, expected in bad.items():
        with pytest.raises(ZooError) as refused:
            plan.read(_file(tmp_path, text))
        assert expected in str(refused.value) and "\n" not in str(refused.value), str(refused.value)
    assert_one_line_error(run_zoo("campaign", "run", str(tmp_path / "campaign.yml"), cwd=tmp_path), "expected a mapping")
    assert not (tmp_path / "out").exists()


def _ray(temp: Path, *args: str) -> subprocess.CompletedProcess:
    """``ray start ...``, its processes marked (in their environment, which Ray's daemons inherit) for
    the clean-up; niceness 0 as docs/campaigns.md says."""
    ray = Path(sys.executable).parent / "ray"
    return subprocess.run([str(ray), *args], capture_output=True, text=True, timeout=120,
                          env={**os.environ, "RAY_worker_niceness": "0", "ZOO_TEST_RAY": str(temp)})


def _stop(temp: Path) -> None:
    """This cluster's processes only (a campaign of another test may be running)."""
    for proc in psutil.process_iter():
        with contextlib.suppress(psutil.Error):
            if proc.environ().get("ZOO_TEST_RAY") == str(temp):
                proc.kill()
    shutil.rmtree(temp, ignore_errors=True)


def _trains(cell_root: Path) -> list[psutil.Process]:
    return [p for p in psutil.process_iter(["cmdline"])
            if p.info["cmdline"] and "train" in p.info["cmdline"] and any(str(cell_root) in a for a in p.info["cmdline"])]


def test_record_adds_a_seed_to_its_record_and_makes_the_first_one(tmp_path: Path,
                                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    cell = plan.Cell("chain", "q-learning", 5, None, (), record=True)
    monkeypatch.setenv("RECORDS_DIR", str(tmp_path))
    assert cell.follow_ups(Path("RUN")) == [["benchmarks.learn", "chain", "q-learning", "--from-runs", "RUN"]]
    shutil.copy(RECORDS / "chain.q-learning.yml", tmp_path)
    assert cell.follow_ups(Path("RUN")) == [["benchmarks.learn", "chain", "q-learning", "--add", "--from-runs", "RUN"]]


def test_a_cells_child_takes_sigint_even_from_a_thread_that_blocks_it(tmp_path: Path) -> None:
    """Ray's worker threads block SIGINT; a cell's ``zoo train`` must not inherit that, or the
    campaign's Ctrl-C (a Ray cancel, SIGINT to the child) never stops it."""
    import threading

    from zoo.campaign import worker

    masks: dict[str, int] = {}

    def in_a_blocking_thread() -> None:
        signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
        with (tmp_path / "log").open("w") as log:
            proc = worker.spawn([sys.executable, "-c", "import time; time.sleep(30)"], log, dict(os.environ),
                                set(), os.getpid())
        try:
            status = Path(f"/proc/{proc.pid}/status").read_text()
            masks["child"] = int(re.search(r"SigBlk:\s+([0-9a-f]+)", status).group(1), 16)
            masks["thread"] = int(re.search(r"SigBlk:\s+([0-9a-f]+)", Path(
                f"/proc/self/task/{threading.get_native_id()}/status").read_text()).group(1), 16)
        finally:
            proc.kill()
            proc.wait()

    thread = threading.Thread(target=in_a_blocking_thread)
    thread.start()
    thread.join()
    sigint = 1 << (signal.SIGINT - 1)
    assert masks["thread"] & sigint, "the thread did not block SIGINT: the test tests nothing"
    assert not masks["child"] & sigint, "the cell's child starts with SIGINT blocked"


def test_a_cell_holds_a_lock_on_each_of_its_cores_even_when_it_takes_them_all(tmp_path: Path,
                                                                                monkeypatch: pytest.MonkeyPatch) -> None:
    """A cell asking for as many cores as the machine has (or more) still locks every one of them,
    so another campaign's cell on this machine waits instead of sharing its cores."""
    from zoo.campaign import worker

    monkeypatch.setattr(worker, "CORES_DIR", tmp_path)
    allowed = sorted(os.sched_getaffinity(0))
    probe = ("import sys; from filelock import FileLock, Timeout\n"
             "try: FileLock(sys.argv[1]).acquire(timeout=0)\nexcept Timeout: sys.exit(3)")
    with worker.cores(len(allowed) + 1) as pinned:
        assert pinned == set(allowed)
        for core in allowed:
            taken = subprocess.run([sys.executable, "-c", probe, str(tmp_path / f"core-{core}.lock")])
            assert taken.returncode == 3, f"core {core} was not locked"
    free = subprocess.run([sys.executable, "-c", probe, str(tmp_path / f"core-{allowed[0]}.lock")])
    assert free.returncode == 0


def test_a_campaign_runs_on_its_own_local_cluster_records_its_seeds_and_a_restart_skips_them(tmp_path: Path) -> None:
    """No --address: the campaign starts a Ray cluster of its own and runs a file of two tasks and two
    algorithms (tabular cells keep it cheap; the two-node test below trains SB3 cells). ``record`` adds each finished seed to the record (a copy,
    RECORDS_DIR); ``ship`` ships a run only when its seed is the record's median, which these are not."""
    pytest.importorskip("ray", reason="the campaign extra is part of make install")
    records_dir = tmp_path / "records"
    shutil.copytree(RECORDS, records_dir)
    path = _file(tmp_path, "runs_dir: out\nruns:\n  - {task: chain, algo: q-learning, seeds: [3, 4], record: true, "
                           "ship: true}\n  - {task: grid-2x2, algo: sarsa, seeds: 1}\n")
    result = run_zoo("campaign", "run", str(path), cwd=tmp_path, timeout=300, env={"RECORDS_DIR": str(records_dir)})
    assert result.returncode == 0, result.stderr + result.stdout
    assert "3 cells, 0 done, 3 to run" in result.stdout and "3 of 3 cells done" in result.stdout
    assert result.stdout.count("benchmarks.learn done") == 2 and result.stdout.count("benchmarks.ship done") == 2
    campaign = plan.read(path)
    for cell in campaign.cells:
        standing = cells.standing(cell, campaign.runs_dir)
        assert standing.state == "done" and standing.steps > 0 and standing.latest.startswith("return"), standing
    for cell in campaign.cells[:2]:
        # the median of seeds 0-3 (the first to finish) is seed 1, of seeds 0-4 seed 2
        assert "is not the median seed of its record" in (cell.root(campaign.runs_dir) / cells.LOG).read_text()
    record = yaml.safe_load((records_dir / "chain.q-learning.yml").read_text())
    # in seed order, whichever cell finished first
    assert record["seeds"] == [0, 1, 2, 3, 4] and len(record["fresh_evaluation"]["return"]["per_seed"]) == 5
    assert (RECORDS / "chain.q-learning.yml").read_text() != (records_dir / "chain.q-learning.yml").read_text()
    status = run_zoo("campaign", "status", str(path), cwd=tmp_path)
    assert status.returncode == 0 and "3 done" in status.stdout, status.stdout
    again = run_zoo("campaign", "run", str(path), cwd=tmp_path)
    assert again.returncode == 0 and "3 done, 0 to run" in again.stdout, again.stdout
    assert [cells.follow_ups_owed(cell, campaign.runs_dir) for cell in campaign.cells] == [[], [], None]

    # a stop that cut seed 3's ship short, after its record took the seed: the next run ships it, and only that
    # (a second --add of the seed would fail)
    cut = campaign.cells[0]
    cells.owe(cut, campaign.runs_dir, ["benchmarks.ship"])
    assert cells.standing(cut, campaign.runs_dir).note.startswith("benchmarks.ship owed")
    owed = run_zoo("campaign", "run", str(path), cwd=tmp_path, env={"RECORDS_DIR": str(records_dir)})
    assert owed.returncode == 0 and "3 done, 0 to run, 1 with follow-ups to finish" in owed.stdout, owed.stdout
    assert "benchmarks.ship done" in owed.stdout and "benchmarks.learn" not in owed.stdout, owed.stdout
    assert cells.follow_ups_owed(cut, campaign.runs_dir) == [] and cells.standing(cut, campaign.runs_dir).note == ""


def test_a_stop_reaches_a_running_cell_which_saves_a_checkpoint_and_resumes_from_it(tmp_path: Path) -> None:
    """The stop file in a cell's folder (what the driver writes on Ctrl-C: a Ray cancel does not
    always reach a worker waiting on its child) makes the cell's worker pass SIGINT to its training,
    which stops at its next step with a checkpoint; the next run of the campaign resumes the cell from
    it, and SIGTERM to that run's driver (Slurm's time limit, ``scancel``; Ray's own handler would
    shut the cluster down under the cells) stops it the same way, exit status 143."""
    pytest.importorskip("ray", reason="the campaign extra is part of make install")
    path = _file(tmp_path, "runs_dir: out\nruns:\n  - {task: cartpole, algo: ppo, seeds: [0], steps: 400000,\n"
                           "     set: {eval_freq: 2048, stop_when: null}}\n")
    (cell,) = plan.read(path).cells
    runs_dir, log = tmp_path / "out", cell.root(tmp_path / "out") / cells.LOG

    drivers: list[subprocess.Popen] = []

    def start() -> subprocess.Popen:
        drivers.append(subprocess.Popen([sys.executable, "-m", "zoo.cli", "campaign", "run", str(path)],
                                        cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True))
        return drivers[-1]

    try:
        _stop_and_resume(cell, runs_dir, log, start)
    finally:  # a failed assertion must not leave a campaign training
        for driver in drivers:
            if driver.poll() is None:
                driver.send_signal(signal.SIGINT)  # its cells stop, then its Ray cluster
                try:
                    driver.wait(timeout=120)
                except subprocess.TimeoutExpired:
                    driver.kill()
                    driver.wait()


def _stop_and_resume(cell: plan.Cell, runs_dir: Path, log: Path, start) -> None:

    def wait_for(condition, what: str) -> None:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and not condition():
            time.sleep(0.5)
        assert condition(), what

    first = start()
    wait_for(lambda: cells.standing(cell, runs_dir).steps > 0, "the cell never evaluated")
    (cell.root(runs_dir) / cells.STOP).touch()
    out, err = first.communicate(timeout=200)
    assert first.returncode == 1 and "0 of 1 cells done, 1 stopped" in out, out + err
    assert cells.standing(cell, runs_dir).state == "interrupted"
    assert log.read_text().count("checkpoint saved") == 1, log.read_text()[-2000:]

    second = start()  # the driver clears the stop of the first run, and the cell resumes
    wait_for(lambda: re.search(r"^# .*: zoo train --resume", log.read_text(), re.M), "the cell did not resume")
    wait_for(lambda: cells.standing(cell, runs_dir).state == "running", "the resumed cell did not start")
    time.sleep(3)
    second.send_signal(signal.SIGTERM)  # as Slurm's time limit or scancel ends a job: the same stop as Ctrl-C
    out, err = second.communicate(timeout=200)
    assert second.returncode == 143 and "terminated (SIGTERM): stopping the running cells" in err, out + err
    text = log.read_text()
    assert text.count("checkpoint saved") == 2, text[-2000:]
    steps = [int(n.replace(",", "")) for n in re.findall(r"interrupted at ([\d,]+) steps", text)]
    assert steps[1] > steps[0] > 0, steps  # resumed from the first stop's checkpoint, not from zero


def test_a_campaign_survives_losing_a_node_of_a_two_node_cluster(tmp_path: Path) -> None:
    """A head and a second node (``ray start``, one CPU each) on this machine; the second node is
    killed (its raylet, SIGKILL) once its cell has a checkpoint. Ray runs the cell again on the head,
    which resumes it from that checkpoint: both runs finish with every evaluation, the lost one
    resumed at a step above zero."""
    pytest.importorskip("ray", reason="the campaign extra is part of make install")
    port, manager = 26379 + os.getpid() % 1000, 27000 + os.getpid() % 1000
    temp = Path(tempfile.mkdtemp(prefix="zr", dir="/tmp"))  # short: Ray's socket paths live under it
    small = ["--object-store-memory", str(80 * 2**20), "--disable-usage-stats"]
    head = _ray(temp, "start", "--head", "--port", str(port), "--num-cpus", "1", "--include-dashboard=false",
                "--temp-dir", str(temp), *small)
    assert head.returncode == 0, head.stderr
    try:
        node = _ray(temp, "start", "--address", f"127.0.0.1:{port}", "--num-cpus", "1", "--node-manager-port",
                    str(manager), *small)
        assert node.returncode == 0, node.stderr
        path = _file(tmp_path, "runs_dir: out\nruns:\n  - {task: cartpole, algo: ppo, seeds: 2, steps: 20480, "
                               "set: {eval_freq: 2048, eval_episodes: 2, checkpoint_freq: 2048, stop_when: null}}\n")
        campaign = plan.read(path)
        driver = subprocess.Popen([sys.executable, "-m", "zoo.cli", "campaign", "run", str(path), "--address",
                                   f"127.0.0.1:{port}"], cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                  text=True)
        (raylet,) = [p for p in psutil.process_iter(["name", "cmdline"])
                     if "raylet" in (p.info["name"] or "") and f"--node_manager_port={manager}" in " ".join(
                         p.info["cmdline"] or [])]
        lost = None
        deadline = time.monotonic() + 240
        while lost is None and time.monotonic() < deadline and driver.poll() is None:
            for cell in campaign.cells:
                run = cells.run_folder(cell, campaign.runs_dir)
                on_node = [t for t in _trains(cell.root(campaign.runs_dir))
                           if raylet.pid in {a.pid for a in t.parents()}]
                early = run is not None and int((layout.evaluations(run) or [{"timesteps": 0}])[-1]["timesteps"]) < 8192
                if early and on_node and list((run / "checkpoints").glob("step-*/state.json")):
                    lost = cell
            time.sleep(0.5)
        if lost is None:
            driver.kill()
            raise AssertionError(f"the second node's cell never reached a checkpoint: {driver.communicate()}")
        raylet.send_signal(signal.SIGKILL)
        out, err = driver.communicate(timeout=400)
        assert driver.returncode == 0, err + out
        for cell in campaign.cells:
            run = cells.run_folder(cell, campaign.runs_dir)
            assert cells.standing(cell, campaign.runs_dir).state == "done"
            steps = [int(r["timesteps"]) for r in layout.evaluations(run)]
            assert steps == list(range(2048, 20480 + 1, 2048)), (cell.label, steps)
        run = cells.run_folder(lost, campaign.runs_dir)
        resumed = [int(s) for s in re.findall(r"# resumed at step (\d+)", (run / layout.COMMAND).read_text())]
        assert resumed and min(resumed) > 0, (run / layout.COMMAND).read_text()
    finally:
        _stop(temp)
