status: finished
steps: 300000
seconds:
  start_up: 8.895
  training: 281.719
  evaluation: 2.929
  model_saves: 0.903
  tensorboard: 0.252
  total: 294.7
machine:
  cpus: 2
  others_busy_cpus: 1.25
  alone: false
  core_gflops: null
  cpu: AMD EPYC (family 25, model 1; avx2)
