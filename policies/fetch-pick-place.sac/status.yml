status: finished
steps: 500000
seconds:
  start_up: 10.284
  training: 5149.019
  evaluation: 50.681
  checkpoints: 9.746
  model_saves: 6.749
  tensorboard: 6.1
  total: 5232.58
machine:
  cpus: 2
  others_busy_cpus: 1.33
  alone: false
  core_gflops: 49.6
  cpu: AMD EPYC (family 25, model 1; avx2)
