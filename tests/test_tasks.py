"""One test sweeps every registered task on the real simulator (dm_control's suite_test style)."""

from __future__ import annotations

import itertools
import os
import subprocess
import sys
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import tasks
from tasks.hands import manipulate_env_id
from tests.conftest import ROOT

ALL = [t.name for t in tasks.all_tasks()]
EXPECTED = {
    "cartpole", "cartpole-swingup", "inverted-pendulum", "half-cheetah", "hopper", "walker", "ant",
    "humanoid", "walker-walk", "cheetah-run", "hand-reach", "hand-manipulate", "hand-block", "hand-egg",
    "hand-pen", "adroit-door",
    "adroit-hammer", "adroit-pen", "adroit-relocate", "fetch-reach", "fetch-push", "fetch-slide",
    "fetch-pick-place", "pong", "breakout", "mine-field", "grid-2x2", "chain", "maze", "coin-loop",
}


def test_registry_holds_every_task_once() -> None:
    assert set(ALL) == EXPECTED and len(ALL) == len(set(ALL))


def _finite(obs) -> bool:
    if isinstance(obs, dict):
        return all(_finite(v) for v in obs.values())
    return bool(np.all(np.isfinite(obs)))


@pytest.mark.parametrize("name", ALL)
def test_every_task_builds_resets_and_steps(name: str) -> None:
    task = tasks.get(name)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        env = task.make()
    obs, info = env.reset(seed=0)
    env.action_space.seed(0)
    assert env.observation_space.contains(obs), f"{name}: reset observation outside its space"
    for _ in range(5):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert env.observation_space.contains(obs), f"{name}: observation outside its space"
        assert _finite(obs), f"{name}: non-finite observation"
        assert np.isfinite(reward), f"{name}: non-finite reward {reward}"
        if task.success:
            assert "is_success" in info, f"{name} claims a success signal but info has none"
        if terminated or truncated:
            obs, info = env.reset()
    if task.goal_conditioned:
        assert isinstance(env.observation_space, gym.spaces.Dict)
        assert {"achieved_goal", "desired_goal"} <= set(env.observation_space.spaces)
        assert hasattr(env, "compute_reward")  # on the env itself, as HER and SB3's checker call it
    # The ecosystem's own checkers. Their warnings are opinions about the real envs, not failures:
    # Gymnasium's is written for unwrapped envs and says so, and MuJoCo's observation spaces are
    # unbounded (infinite Box limits) by design.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        gym_check_env(env, skip_render_check=True)  # reset/step determinism, spec re-creation
        sb3_check_env(env, warn=False)  # includes compute_reward on single and batched goals
    env.close()


def _wrapper_names(env: gym.Env) -> list[str]:
    names, layer = [], env
    while isinstance(layer, gym.Wrapper):
        names.append(type(layer).__name__)
        layer = layer.env
    return names


def test_atari_uses_no_double_frame_skip() -> None:
    env = tasks.get("pong").make()
    ale_env = env.unwrapped
    assert ale_env._frameskip == 4  # ALE v5 repeats each action 4 frames itself
    names = _wrapper_names(env)
    assert not {"MaxAndSkipEnv", "MaxAndSkip"} & set(names), names  # SB3's skip, or the suite's re-creatable one
    assert env.observation_space.shape == (84, 84, 1)
    env.close()


def test_atari_noframeskip_v4_protocol_is_sb3s_atari_wrapper() -> None:
    """The published numbers' protocol: single frames, no sticky actions, SB3's max-pooled skip of
    4 between the no-op starts and the life-loss episodes (AtariWrapper's order)."""
    env = tasks.get("breakout").make(protocol="noframeskip-v4")
    kwargs = env.unwrapped.spec.kwargs
    assert kwargs["frameskip"] == 1 and kwargs["repeat_action_probability"] == 0.0
    names = _wrapper_names(env)
    assert names.index("EpisodicLife") < names.index("MaxAndSkip") < names.index("NoopReset"), names
    env.reset(seed=3)
    frame = env.unwrapped.ale.getEpisodeFrameNumber()
    env.step(0)
    assert env.unwrapped.ale.getEpisodeFrameNumber() - frame == 4  # one agent step, 4 emulator frames
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        gym_check_env(env, skip_render_check=True)  # the spec re-creates the same chain
    env.close()
    assert "MaxAndSkip" not in _wrapper_names(tasks.get("breakout").make())  # v5, the default, skips itself
    with pytest.raises(tasks.TaskError, match="protocol must be one of v5, noframeskip-v4, got 'v4'"):
        tasks.get("pong").make(protocol="v4")


