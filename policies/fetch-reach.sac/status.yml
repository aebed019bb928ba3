status: finished
steps: 5000
solved: success_rate >= 1 in 3 evaluations in a row
seconds:
  start_up: 3.928
  training: 38.918
  evaluation: 2.193
  model_saves: 0.053
  tensorboard: 0.018
  total: 45.11
machine:
  cpus: 2
  others_busy_cpus: 1.04
  alone: false
  core_gflops: null
  cpu: AMD EPYC (family 25, model 1; avx2)
