status: finished
steps: 982044
timed_out: 'time limit: 140 min of wall-clock (stop_when.minutes)'
seconds:
  start_up: 23.174
  training: 8121.581
  evaluation: 189.22
  checkpoints: 77.291
  model_saves: 11.796
  tensorboard: 2.926
  total: 8425.988
machine:
  cpus: 2
  others_busy_cpus: 1.13
  alone: false
  core_gflops: 66.4
  cpu: AMD EPYC (family 26, model 2; avx512f)