def test_every_hand_manipulate_variant_is_a_real_env_id() -> None:
    from tasks import _gym  # registers gymnasium_robotics

    _gym.make("HandReach-v3").close()
    targets = {"block": ["rotate-z", "rotate-parallel", "rotate-xyz", "full"],
               "egg": ["rotate-xyz", "full"], "pen": ["rotate-xyz", "full"]}
    for obj, names in targets.items():
        for target, dense, touch in itertools.product(names, [False, True], ["none", "boolean", "continuous"]):
            env_id = manipulate_env_id(obj, target, dense, touch)
            assert env_id in gym.registry, env_id


def test_task_options_build_the_variant() -> None:
    env = tasks.get("hand-manipulate").make(object="egg", target="full", dense=True)
    assert env.spec.id == "HandManipulateEggDense-v1"
    env.close()
    env = tasks.get("fetch-push").make(dense=True)
    assert env.spec.id == "FetchPushDense-v4"
    env.close()


def test_dm_control_action_repeat_holds_each_action_and_sums_the_rewards() -> None:
    """action_repeat=2 gives every second observation of the plain env, the sum of each pair of
    rewards, and 500-decision episodes where the plain env has 1,000 steps."""
    plain, repeated = tasks.get("walker-walk").make(), tasks.get("walker-walk").make(action_repeat=2)
    assert np.array_equal(plain.reset(seed=3)[0], repeated.reset(seed=3)[0])
    action, decisions, truncated = np.full(6, 0.3, np.float32), 0, False
    while not truncated:
        _, first, *_ = plain.step(action)
        obs, second, *_ = plain.step(action)
        held, reward, _, truncated, _ = repeated.step(action)
        decisions += 1
        assert np.allclose(held, obs) and reward == pytest.approx(first + second)
    assert decisions == 500
    plain.close()
    repeated.close()


def test_goal_kinds_name_what_each_episode_asks_for() -> None:
    """hand-reach names the finger its goal brings to the thumb (or the rest pose), and
    fetch-pick-place where its target is; both as the goals themselves say."""
    reach = tasks.get("hand-reach").make()
    seen = set()
    for seed in range(80):
        obs, info = reach.reset(seed=seed)
        moved = np.linalg.norm((obs["desired_goal"] - reach.unwrapped.initial_goal).reshape(5, 3), axis=1) > 1e-6
        assert moved[4] == (info["goal_kind"] != "rest pose") and moved[:4].sum() == moved[4]
        seen.add(info["goal_kind"])
        assert reach.step(reach.action_space.sample())[4]["goal_kind"] == info["goal_kind"]
    assert seen == {"thumb+index", "thumb+middle", "thumb+ring", "thumb+little", "rest pose"}
    reach.close()
    lift, seen = tasks.get("fetch-pick-place").make(), set()
    for seed in range(60):
        obs, info = lift.reset(seed=seed)
        height = obs["desired_goal"][2] - lift.unwrapped.height_offset
        assert (info["goal_kind"] == "on the table") == (height < 1e-6)
        seen.add(info["goal_kind"])
    assert seen == {"on the table", "air 0-15 cm", "air 15-30 cm", "air 30-45 cm"}
    lift.close()
    assert "goal_kind" not in tasks.get("fetch-push").make().reset(seed=0)[1]


def test_lift_reward_pays_for_height_and_her_relabels_it() -> None:
    """fetch-pick-place's lift_reward: the step reward is the sparse reward minus the weight per
    metre of height between block and target, and compute_reward on the outer env (what HER
    calls) gives the same for the same goals."""
    plain, lifted = tasks.get("fetch-pick-place").make(), tasks.get("fetch-pick-place").make(lift_reward=2.0)
    plain.reset(seed=1)
    obs, _ = lifted.reset(seed=1)
    action = np.array([0.0, 0.0, 1.0, 0.0], np.float32)
    sparse, obs, reward = plain.step(action)[1], *lifted.step(action)[:2]
    gap = abs(obs["achieved_goal"][2] - obs["desired_goal"][2])
    assert gap > 0.05 and reward == pytest.approx(sparse - 2.0 * gap)
    relabelled = lifted.compute_reward(obs["achieved_goal"][None], obs["desired_goal"][None], [{}])
    assert relabelled[0] == pytest.approx(reward)
    plain.close()
    lifted.close()


