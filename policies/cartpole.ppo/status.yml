status: finished
steps: 20000
solved: mean_return >= 500 in 2 evaluations in a row
seconds:
  start_up: 1.88
  training: 5.218
  evaluation: 0.504
  model_saves: 0.013
  tensorboard: 0.036
  total: 7.651
machine:
  cpus: 2
  others_busy_cpus: 1.0
  alone: false
  core_gflops: null
  cpu: AMD EPYC (family 25, model 1; avx2)
