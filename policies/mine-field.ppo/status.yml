status: finished
steps: 150000
solved: mean_return >= 93 in 2 evaluations in a row
seconds:
  start_up: 0.056
  training: 38.882
  evaluation: 0.176
  checkpoints: 0.015
  model_saves: 0.038
  tensorboard: 0.223
  total: 39.39
machine:
  cpus: 2
  others_busy_cpus: 0.01
  alone: true
  core_gflops: null
  cpu: AMD EPYC (family 26, model 2; avx512f)
