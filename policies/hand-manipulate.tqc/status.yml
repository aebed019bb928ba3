status: finished
steps: 1538844
timed_out: 'time limit: 85 min of wall-clock (stop_when.minutes)'
seconds:
  start_up: 24.492
  training: 2175.628
  evaluation: 47.271
  checkpoints: 37.915
  model_saves: 3.426
  tensorboard: 1.42
  total: 2290.152
machine:
  cpus: 2
  others_busy_cpus: 0.01
  alone: true
  core_gflops: 80.6
  cpu: AMD EPYC (family 26, model 2; avx512f)
