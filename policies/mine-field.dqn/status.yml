status: finished
steps: 20000
solved: mean_return >= 93 in 2 evaluations in a row
seconds:
  start_up: 1.718
  training: 39.135
  evaluation: 0.024
  model_saves: 0.01
  tensorboard: 0.349
  total: 41.237
machine:
  cpus: 2
  others_busy_cpus: 1.03
  alone: false
  core_gflops: null
  cpu: AMD EPYC (family 25, model 1; avx2)
