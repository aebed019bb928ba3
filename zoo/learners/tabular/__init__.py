"""The tabular learner (``learner``) of the grid worlds and the methods it runs (``methods``: value
and policy iteration, Q-learning, SARSA, SARSA(lambda), n-step SARSA, Monte Carlo control)."""
