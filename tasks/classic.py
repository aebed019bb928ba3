"""Cart-pole family: Gymnasium CartPole-v1 and the MuJoCo inverted pendulum."""

from functools import partial

from tasks import _gym
from tasks.registry import Task, register

register(Task(
    name="cartpole", family="cart-pole", env_id="CartPole-v1", default_algo="ppo",
    builder=partial(_gym.make, "CartPole-v1"),
    description="balance a pole on a cart (discrete push left/right), 500 steps",
))
register(Task(
    name="inverted-pendulum", family="cart-pole", env_id="InvertedPendulum-v5", default_algo="ppo",
    builder=partial(_gym.make, "InvertedPendulum-v5"),
    description="MuJoCo cart-pole with a continuous force, 1000 steps",
))
