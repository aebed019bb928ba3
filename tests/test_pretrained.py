"""The shipped trained policies (policies/, zoo.deploy.pretrained): each reaches its manifest's number on
fresh episodes no record, manifest or zoo eval used; files match their hashes; a changed or hostile
file is refused in one line and runs no code; zoo video films what it says; fine-tuning starts from
the shipped weights."""

from __future__ import annotations

import csv
import pickle
import re
import shutil
import zipfile
from pathlib import Path

import pytest

import tasks
from tests.conftest import ZooCli, assert_one_line_error
from tests.test_safe_loading import Payload
from zoo.config import records
from zoo.core.errors import ZooError
from zoo.deploy import export, pretrained
from zoo.deploy.runtime import OnnxPolicy, evaluate_onnx
from zoo.learners.sb3.envs import make_vec_env
from zoo.learners.sb3.evaluate import load_model
from zoo.runs import layout
from zoo.train import evaluate_run

SHIPPED = pretrained.available()
EPISODES = 20  # per re-evaluation; fewer where episodes are 1,000 steps or more (pixel tasks: thousands),
LONG_EPISODES = 5  # so that each policy's check stays within about 5,000 steps; the noise allowed grows to match
LONG = {"pixels", "locomotion", "cartpole-swingup"}  # families, and the one 1,000-step cart-pole task
# the pixel policies are re-evaluated through the policy.onnx they ship: SB3's predict of the CNN at
# batch 1 took 5-8 ms a step here, onnxruntime 0.8-1.1 ms, the emulator about 2 (2-core AMD EPYC, busy);
# their model.zip is held to acting as that file does on real observations (the test after)
PIXELS = [p for p in SHIPPED if tasks.get(p.manifest["task"]).family == "pixels"]


def test_policies_ship_within_the_size_budget_with_records_of_their_configs() -> None:
    assert SHIPPED, "no trained policy ships"
    assert sum(p.size() for p in SHIPPED) <= pretrained.BUDGET_BYTES
    wanted = set(pretrained.wanted())
    for policy in SHIPPED:
        m = policy.manifest
        assert (m["task"], m["algo"], policy.variant) in wanted, f"{policy.name} ships without a record that shows learning"
        record = records.read(m["task"], m["algo"], records.RECORDS_DIR / (policy.variant or ""))
        assert m["record"] == f"hyperparams/records/{policy.variant + '/' if policy.variant else ''}" \
            f"{m['task']}.{m['algo']}.yml", policy.name
        assert m["config_sha"] == record["config_sha"], f"{policy.name}: its record's config changed since"
        assert policy.folder.name == pretrained.folder_name(m["task"], m["algo"], policy.variant)
        trained = layout.resolved(layout.load_run(policy.folder).hyperparams)
        assert records.measured(record, trained), f"{policy.name} trained other settings than its record"
        assert m["seed"] == pretrained.median_seed(record) == m["record_median_seed"], policy.name
        assert set(m["files"]) <= set(pretrained.FILES) and {"policy.onnx", layout.MODEL} <= set(m["files"])


@pytest.mark.parametrize("policy", SHIPPED, ids=lambda p: p.name)
def test_shipped_policy_reaches_its_manifest_on_other_fresh_episodes(policy: pretrained.Policy) -> None:
    pretrained.verify(policy.folder, policy.manifest)
    task = tasks.get(policy.manifest["task"])
    episodes = LONG_EPISODES if {task.family, task.name} & LONG else EPISODES
    seed = policy.manifest["seed"] + pretrained.CHECK_SEED
    result = evaluate_onnx(policy.folder, policy.folder / "policy.onnx", episodes, seed) if task.family == "pixels" \
        else evaluate_run(policy.folder, episodes, seed=seed)
    fresh, noise = policy.fresh, pretrained.noise(policy.manifest, episodes)
    assert result.mean >= fresh["mean_return"] - noise["mean_return"], (result.line(), fresh, noise)
    if fresh.get("success_rate") is not None:
        assert result.success_rate >= fresh["success_rate"] - noise["success_rate"], (result.line(), fresh, noise)


@pytest.mark.parametrize("policy", PIXELS, ids=lambda p: p.name)
def test_a_pixel_policys_model_acts_as_its_onnx_file_on_real_observations(policy: pretrained.Policy) -> None:
    spec = layout.load_run(policy.folder)
    env = make_vec_env(tasks.get(spec.task), spec.deep, policy.manifest["seed"] + pretrained.CHECK_SEED, n_envs=1,
                       training=False)
    onnx, seen = OnnxPolicy(policy.folder / "policy.onnx"), []
    try:
        model, obs = load_model(spec, env), env.reset()
        for _ in range(200):  # about a rally of Pong, several lives of Breakout
            seen.append(obs)
            obs, *_ = env.step(onnx.predict(obs)[0])
    finally:
        env.close()
    assert export.parity(model, policy.folder / "policy.onnx", seen) == 0.0


def _copy(tmp_path: Path, name: str = "cartpole.ppo") -> tuple[Path, Path]:
    folder = tmp_path / "policies"
    shutil.copytree(pretrained.POLICIES_DIR / name, folder / name)
    return folder, folder / name


