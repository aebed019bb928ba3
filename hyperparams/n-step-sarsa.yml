# n-step-sarsa (tabular, zoo/tabular.py) on the grid worlds of the course notes. Epsilon decays linearly
# from 1 to 0 over the first 70% of steps; gamma is each world's own unless set here.

maze: &grid
  n_timesteps: 60000
  alpha: 0.5
  exploration: {kind: decay, epsilon: 1.0, epsilon_final: 0.0, decay_fraction: 0.7}
  eval_freq: 5000

# 100k steps: at 60k two seeds of three end on 92, the short path that skips the power tile
mine-field:
  <<: *grid
  n_timesteps: 100000
grid-2x2:
  <<: *grid
  n_timesteps: 2000
  eval_freq: 200
chain:  # gamma 0.99, not the world's 1: undiscounted, "stay" ties with "go" and greedy never arrives
  <<: *grid
  n_timesteps: 2000
  gamma: 0.99
  eval_freq: 200
coin-loop:
  <<: *grid
  n_timesteps: 20000
  eval_freq: 1000
