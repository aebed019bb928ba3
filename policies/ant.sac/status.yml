status: finished
steps: 300000
seconds:
  start_up: 10.486
  training: 1812.427
  evaluation: 25.446
  checkpoints: 3.913
  model_saves: 1.422
  tensorboard: 0.105
  total: 1853.799
machine:
  cpus: 2
  others_busy_cpus: 1.09
  alone: false
  core_gflops: 118.8
  cpu: AMD EPYC (family 26, model 2; avx512f)
