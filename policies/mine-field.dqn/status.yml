status: finished
steps: 15000
solved: mean_return >= 93 in 2 evaluations in a row
seconds:
  start_up: 0.096
  training: 38.165
  evaluation: 0.043
  model_saves: 0.044
  tensorboard: 2.0
  total: 40.348
machine:
  cpus: 2
  others_busy_cpus: 1.61
  alone: false
  core_gflops: null
  cpu: AMD EPYC (family 26, model 2; avx512f)
