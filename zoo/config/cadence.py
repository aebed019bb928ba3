"""The off-policy update cadence: ``updates_per_step`` (gradient updates per env step, counted over
all envs, the same for any ``n_envs``) as SB3's ``train_freq`` and ``gradient_steps``."""

from __future__ import annotations

from fractions import Fraction

MAX_TRAIN_FREQ = 1000  # updates_per_step down to 1/1000 per env step
CADENCE_TOLERANCE = 0.01  # how far the SB3 cadence may be from updates_per_step, relatively


def cadence(updates_per_step: float, n_envs: int) -> tuple[int, int]:
    """SB3's ``(train_freq, gradient_steps)`` for ``updates_per_step`` with ``n_envs`` envs.

    SB3 counts ``train_freq`` in steps of the vectorised env (``n_envs`` env steps each) and runs
    ``gradient_steps`` updates each time, so their ratio is ``updates_per_step * n_envs``. Of the
    pairs within ``CADENCE_TOLERANCE`` of that ratio, the one with the shortest ``train_freq``: an
    arbitrary float (an Optuna draw of 0.278 with 4 envs) is then 10 updates every 9 vectorised
    steps, not the exact 415 every 373, a burst of hundreds of updates after 1,492 env steps on
    the same weights, which is another schedule than the ratio says."""
    target = updates_per_step * n_envs
    for train_freq in range(1, MAX_TRAIN_FREQ + 1):
        gradient_steps = round(target * train_freq)
        if gradient_steps and abs(gradient_steps / train_freq - target) <= CADENCE_TOLERANCE * target:
            return train_freq, gradient_steps
    ratio = Fraction(target).limit_denominator(MAX_TRAIN_FREQ)  # too low: not attainable(), refused
    return ratio.denominator, ratio.numerator


def attainable(updates_per_step: float, n_envs: int) -> bool:
    """Whether ``cadence`` meets ``updates_per_step`` within ``CADENCE_TOLERANCE`` (not below
    1/``MAX_TRAIN_FREQ`` per vectorised step)."""
    train_freq, gradient_steps = cadence(updates_per_step, n_envs)
    return abs(gradient_steps / (train_freq * n_envs) - updates_per_step) <= CADENCE_TOLERANCE * updates_per_step