def test_fetch_distance_and_lift_terms_add_up_and_her_sees_both() -> None:
    """fetch-pick-place with both terms: the sparse reward minus w per metre to the target minus v
    per metre of height to it, on the step and in compute_reward (what HER relabels with) alike."""
    plain = tasks.get("fetch-pick-place").make()
    both = tasks.get("fetch-pick-place").make(distance_reward=3.0, lift_reward=2.0)
    plain.reset(seed=4)
    obs, _ = both.reset(seed=4)
    action = np.array([0.0, 0.0, 1.0, 0.0], np.float32)
    sparse, obs, reward = plain.step(action)[1], *both.step(action)[:2]
    gap = obs["achieved_goal"] - obs["desired_goal"]
    assert np.linalg.norm(gap) > 0.05 and abs(gap[2]) > 0.01
    assert reward == pytest.approx(sparse - 3.0 * np.linalg.norm(gap) - 2.0 * abs(gap[2]))
    relabelled = both.compute_reward(obs["achieved_goal"][None], obs["desired_goal"][None], [{}])
    assert relabelled[0] == pytest.approx(reward)
    plain.close()
    both.close()


def test_grasp_start_begins_with_the_block_held_and_the_grip_carries_it() -> None:
    """fetch-pick-place's grasp_start: the block starts between the fingers, off the table, and a
    lift with the gripper closed carries it up (a grasp, not a block placed in the air to fall);
    with the default 0 the block starts on the table. Goals are the env's own."""
    held, plain = (tasks.get("fetch-pick-place").make(grasp_start=share) for share in (1.0, 0.0))
    table = held.unwrapped.height_offset
    obs, _ = held.reset(seed=2)
    start = obs["observation"][3:6]
    assert np.linalg.norm(obs["observation"][6:9]) < 0.01 and start[2] - table > 0.05  # in hand, in the air
    assert obs["desired_goal"] == pytest.approx(plain.reset(seed=2)[0]["desired_goal"])
    assert plain.unwrapped._utils.get_site_xpos(plain.unwrapped.model, plain.unwrapped.data,
                                                "object0")[2] == pytest.approx(table, abs=1e-3)
    for _ in range(10):
        obs = held.step(np.array([0.0, 0.0, 1.0, -1.0], np.float32))[0]
    assert obs["observation"][5] - start[2] > 0.1 and np.linalg.norm(obs["observation"][6:9]) < 0.02
    held.close()
    plain.close()


def test_hand_reach_distance_reward_pays_for_every_centimetre() -> None:
    env = tasks.get("hand-reach").make(distance_reward=10.0)
    env.reset(seed=2)
    obs, reward, *_ = env.step(env.action_space.sample())
    gap = np.linalg.norm(obs["achieved_goal"] - obs["desired_goal"])
    assert gap > 0.01 and reward == pytest.approx(-1.0 - 10.0 * gap)
    assert env.compute_reward(obs["achieved_goal"][None], obs["desired_goal"][None], [{}])[0] == pytest.approx(reward)
    env.close()


def test_hand_manipulate_distance_reward_is_sparse_plus_weight_times_dense() -> None:
    """hand-manipulate's distance_reward w: the sparse reward plus w times the env's own dense reward
    (minus the radians to the target rotation), the same when HER recomputes it for other goals."""
    hand = tasks.get("hand-manipulate")
    shaped, sparse, dense = hand.make(distance_reward=0.5), hand.make(), hand.make(dense=True)
    for env in (shaped, sparse, dense):
        env.reset(seed=1)
    action = shaped.action_space.sample()
    obs, reward, *_ = shaped.step(action)
    sparse_reward, dense_reward = sparse.step(action)[1], dense.step(action)[1]
    assert sparse_reward == -1.0 and dense_reward < -0.1
    assert reward == pytest.approx(sparse_reward + 0.5 * dense_reward)
    relabelled = shaped.compute_reward(np.stack([obs["achieved_goal"]] * 2),
                                       np.stack([obs["desired_goal"], obs["achieved_goal"]]), [{}, {}])
    assert relabelled[0] == pytest.approx(reward) and relabelled[1] == pytest.approx(0.0, abs=1e-6)
    for env in (shaped, sparse, dense):
        env.close()


