status: finished
steps: 345355
timed_out: 'time limit: 75 min of wall-clock (stop_when.minutes)'
seconds:
  start_up: 16.593
  training: 4383.392
  evaluation: 105.803
  checkpoints: 7.877
  model_saves: 4.593
  tensorboard: 0.409
  total: 4518.667
machine:
  cpus: 2
  others_busy_cpus: 1.0
  alone: false
  core_gflops: 77.1
  cpu: AMD EPYC (family 26, model 2; avx512f)
