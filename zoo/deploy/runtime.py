"""An exported ONNX policy run with onnxruntime alone: as a policy ``evaluate_policy`` drives, and
``zoo eval RUN --onnx FILE`` on the fresh episodes ``zoo eval RUN`` plays."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

import tasks
from zoo.core.errors import ZooError
from zoo.learners.sb3.envs import make_vec_env
from zoo.learners.sb3.evaluate import evaluate
from zoo.runs import layout


class OnnxPolicy:
    """An exported file as a policy ``evaluate_policy`` can drive (``predict``), onnxruntime only."""

    def __init__(self, path: Path) -> None:
        import onnxruntime as ort

        try:
            self.session = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
        except Exception as exc:  # onnxruntime raises its own Fail/InvalidProtobuf types
            raise ZooError(f"{path} could not be opened as an ONNX model ({type(exc).__name__}); "
                           f"export it again with zoo export RUN") from None
        self.inputs = {i.name: i.type for i in self.session.get_inputs()}

    def predict(self, observation: Any, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, None]:
        if isinstance(observation, dict):
            feeds = {k: np.asarray(observation[k], dtype=np.float32) for k in self.inputs}
        else:
            obs = np.asarray(observation)
            feeds = {"obs": obs if self.inputs["obs"] == "tensor(uint8)" else obs.astype(np.float32)}
        return self.session.run(["action"], feeds)[0], None


def evaluate_onnx(run: Path, path: Path, episodes: int, seed: int | None = None):
    """``zoo eval RUN --onnx FILE``: the exported file in the run's real env, on the fresh episodes
    ``zoo eval RUN`` plays; the env gives raw observations (normalisation is inside the file)."""
    if not path.is_file():
        raise ZooError(f"--onnx {path} does not exist; make it with: zoo export {run}")
    spec = layout.load_run(run)
    policy = OnnxPolicy(path)
    raw = spec.deep.model_copy(update={"normalize": False})
    fresh = seed if seed is not None else spec.seed + layout.FRESH_SEED
    env = make_vec_env(tasks.get(spec.task), raw, fresh, n_envs=1, training=False)
    try:
        return evaluate(policy, env, episodes)  # type: ignore[arg-type]
    finally:
        env.close()
