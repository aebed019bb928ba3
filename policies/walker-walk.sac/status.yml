status: finished
steps: 500000
seconds:
  start_up: 5.186
  training: 2967.729
  evaluation: 90.42
  checkpoints: 3.425
  model_saves: 3.546
  tensorboard: 0.223
  total: 3070.53
machine:
  cpus: 2
  others_busy_cpus: 1.2
  alone: false
  core_gflops: 117.4
  cpu: AMD EPYC (family 26, model 2; avx512f)
