status: finished
steps: 150000
solved: mean_return >= 93 in 2 evaluations in a row
seconds:
  start_up: 0.146
  training: 125.255
  evaluation: 0.716
  checkpoints: 0.026
  model_saves: 0.1
  tensorboard: 0.833
  total: 127.077
machine:
  cpus: 2
  others_busy_cpus: 1.61
  alone: false
  core_gflops: null
  cpu: AMD EPYC (family 26, model 2; avx512f)
