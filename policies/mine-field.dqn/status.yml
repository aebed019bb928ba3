status: finished
steps: 15000
solved: mean_return >= 93 in 2 evaluations in a row
seconds:
  start_up: 0.046
  training: 15.691
  evaluation: 0.015
  model_saves: 0.023
  tensorboard: 0.435
  total: 16.211
machine:
  cpus: 2
  others_busy_cpus: 0.03
  alone: true
  core_gflops: null
  cpu: AMD EPYC (family 26, model 2; avx512f)
