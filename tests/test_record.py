"""Rerun recordings read back with Rerun's own reader, and the viewer served on loopback."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import psutil
import pytest
import rerun.chunk

from tests.conftest import ROOT, listening_addresses, run_zoo, train_here, wait_http
from tests.postgres import free_port


def contents(path: Path) -> dict[str, list]:
    """Entity path -> list of (static, record batch) chunks."""
    found: dict[str, list] = {}
    for chunk in rerun.chunk.RrdReader(str(path)).store().stream():
        found.setdefault(chunk.entity_path, []).append((chunk.is_static, chunk.to_record_batch()))
    return found


def rows(found: dict[str, list], entity: str) -> int:
    return sum(batch.num_rows for _, batch in found.get(entity, []))


def scalars(found: dict[str, list], entity: str) -> np.ndarray:
    """Per-step scalar values of an entity, ordered by the step timeline."""
    steps, values = [], []
    for _, batch in found[entity]:
        steps += batch.column("step").to_pylist()
        values += [v[0] for v in batch.column("Scalars:scalars").to_pylist()]
    return np.asarray(values)[np.argsort(steps)]


def _train(runs_dir: Path, *args: str) -> Path:
    return train_here(*args, "--runs-dir", str(runs_dir))


@pytest.fixture(scope="module")
def cartpole_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return _train(tmp_path_factory.mktemp("runs"), "cartpole", "--steps", "3072", "--record-every", "1024")


def test_record_holds_one_row_per_step(cartpole_run: Path) -> None:
    result = run_zoo("record", str(cartpole_run), "--episodes", "2")
    assert result.returncode == 0, result.stderr
    path = Path(result.stdout.strip().splitlines()[-1])
    assert path.parent == cartpole_run / "rollouts" and path.suffix == ".rrd"
    found = contents(path)
    steps = rows(found, "/reward/true")
    assert steps > 2
    for entity in ["/policy/action", "/reward/shaped", "/camera/rgb", "/env/obs"]:
        assert rows(found, entity) == steps, entity
    assert rows(found, "/episode/return") == 2
    printed = [float(x) for x in result.stdout.split("true returns ")[1].splitlines()[0].split(", ")]
    assert scalars(found, "/episode/return").tolist() == pytest.approx(printed)
    assert sum(printed) == pytest.approx(scalars(found, "/reward/true").sum())
    assert not list(path.parent.glob(".*tmp*")), "temporary files left behind"
    # compacted (zoo/see/rrd.py): one chunk holds every step of an entity, not a chunk a step
    assert len(found["/reward/true"]) == 1 and len(found["/camera/rgb"]) < steps / 4


def test_recording_during_training_is_tagged_with_the_training_step(cartpole_run: Path) -> None:
    files = sorted((cartpole_run / "rollouts").glob("train-step-*.rrd"))
    # every 1024 steps, strictly before the end of training at 3072
    assert [f.name for f in files] == ["train-step-1024.rrd", "train-step-2048.rrd"]
    assert not list((cartpole_run / "rollouts").glob(".*")), "snapshots or logs left behind"
    for chunk in rerun.chunk.RrdReader(str(files[0])).store().stream():
        if chunk.entity_path == "/reward/true":
            assert set(chunk.to_record_batch().column("train_step").to_pylist()) == {1024}


def test_mujoco_scene_and_reward_terms(tmp_path: Path) -> None:
    run = _train(tmp_path, "half-cheetah", "--steps", "200", "--set", "learning_starts=1000", "--set", "eval_episodes=1")
    result = run_zoo("record", str(run), "--episodes", "1", "--size", "64x48")
    assert result.returncode == 0, result.stderr
    found = contents(Path(result.stdout.strip().splitlines()[-1]))
    steps = rows(found, "/reward/true")
    assert steps == 1000  # one whole HalfCheetah episode
    geoms = [e for e, chunks in found.items() if e.startswith("/scene/") and "/geom" in e]
    assert len(geoms) >= 9 and all(static for e in geoms for static, _ in found[e])
    shapes = {name for e in geoms for _, b in found[e] for name in b.schema.names}
    assert any(n.startswith("Capsules3D:") for n in shapes) and any(n.startswith("Boxes3D:") for n in shapes)
    assert rows(found, "/scene/torso") == steps  # the torso's pose, every step
    # HalfCheetah-v5's reward is the sum of its two reported terms, step by step
    total = scalars(found, "/reward/forward") + scalars(found, "/reward/ctrl")
    assert np.allclose(total, scalars(found, "/reward/true"), atol=1e-6)


def test_fetch_arm_meshes_have_their_colours_and_normals() -> None:
    """The Fetch arm's materials are white and its colours are on the geoms (MuJoCo's rule: a geom's
    own rgba wins unless it is the default grey); its meshes carry per-vertex normals so the viewer
    shades them. Before, the whole arm was drawn as one pale shape."""
    import mujoco

    import tasks
    from zoo.see import scene

    env = tasks.get("fetch-reach").make()
    model = scene.mujoco_handles(env)[0]
    geom = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "robot0:shoulder_lift_link")
    assert scene._colour(model, geom) == [21, 129, 195, 255]  # Fetch blue, not the white material
    floor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "floor0")
    assert scene._colour(model, floor) == [51, 51, 51, 255]  # default geom rgba: the material's colour
    mesh = scene._shape(model, geom)
    normals = np.asarray(mesh.vertex_normals.as_arrow_array().to_pylist())
    assert len(normals) == len(np.asarray(mesh.vertex_positions.as_arrow_array().to_pylist()))
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-5)
    env.close()


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGKILL],
                         ids=lambda s: s.name)
def test_web_viewer_serves_on_loopback_and_stops_however_replay_ends(cartpole_run: Path, sig: signal.Signals) -> None:
    """Ctrl-C, SIGTERM (timeout, a service manager), SIGHUP (a closed ssh session) and even SIGKILL of
    zoo replay leave no viewer process behind and both ports free."""
    port, data = free_port(), free_port()
    proc = subprocess.Popen([sys.executable, "-m", "zoo.cli", "replay", str(cartpole_run), "--web",
                             "--port", str(port), "--data-port", str(data)], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert wait_http(f"http://127.0.0.1:{port}/") == 200
        children = psutil.Process(proc.pid).children(recursive=True)
        assert children, "the viewer runs as a child process"
        local = listening_addresses()
        assert {f"127.0.0.1:{port}", f"127.0.0.1:{data}"} <= local
        assert not {f"0.0.0.0:{port}", f"[::]:{port}", f"*:{port}"} & local
    finally:
        proc.send_signal(sig)
        out, _ = proc.communicate(timeout=30)
    assert f"http://127.0.0.1:{port}/" in out
    gone, alive = psutil.wait_procs(children, timeout=10)
    assert not alive, f"left running after {sig.name}: {alive}"
    assert not {f"127.0.0.1:{port}", f"127.0.0.1:{data}"} & listening_addresses()


def test_atari_records_the_screen_and_the_agents_stacked_frames(tmp_path: Path) -> None:
    # breakout: an untrained agent's game ends after its 5 lives, a few hundred steps (Pong's: a thousand)
    run = _train(tmp_path, "breakout", "--steps", "256", "--set", "n_envs=2")
    result = run_zoo("record", str(run), "--episodes", "1")
    assert result.returncode == 0, result.stderr
    found = contents(Path(result.stdout.strip().splitlines()[-1]))
    steps = rows(found, "/reward/true")
    assert steps > 100 and rows(found, "/camera/rgb") == steps and rows(found, "/agent/frames") == steps
    image_format = found["/agent/frames"][0][1].column("Image:format").to_pylist()[0][0]
    assert (image_format["width"], image_format["height"]) == (4 * 84, 84)  # 4 frames side by side


def test_every_viewer_binds_the_host_asked_and_warns_beyond_loopback(capsys: pytest.CaptureFixture) -> None:
    from zoo.core.network import exposed
    from zoo.see.replay import viewer_command

    native = viewer_command(["a.rrd"], False, "127.0.0.1", 9090, 9876)  # its data server too
    assert native[native.index("--bind") + 1] == "127.0.0.1" and native[native.index("--port") + 1] == "9876"
    # the web viewer is given URLs (so rerun starts no gRPC server, whose file loop never sleeps)
    web = viewer_command(["http://127.0.0.1:9876/0/a.rrd"], True, "127.0.0.1", 9090, 9876)
    assert web[web.index("--bind") + 1] == "127.0.0.1" and web[web.index("--web-viewer-port") + 1] == "9090"
    assert "--port" not in web and not [a for a in web if a.endswith(".rrd") and not a.startswith("http://")]
    exposed("127.0.0.1", "the Rerun viewer")
    assert capsys.readouterr().err == ""
    exposed("0.0.0.0", "the Rerun viewer")
    assert "no authentication" in capsys.readouterr().err


def test_recording_workers_end_with_a_killed_training_run_and_leave_no_files(tmp_path: Path) -> None:
    """SIGKILL of training gives its ``--record-every`` worker SIGTERM (zoo.core.lifetime): it ends within
    seconds and removes its snapshot files and log; a resume removes anything a kill left."""
    proc = subprocess.Popen([sys.executable, "-m", "zoo.cli", "train", "hand-reach", "--steps", "1000000",
                             "--record-every", "500", "--set", "learning_starts=500", "--set", "stop_when=null",
                             "--runs-dir", str(tmp_path), "--quiet"], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 240
        workers: list[psutil.Process] = []
        while not workers:
            assert time.monotonic() < deadline and proc.poll() is None, "no recording worker started"
            found = {p: p.cmdline() for p in psutil.Process(proc.pid).children()}
            workers = [p for p, cmd in found.items() if "zoo.see.record_worker" in " ".join(cmd)]
            time.sleep(0.05)
        # their snapshots read now: a worker that has finished by the kill is a zombie, cmdline-less
        theirs = [Path(part) for worker in workers for part in found[worker] if ".snapshot-" in part]
        time.sleep(3)  # inside its import of torch, MuJoCo and Rerun, or recording
    finally:
        proc.kill()
        proc.wait()
    gone, alive = psutil.wait_procs(workers, timeout=20)
    assert not alive, f"left running after training was killed: {alive}"
    rollouts = next(tmp_path.rglob("rollouts"))
    assert theirs and not [p.name for p in theirs if p.exists()]  # a later snapshot, whose worker the kill
    # came before, is the resume's to remove (below)
    from zoo.runs import layout

    (rollouts / ".snapshot-1000.zip").write_bytes(b"left by a kill")  # as a kill -9 of both would
    layout.clean_temporaries(rollouts.parent)
    assert not list(rollouts.glob(".snapshot-*"))


def test_a_recording_worker_takes_the_death_signal_once_and_cleans_up_in_peace() -> None:
    """The kernel sends the parent-death signal again each time the worker is handed to another of
    training's dying threads: the first starts the clean-up, and later ones must not cut it short."""
    from zoo.see import record_worker

    previous = signal.getsignal(signal.SIGTERM)
    try:
        with pytest.raises(SystemExit):
            record_worker._terminate(signal.SIGTERM, None)
        assert signal.getsignal(signal.SIGTERM) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGTERM, previous)
