status: finished
steps: 713188
timed_out: 'time limit: 145 min of wall-clock (stop_when.minutes)'
seconds:
  start_up: 11.09
  training: 8515.376
  evaluation: 129.876
  checkpoints: 39.048
  model_saves: 14.87
  tensorboard: 4.186
  total: 8714.446
machine:
  cpus: 2
  others_busy_cpus: 1.35
  alone: false
  core_gflops: 83.3
  cpu: AMD EPYC (family 25, model 1; avx2)
