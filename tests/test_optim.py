"""zoo.learners.sb3.optim: SB3's optimisers without torch._dynamo, the same arithmetic and saved state."""

from __future__ import annotations

import subprocess
import sys
import textwrap

import pytest
import torch

from zoo.learners.sb3.optim import eager_class


def _fit(opt_cls: type, steps: int = 5) -> tuple[torch.nn.Module, torch.optim.Optimizer]:
    torch.manual_seed(0)
    net = torch.nn.Sequential(torch.nn.Linear(4, 8), torch.nn.Tanh(), torch.nn.Linear(8, 2))
    opt = opt_cls(net.parameters(), lr=1e-2)
    x, y = torch.randn(32, 4), torch.randn(32, 2)
    for _ in range(steps):
        opt.zero_grad()
        torch.nn.functional.mse_loss(net(x), y).backward()
        opt.step()
    return net, opt


@pytest.mark.parametrize("cls", [torch.optim.Adam, torch.optim.RMSprop])
def test_the_eager_optimiser_steps_bit_for_bit_and_saves_the_stock_format(cls):
    eager = eager_class(cls)
    assert eager is not None and issubclass(eager, cls)
    stock_net, stock_opt = _fit(cls)
    net, opt = _fit(eager)
    for a, b in zip(stock_net.parameters(), net.parameters()):
        assert torch.equal(a, b)
    key = "exp_avg_sq" if cls is torch.optim.Adam else "square_avg"
    fresh = cls(net.parameters(), lr=1e-2)
    fresh.load_state_dict(opt.state_dict())  # what plain SB3 does with a saved model.zip
    assert torch.equal(fresh.state_dict()["state"][0][key], stock_opt.state_dict()["state"][0][key])


def test_an_sb3_run_trains_and_saves_without_importing_torch_dynamo(tmp_path):
    """The second it saves is only real if nothing else imports the compiler: checked in a fresh process."""
    script = textwrap.dedent(f"""
        import sys
        from zoo.cli import main
        assert main(["train", "cartpole", "--steps", "512", "--seed", "0", "--runs-dir", r"{tmp_path}",
                     "--quiet"]) == 0
        from stable_baselines3 import PPO
        import glob
        PPO.load(glob.glob(r"{tmp_path}/cartpole/*/*/model.zip")[0])  # plain SB3 reads what the suite saved
        print("dynamo imported:", "torch._dynamo" in sys.modules)
    """)
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert "dynamo imported: False" in out.stdout


@pytest.mark.parametrize("name", ["ppo", "a2c", "trpo", "dqn", "qrdqn", "sac", "td3", "ddpg", "tqc", "crossq"])
def test_every_sb3_algorithm_gets_eager_optimisers_and_still_learns_a_step(name):
    """Each algorithm keeps its optimisers under other attribute names: all that SB3 saves are swapped."""
    import gymnasium as gym
    from stable_baselines3.common.save_util import recursive_getattr

    from zoo.config.algos import get_algo
    from zoo.learners.sb3.optim import eager, without_compiler_hooks

    algo = get_algo(name)
    env = gym.make("CartPole-v1" if name in ("ppo", "a2c", "trpo", "dqn", "qrdqn") else "Pendulum-v1")
    without_compiler_hooks()
    kwargs = {"n_steps": 64} if not algo.off_policy else {"learning_starts": 32, "buffer_size": 1_000}
    model = algo.load_class("sb3")("MlpPolicy", env, seed=0, device="cpu", policy_kwargs={"net_arch": [32, 32]},
                                   **kwargs)
    eager(model)
    optimisers = [n for n in model._get_torch_save_params()[0] if n.endswith("optimizer")]
    assert optimisers
    for attr in optimisers:
        assert type(recursive_getattr(model, attr)).__name__.startswith("Eager"), attr
    model.learn(64)  # steps, zero_grad and updates through the swapped methods