def test_changed_policy_file_is_refused_in_one_line(tmp_path: Path, zoo_cli: ZooCli) -> None:
    folder, policy = _copy(tmp_path)
    blob = bytearray((policy / layout.MODEL).read_bytes())
    blob[len(blob) // 2] ^= 0xFF
    (policy / layout.MODEL).write_bytes(bytes(blob))
    env = {pretrained.POLICIES_DIR_ENV: str(folder)}
    assert_one_line_error(zoo_cli("eval", "--pretrained", "cartpole", cwd=tmp_path, env=env),
                          "does not match its manifest's SHA-256")
    (policy / layout.MODEL).unlink()
    assert_one_line_error(zoo_cli("eval", "--pretrained", "cartpole", cwd=tmp_path, env=env), "missing")


def test_hostile_policy_with_matching_hashes_runs_no_code(tmp_path: Path, zoo_cli: ZooCli) -> None:
    """A policy folder whose manifest was rewritten to match a pickle payload: hashes pass, the
    loader still reads weights as data only and refuses."""
    folder, policy = _copy(tmp_path)
    marker = tmp_path / "owned"
    model = policy / layout.MODEL
    with zipfile.ZipFile(model) as old:
        entries = {n: old.read(n) for n in old.namelist()}
    entries["policy.pth"] = pickle.dumps(Payload(marker))
    with zipfile.ZipFile(model, "w") as new:
        for n, blob in entries.items():
            new.writestr(n, blob)
    manifest = (policy / pretrained.MANIFEST).read_text()
    old_entry = re.search(r"model\.zip:\n    bytes: \d+\n    sha256: \w+", manifest).group(0)
    manifest = manifest.replace(old_entry, f"model.zip:\n    bytes: {model.stat().st_size}\n"
                                           f"    sha256: {pretrained.sha256(model)}")
    (policy / pretrained.MANIFEST).write_text(manifest)
    result = zoo_cli("eval", "--pretrained", "cartpole", cwd=tmp_path, env={pretrained.POLICIES_DIR_ENV: str(folder)})
    assert_one_line_error(result, "model.zip")
    assert not marker.exists(), "loading a shipped policy ran code from its file"


def test_manifest_naming_other_files_and_wrong_names_are_one_line(tmp_path: Path, zoo_cli: ZooCli) -> None:
    folder, policy = _copy(tmp_path)
    text = (policy / pretrained.MANIFEST).read_text()
    (policy / pretrained.MANIFEST).write_text(text.replace("files:\n", "files:\n  evil.pkl:\n    bytes: 1\n    sha256: x\n"))
    env = {pretrained.POLICIES_DIR_ENV: str(folder)}
    assert_one_line_error(zoo_cli("eval", "--pretrained", "cartpole", cwd=tmp_path, env=env), "not a policy file")
    assert_one_line_error(zoo_cli("eval", "--pretrained", "cartpol", cwd=tmp_path), "did you mean")
    assert_one_line_error(zoo_cli("eval", "--pretrained", "cartpole/sac", cwd=tmp_path), "no trained sac policy")
    assert_one_line_error(zoo_cli("policies", env={pretrained.POLICIES_DIR_ENV: str(tmp_path / "none")}),
                          "no such folder")


def test_zoo_policies_lists_every_shipped_policy_and_what_is_missing(zoo_cli: ZooCli) -> None:
    result = zoo_cli("policies")
    assert result.returncode == 0, result.stderr
    for policy in SHIPPED:
        assert policy.name in result.stdout
    for name in pretrained.missing():
        assert name in result.stdout.split("not shipped yet")[1]


def test_a_variant_folders_policy_is_named_by_its_variant_after_the_shipped_configs(zoo_cli: ZooCli) -> None:
    """adroit-door ships two policies: the shipped config's (from scratch) and the expert-demonstrations
    variant's (``hyperparams/demos/expert``); ``TASK`` and ``TASK/ALGO`` name the first, the variant's is
    ``TASK/ALGO/VARIANT``; adroit-hammer, with none from scratch, is its variant's under every name."""
    assert pretrained.find("adroit-door").variant is None
    assert pretrained.find("adroit-door/sac").variant is None
    expert = pretrained.find("adroit-door/sac/demos-expert")
    assert expert.variant == "demos/expert" and expert.folder.name == "adroit-door.sac.demos-expert"
    assert pretrained.find("adroit-hammer").name == "adroit-hammer/sac/demos-expert"
    assert pretrained.find("adroit-door/sac/demos-human").variant == "demos/human"
    with pytest.raises(ZooError, match="adroit-door has: adroit-door/sac, adroit-door/sac/demos-expert, "
                                       "adroit-door/sac/demos-human"):
        pretrained.find("adroit-door/sac/demos-mine")
    result = zoo_cli("eval", "--pretrained", "adroit-hammer/sac/demos-expert", "--episodes", "2")
    assert result.returncode == 0, result.stderr[-2000:]
    assert "success" in result.stdout


def test_video_of_a_shipped_policy_decodes_to_its_frames(tmp_path: Path, zoo_cli: ZooCli) -> None:
    imageio = pytest.importorskip("imageio.v3", reason="the video extra is part of make install")
    out = tmp_path / "reach.mp4"
    result = zoo_cli("video", "--pretrained", "fetch-reach", "--episodes", "2", "--size", "160x120",
                     "--out", str(out), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    frames = int(re.search(r"(\d+) frames", result.stdout).group(1))
    assert frames == 2 * 50  # two whole fetch-reach episodes, one frame per step
    decoded = list(imageio.imiter(out))
    assert len(decoded) == frames and decoded[0].shape == (120, 160, 3)


def test_a_clip_of_a_fast_task_keeps_real_time_and_ends_after_its_seconds(tmp_path: Path, zoo_cli: ZooCli) -> None:
    """cartpole draws 50 frames a second: a clip keeps every second one (at most 25 a second), and
    --seconds 1 ends it after 50 steps, inside the first episode (a solved one lasts 500)."""
    imageio = pytest.importorskip("imageio.v3", reason="the video extra is part of make install")
    out = tmp_path / "cartpole.webp"
    result = zoo_cli("video", "--pretrained", "cartpole", "--seconds", "1", "--out", str(out), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "25 frames at 25 fps" in result.stdout and "0 whole episode(s)" in result.stdout
    assert len(list(imageio.imiter(out))) <= 25  # WebP keeps a repeated frame once, with the two durations
    from PIL import Image

    durations = []
    with Image.open(out) as clip:
        for frame in range(clip.n_frames):
            clip.seek(frame)
            clip.load()
            durations.append(clip.info["duration"])
    assert sum(durations) == 1000 and all(d % 40 == 0 for d in durations), durations  # 25 frames of 40 ms
    assert_one_line_error(zoo_cli("video", "--pretrained", "cartpole", "--out", str(tmp_path / "c.avi"),
                                  cwd=tmp_path), ".webp or .gif")
    assert not (tmp_path / "c.avi").exists()


def test_fine_tuning_starts_from_the_shipped_weights(tmp_path: Path, zoo_cli: ZooCli) -> None:
    """2,048 steps from scratch are far from solving cartpole; from the shipped weights the run is
    solved at its first evaluation."""
    result = zoo_cli("train", "cartpole", "--init-from-pretrained", "--steps", "2048", "--set", "eval_freq=2048",
                     "--runs-dir", str(tmp_path), "--quiet", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    final = float(re.search(r"final: return ([\d.]+)", result.stdout).group(1))
    assert final >= 475
    run = Path(result.stdout.strip().splitlines()[-1])
    assert_one_line_error(zoo_cli("train", "inverted-pendulum", "--init-from", str(run), "--steps", "2048",
                                  "--runs-dir", str(tmp_path), cwd=tmp_path), "a cartpole ppo run")


def test_fine_tuning_an_sbx_policy_shipped_without_optimiser_states(tmp_path: Path, zoo_cli: ZooCli) -> None:
    """hand-reach ships its networks and critics without Adam's moments or target networks
    (zoo.runs.weights.compact_jax): training starts from them, Adam afresh and targets equal to the
    critics, and the hand still reaches (untrained, it reaches none of its goals)."""
    manifest = pretrained.find("hand-reach").manifest
    assert "train_states" in manifest, "hand-reach ships its full train states: the compact model is untested"
    result = zoo_cli("train", "hand-reach", "--init-from-pretrained", "--steps", "2000", "--set", "eval_freq=1000",
                     "--set", "eval_episodes=10", "--runs-dir", str(tmp_path), "--quiet", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    run = Path(result.stdout.strip().splitlines()[-1])
    with (run / layout.EVALUATIONS).open() as fh:
        successes = [float(row["success_rate"]) for row in csv.DictReader(fh)]
    assert successes[0] >= 0.7, successes  # at 1,000 steps, before any update: the shipped actor itself
    assert successes[-1] >= 0.5, successes  # after 250 updates from the restored critics


def test_fine_tuning_a_cnn_policy_shipped_without_its_optimiser_states(tmp_path: Path, zoo_cli: ZooCli) -> None:
    """breakout's CNN ships without Adam's moments (zoo.runs.weights.compact_torch: 13.5 MB of a
    20 MB model): training starts from its networks with Adam afresh, and still plays (an untrained
    policy scores about 1 a game)."""
    manifest = pretrained.find("breakout").manifest
    assert "train_states" in manifest, "breakout ships its optimiser states: the compact torch model is untested"
    result = zoo_cli("train", "breakout", "--init-from-pretrained", "--steps", "512", "--set", "n_envs=2",
                     "--set", "eval_freq=512", "--set", "eval_episodes=1", "--runs-dir", str(tmp_path), "--quiet",
                     cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    run = Path(result.stdout.strip().splitlines()[-1])
    with (run / layout.EVALUATIONS).open() as fh:
        returns = [float(row["mean_return"]) for row in csv.DictReader(fh)]
    assert returns[-1] >= 5, returns
