status: finished
steps: 60000
solved: mean_return >= 1000 in 3 evaluations in a row
seconds:
  start_up: 2.201
  training: 18.95
  evaluation: 2.34
  model_saves: 0.015
  tensorboard: 0.059
  total: 23.565
machine:
  cpus: 2
  others_busy_cpus: 1.03
  alone: false
  core_gflops: null
  cpu: AMD EPYC (family 25, model 1; avx2)
