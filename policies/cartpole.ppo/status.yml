status: finished
steps: 20000
solved: mean_return >= 500 in 2 evaluations in a row
seconds:
  start_up: 3.73
  training: 5.221
  evaluation: 0.377
  model_saves: 0.016
  tensorboard: 0.126
  total: 9.469
machine:
  cpus: 2
  others_busy_cpus: 1.54
  alone: false
  core_gflops: null
  cpu: AMD EPYC (family 26, model 2; avx512f)
