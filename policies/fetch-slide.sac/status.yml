status: finished
steps: 800000
seconds:
  start_up: 6.147
  training: 2620.785
  evaluation: 26.798
  checkpoints: 7.719
  model_saves: 2.381
  tensorboard: 2.531
  total: 2666.362
machine:
  cpus: 2
  others_busy_cpus: 1.05
  alone: false
  core_gflops: 115.1
  cpu: AMD EPYC (family 26, model 2; avx512f)
