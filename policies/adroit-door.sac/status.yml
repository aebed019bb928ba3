status: finished
steps: 500000
seconds:
  start_up: 6.756
  training: 3508.144
  evaluation: 52.104
  checkpoints: 5.131
  model_saves: 3.146
  tensorboard: 0.708
  total: 3575.988
machine:
  cpus: 2
  others_busy_cpus: 1.25
  alone: false
  core_gflops: 118.4
  cpu: AMD EPYC (family 26, model 2; avx512f)
