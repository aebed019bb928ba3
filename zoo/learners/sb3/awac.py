"""``demos.actor_loss: awac``: SBX SAC's actor learns by advantage-weighted regression onto the
actions of its batches (AWAC, Nair et al. 2020, "Accelerating Online Reinforcement Learning with
Offline Datasets", which fine-tuned the DAPG hand tasks from 25 demonstrations this way) instead of
following the critics' gradient through its own sampled actions.

Each update's actor loss is ``-mean(w * log pi(a|s))`` over the batch's transitions (the
demonstrations' and the run's own alike), with ``w = n * softmax((Q(s,a) - Q(s,a~)) / lambda)`` over
the batch of ``n``: ``a~`` is one action sampled from the actor, so ``Q(s,a~)`` estimates V(s), and
``Q`` is the smaller of the critics (as SAC's target takes). A transition better than the actor's
own action is cloned more, a worse one less; ``lambda`` (``demos.awac_lambda``) sets how sharply.
The critics, their targets and the entropy coefficient learn as in SAC (the coefficient from the
entropy of the actor's sampled actions).

``lambda`` is in the advantages' units, so in the reward's: a dense reward's critics disagree by tens
where a sparse one's differ by fractions, and a ``lambda`` far below the spread puts a batch's whole
weight on one transition. ``train/awac_effective_share`` (TensorBoard) logs the batch's effective
sample size as a share of it; near ``1/batch_size``, raise ``lambda``. As the critics' values grow
the same ``lambda`` grows sharper (the pen's: 0.86 of the batch at 10k steps with lambda 100, 0.04
at 60k); ``demos.awac_advantage: standardised`` divides each batch's advantages by their standard
deviation first, so ``lambda`` counts standard deviations and the share holds (about 0.37 at
``lambda`` 1 for normally spread advantages). The critics' errors are not normally spread: on
relocate a few transitions lay many deviations out and took each batch's weight even so (share
about 1/256); ``demos.awac_max_weight`` caps each ``exp(A / lambda)`` before the normalisation.

It replaces the model's jitted update loop (``_train``) for the run only, as an attribute of the
instance, which ``weights.save_model`` leaves out: the saved model is an SBX SAC like any other, and
evaluations, exports and resumes load it as one.
"""

from __future__ import annotations

import functools
from typing import Any

from zoo.core.errors import ZooError
from zoo.learners.sb3.demos import EDGE  # actions at the bounds pulled inside, as behaviour cloning's
from zoo.runs.weights import is_jax


def weights(advantages: Any, lam: float, standardise: bool = False, max_weight: float | None = None) -> Any:
    """AWAC's batch-normalised weights: ``n * softmax(A / lambda)``, mean 1 over the batch; with
    ``standardise``, the advantages divided by their standard deviation over the batch first; with
    ``max_weight``, each ``exp(A / lambda)`` capped there before the batch's normalisation (as AWR
    and CRR cap theirs at 20), so one outlying critic value cannot take the whole batch's weight."""
    import jax
    import jax.numpy as jnp

    if standardise:
        advantages = advantages / (advantages.std() + 1e-6)
    scores = advantages / lam
    if max_weight is not None:
        scores = jnp.minimum(scores, jnp.log(max_weight))
    return jax.nn.softmax(scores) * advantages.shape[0]


def effective_share(w: Any) -> Any:
    """The batch's effective sample size as a share of it, ``1 / mean(w**2)`` for weights of mean 1:
    1.0 when every transition counts alike, ``1/n`` when one transition takes all the weight (a
    ``lambda`` far below the advantages' spread)."""
    return 1.0 / (w**2).mean()