def test_unknown_task_and_option_suggest_the_nearest() -> None:
    with pytest.raises(tasks.TaskError, match="did you mean: hand-manipulate"):
        tasks.get("hand-manipulat")
    with pytest.raises(tasks.TaskError, match="has no option 'dens'.*did you mean: dense"):
        tasks.get("fetch-reach").make(dens=True)
    with pytest.raises(tasks.TaskError, match="target for the egg must be one of rotate-xyz, full"):
        tasks.get("hand-manipulate").make(object="egg")


def test_the_adroit_reward_notice_shows_for_adroit_tasks_only() -> None:
    """Gymnasium-Robotics prints a notice about its Adroit dense rewards on import; a Fetch or
    Shadow-hand run does not show it, an Adroit run does, once."""
    code = ("import sys, tasks\n"
            "tasks.get('fetch-reach').make().close(); tasks.get('hand-reach').make().close()\n"
            "print('ADROIT NEXT', file=sys.stderr, flush=True)\n"
            "tasks.get('adroit-door').make().close(); tasks.get('adroit-pen').make().close()\n")
    result = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120,
                            env={**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")})
    assert result.returncode == 0, result.stderr[-2000:]
    before, _, after = result.stderr.partition("ADROIT NEXT")
    assert "AdroitHandDoorDense" not in before, before
    assert after.count("AdroitHandDoorDense") == 1, after


@pytest.mark.parametrize("name", ["fetch-pick-place", "hand-manipulate", "hand-reach"])
def test_indexed_joint_reads_give_the_library_s_own_observations(name: str) -> None:
    """tasks._joint_reads: the task's env, reading its joints through addresses found once, gives
    the observations of the same env made by Gymnasium-Robotics alone, bit for bit, across resets."""
    from tasks._joint_reads import _IndexedUtils

    env = tasks.get(name).make()
    base = env.unwrapped
    assert isinstance(base._utils, _IndexedUtils) and base._utils.qpos is not None
    own = gym.make(env.spec.id if env.spec else base.spec.id).unwrapped
    assert not isinstance(own._utils, _IndexedUtils)
    rng = np.random.default_rng(0)
    for seed in (1, 2):
        pairs = [(base.reset(seed=seed)[0], own.reset(seed=seed)[0])]
        for _ in range(25):
            action = rng.uniform(-1, 1, base.action_space.shape).astype(np.float32)
            pairs.append((base.step(action)[0], own.step(action)[0]))
        for ours, theirs in pairs:
            assert all(np.array_equal(ours[k], theirs[k]) for k in theirs)
    # another model or name list than the one indexed goes through the library's own reads
    other = base._utils.robot_get_obs(own.model, own.data, own._model_names.joint_names)
    assert all(np.array_equal(a, b) for a, b in zip(other, own._utils.robot_get_obs(
        own.model, own.data, own._model_names.joint_names)))
    env.close()
    own.close()


@pytest.mark.parametrize(("name", "options"), [("hand-pen", {}), ("hand-manipulate", {"object": "pen", "target": "full"})])
def test_the_pen_s_rewards_for_a_batch_of_goals_are_each_goal_s_own(name: str, options: dict) -> None:
    """HER relabels batches of goals: the pen's batched rewards and success equal one goal at a time
    (tasks.hands._batched_pen_distance; Gymnasium-Robotics 1.4.2 raises for 2 goals, errs for more)."""
    env = tasks.get(name).make(**options, distance_reward=1.0)
    base = env.unwrapped
    achieved = np.stack([env.reset(seed=i)[0]["achieved_goal"] for i in range(8)])
    desired = np.stack([env.reset(seed=100 + i)[0]["desired_goal"] for i in range(8)])
    achieved[:4, 3:] = desired[:4, 3:]  # four goals met in orientation, so success varies in the batch
    library = type(base)._goal_distance
    with pytest.raises(IndexError):  # the bug worked around; when this fails, the library has fixed it
        library(base, achieved[:2], desired[:2])
    one_by_one = np.array([library(base, a, d) for a, d in zip(achieved, desired, strict=True)])
    assert np.allclose(np.array(base._goal_distance(achieved, desired)).T, one_by_one)
    rewards = env.compute_reward(achieved, desired, [{}] * 8)
    assert np.allclose(rewards, [env.compute_reward(a, d, {}) for a, d in zip(achieved, desired, strict=True)])
    assert set(base._is_success(achieved, desired)) == {0.0, 1.0}
    env.close()
