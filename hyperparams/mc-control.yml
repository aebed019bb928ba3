# mc-control (tabular, zoo/tabular.py) on the grid worlds of the course notes. Epsilon decays linearly
# from 1 to 0 (0.1 on the maze) over the first 70% of steps; gamma is each world's own unless set here.

maze: &grid  # epsilon ends at 0.1, not 0: with no exploration left, 3 of 3 seeds loop until the time limit
  n_timesteps: 60000
  alpha: 0.5
  exploration: {kind: decay, epsilon: 1.0, epsilon_final: 0.1, decay_fraction: 0.7}
  eval_freq: 5000

# Monte Carlo's whole-episode returns are noisy: a smaller step size and more episodes than the TD
# learners (at alpha 0.5: mine-field 92, 92, -50 over seeds 0-2; chain 0 on all three; coin-loop 0 on two)
mine-field:
  <<: *grid
  n_timesteps: 100000
  alpha: 0.1
  exploration: {kind: decay, epsilon: 1.0, epsilon_final: 0.0, decay_fraction: 0.7}
grid-2x2:
  <<: *grid
  n_timesteps: 2000
  exploration: {kind: decay, epsilon: 1.0, epsilon_final: 0.0, decay_fraction: 0.7}
  eval_freq: 200
chain:  # gamma 0.9, not the world's 1: undiscounted, "stay" ties with "go"
  <<: *grid
  n_timesteps: 5000
  alpha: 0.1
  gamma: 0.9
  exploration: {kind: decay, epsilon: 1.0, epsilon_final: 0.0, decay_fraction: 0.7}
  eval_freq: 500
coin-loop:
  <<: *grid
  n_timesteps: 40000
  alpha: 0.1
  exploration: {kind: decay, epsilon: 1.0, epsilon_final: 0.0, decay_fraction: 0.7}
  eval_freq: 2000