@functools.cache
def _update_loop(lam: float, standardise: bool, max_weight: float | None) -> Any:
    """SBX SAC's update loop (one critic step and soft update per gradient step, the actor and the
    entropy coefficient every ``policy_delay``), with the AWAC actor step; compiled once per weighting."""
    import jax
    import jax.numpy as jnp
    from sbx import SAC

    def actor_step(actor_state: Any, qf_state: Any, ent_coef_state: Any, observations: Any, actions: Any,
                   target_entropy: Any, key: Any) -> tuple[Any, ...]:
        key, dropout_key, noise_key = jax.random.split(key, 3)
        own = actor_state.apply_fn(actor_state.params, observations).sample(seed=noise_key)
        q = functools.partial(qf_state.apply_fn, qf_state.params, observations, rngs={"dropout": dropout_key})
        advantages = (jnp.min(q(actions), axis=0) - jnp.min(q(own), axis=0)).reshape(-1)
        w = jax.lax.stop_gradient(weights(advantages, lam, standardise, max_weight))
        clipped = jnp.clip(actions, -1 + EDGE, 1 - EDGE)

        def loss(params: Any) -> tuple[Any, Any]:
            dist = actor_state.apply_fn(params, observations)
            entropy = -dist.log_prob(dist.sample(seed=noise_key)).mean()
            return -(w * dist.log_prob(clipped)).mean(), entropy

        (value, entropy), grads = jax.value_and_grad(loss, has_aux=True)(actor_state.params)
        actor_state = actor_state.apply_gradients(grads=grads)
        ent_coef_state, ent_coef_loss = SAC.update_temperature(target_entropy, ent_coef_state, jax.lax.stop_gradient(entropy))
        return actor_state, ent_coef_state, value, ent_coef_loss, effective_share(w), key

    @functools.partial(jax.jit, static_argnames=["gradient_steps", "policy_delay", "policy_delay_offset"])
    def loop(tau: float, target_entropy: Any, gradient_steps: int, data: Any, policy_delay: int,
             policy_delay_offset: int, qf_state: Any, actor_state: Any, ent_coef_state: Any, key: Any) -> tuple[Any, ...]:
        n = data.observations.shape[0] // gradient_steps

        def one(i: int, carry: tuple[Any, ...]) -> tuple[Any, ...]:
            qf_state, actor_state, ent_coef_state, key, info = carry
            batch = [jax.lax.dynamic_slice_in_dim(x, i * n, n) for x in data]
            obs, actions, next_obs, dones, rewards, discounts = batch
            qf_state, (qf_loss, ent_coef_value), key = SAC.update_critic(
                actor_state, qf_state, ent_coef_state, obs, actions, next_obs, rewards, dones, discounts, key)
            qf_state = SAC.soft_update(tau, qf_state)
            actor_state, ent_coef_state, actor_loss, ent_coef_loss, share, key = jax.lax.cond(
                (policy_delay_offset + i) % policy_delay == 0, actor_step,
                lambda *_: (actor_state, ent_coef_state, info[0], info[2], info[4], key),
                actor_state, qf_state, ent_coef_state, obs, actions, target_entropy, key)
            return qf_state, actor_state, ent_coef_state, key, (actor_loss, qf_loss, ent_coef_loss, ent_coef_value, share)

        zero = jnp.array(0.0)
        qf_state, actor_state, ent_coef_state, key, info = jax.lax.fori_loop(
            0, gradient_steps, one, (qf_state, actor_state, ent_coef_state, key, (zero,) * 5))
        return qf_state, actor_state, ent_coef_state, key, info

    return loop


def use(model: Any, lam: float, standardise: bool = False, max_weight: float | None = None) -> None:
    """Give an SBX SAC ``model`` the AWAC actor update for this run."""
    if not (is_jax(model) and type(model).__name__ == "SAC"):
        raise ZooError(f"demos.actor_loss: awac is written for SBX's SAC (backend: sbx), not "
                       f"{type(model).__module__.split('.')[0]}'s {type(model).__name__}; set backend: sbx "
                       f"with sac, or drop demos.actor_loss")
    loop = _update_loop(float(lam), standardise, max_weight)

    def train(*args: Any) -> tuple[Any, ...]:  # SBX's SAC.train logs the first four of the losses
        *states, (*info, share) = loop(*args)
        model.logger.record("train/awac_effective_share", share.item())
        return (*states, tuple(info))

    model._train = train
