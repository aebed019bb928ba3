status: finished
steps: 300000
seconds:
  start_up: 7.084
  training: 9935.087
  evaluation: 62.617
  checkpoints: 78.166
  model_saves: 16.825
  tensorboard: 1.36
  total: 10101.14
machine:
  cpus: 2
  others_busy_cpus: 1.36
  alone: false
  core_gflops: 63.4
  cpu: AMD EPYC (family 25, model 1; avx2)
