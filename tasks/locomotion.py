"""Robot locomotion on Gymnasium MuJoCo v5 (reward terms reported in ``info``)."""

from functools import partial

from tasks import _gym
from tasks.registry import Task, register

for name, env_id, what in [
    ("half-cheetah", "HalfCheetah-v5", "planar cheetah, run forward"),
    ("hopper", "Hopper-v5", "one-legged hopper, hop forward without falling"),
    ("walker", "Walker2d-v5", "planar biped, walk forward without falling"),
    ("ant", "Ant-v5", "quadruped, walk forward"),
    ("humanoid", "Humanoid-v5", "3D humanoid, walk forward without falling"),
]:
    register(Task(name=name, family="locomotion", env_id=env_id, default_algo="sac",
                  builder=partial(_gym.make, env_id), description=what))
