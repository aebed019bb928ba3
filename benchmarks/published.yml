# Published results beside which README.md's results table puts each validation record.
# Each entry: what was reported, at how many steps, and where. Only numbers read from the source
# itself are written as numbers; "≈" marks a value read off a figure. For the grid worlds the
# reference is the exact optimum (value iteration on the known model), not a publication.
#
# Sources (README.md explains each, with its link, under the table)
rlzoo: &rlzoo "RL Zoo"
cleanrl: &cleanrl "CleanRL"
sac-paper: &sacpaper "Haarnoja et al. 2018"
curl: &curl "CURL README"
plappert: &plappert "Plappert et al. 2018, read off Fig. 2"
optimum: &optimum "optimum"
mrl: &mrl "spitis/mrl README"
mrq: &mrq "MR.Q results files (Fujimoto et al. 2025)"
tdmpc2-sac: &tdmpc2sac "TD-MPC2 results/sac (Hansen et al. 2024)"
# RL Zoo's trained agents (DLR-RM/rl-trained-agents) keep the EvalCallback curve each was trained
# with: <algo>/<env>_1/evaluations.npz, 10k steps apart; "at 300k" is the mean (range) of the five
# evaluations 280k-320k (20 deterministic episodes each for MuJoCo)
rlzoo-agents: &rlzooagents "RL Zoo rl-trained-agents evaluations.npz"
# MR.Q: facebookresearch/MRQ results/gym_results.txt and dmc_results.txt, evaluation return of
# each of 10 seeds every 5k steps, mean ± std here; Gym v4 envs, DMC with action repeat 2 (its
# steps are agent steps, 2 physics control steps each). TD-MPC2's SAC baseline:
# nicklashansen/tdmpc2 results/sac/*.csv, 3 seeds every 100k steps, mean (min - max); its DMC
# wrapper repeats each action twice and counts agent steps, as the suite's walker-walk and
# cheetah-run configs do (action_repeat: 2), so their 500k steps are the same 1M simulator steps.

references:
  cartpole.ppo: [{value: "500.0 at 100k", source: *rlzoo}]
  cartpole.dqn: [{value: "500.0 at 50k", source: *rlzoo}]
  cartpole.trpo: [{value: "500.0 at 100k", source: *rlzoo}]
  inverted-pendulum.ppo: [{value: "1,000 maximum", source: "Gymnasium"}]
  inverted-pendulum.trpo: [{value: "1,000 maximum", source: "Gymnasium"}]
  half-cheetah.sac:
    - {value: "9,535 at 1M (HalfCheetah-v3)", source: *rlzoo}
    - {value: "9,635 ± 1,424 at 1M (HalfCheetah-v2)", source: *cleanrl}
    - {value: "≈ 11,250 at 1M", source: *sacpaper}
    - {value: "10,835 ± 1,515 at 300k, 12,940 at 1M (MR.Q, HalfCheetah-v4, 10 seeds)", source: *mrq}
    - {value: "7,294 (7,197 – 7,510) at 300k (SAC, RL Zoo's settings, HalfCheetah-v3, one run)", source: *rlzooagents}
  hopper.sac:
    - {value: "1,690 (1,246 – 2,264) at 300k (SAC, RL Zoo's settings, Hopper-v3, one run)", source: *rlzooagents}
    - {value: "2,469 ± 890 at 300k (MR.Q, Hopper-v4, 10 seeds)", source: *mrq}
  walker.sac:
    - {value: "626 (531 – 803) at 300k (SAC, RL Zoo's settings, Walker2d-v3, one run)", source: *rlzooagents}
    - {value: "4,509 ± 779 at 300k (MR.Q, Walker2d-v4, 10 seeds)", source: *mrq}
  ant.sac:
    - {value: "2,414 (1,373 – 2,953) at 300k (SAC, RL Zoo's settings, Ant-v3, one run)", source: *rlzooagents}
    - {value: "4,674 ± 1,190 at 300k (MR.Q, Ant-v4, 10 seeds)", source: *mrq}
  humanoid.sac:
    - {value: "3,314 (2,205 – 4,198) at 300k (SAC, RL Zoo's settings, Humanoid-v3, one run)", source: *rlzooagents}
    - {value: "4,997 ± 2,046 at 300k (MR.Q, Humanoid-v4, 10 seeds)", source: *mrq}
  cartpole-swingup.sac: [{value: "≈ 845 maximum", source: *curl}]
  walker-walk.sac:
    - {value: "953 (948 – 957) at 500k (SAC, 3 seeds, action repeat 2)", source: *tdmpc2sac}
    - {value: "979 ± 2 at 500k (MR.Q, action repeat 2, 10 seeds)", source: *mrq}
  cheetah-run.sac:
    - {value: "595 (397 – 716) at 500k (SAC, 3 seeds, action repeat 2)", source: *tdmpc2sac}
    - {value: "914 ± 5 at 500k (MR.Q, action repeat 2, 10 seeds)", source: *mrq}
  fetch-reach.sac:
    - {value: "return −1.66 at 20k (TQC, FetchReach-v1)", source: *rlzoo}
    - {value: "success ≈ 1.0", source: *plappert}
  hand-manipulate.tqc: [{value: "no public curve for HandManipulateBlockRotateZ", source: "searched: RL Zoo, Plappert et al. 2018, mrl"}]
  hand-egg.tqc: [{value: "none for EggRotate: their figure plots HandManipulateEggFull (target position and rotation too), 50 epochs of 1,900 episodes (9.5M steps) on 19 workers x 2 MPI threads", source: "Plappert et al. 2018"}]
  hand-pen.tqc: [{value: "their figure plots HandManipulatePenRotate over 50 epochs of 1,900 episodes (9.5M steps) on 19 workers x 2 MPI threads; no value in the text (figure only) to compare at 1M steps", source: "Plappert et al. 2018"}]
  hand-block.tqc: [{value: "their figure plots HandManipulateBlockRotateXYZ over 50 epochs of 1,900 episodes (9.5M steps) on 19 workers x 2 MPI threads; no value in the text (figure only) to compare at 0.9M steps", source: "Plappert et al. 2018"}]
  hand-reach.sac: [{value: "none at 300k steps", source: "RL Zoo has no Shadow-hand config; Plappert et al. 2018 plot 19-worker epochs"}]
  fetch-push.sac:
    - {value: "success ≥ 0.8 after ≈ 0.22-0.25M steps (DDPG + HER, 512x3, one update of 2,000 per 2 steps)", source: *mrl}
  fetch-slide.sac:
    - {value: "success 0.8 at ≈ 0.75M steps with mrl's FA relabelling, ≈ 2.2M with future relabelling (DDPG + HER)", source: *mrl}
  fetch-pick-place.sac:
    - {value: "success ≈ 0.8 after ≈ 0.5M steps (DDPG + HER, the same settings)", source: *mrl}
  # Adroit from scratch (no demonstrations) is published as NPG/DAPG iterations of many trajectories
  # each, or as sparse-reward curves at 1M+ steps; none is SAC on the dense v1 rewards at 500k steps
  adroit-door.sac: [{value: "none for SAC from scratch at 500k; the suite's target: success ≥ 0.8", source: "searched: DAPG (Rajeswaran et al. 2018), RL Zoo (no Adroit config)"}]
  adroit-hammer.sac: [{value: "none for SAC from scratch at 500k; the suite's target: success ≥ 0.8", source: "searched: DAPG (Rajeswaran et al. 2018), RL Zoo (no Adroit config)"}]
  adroit-pen.sac: [{value: "none for SAC from scratch at 500k; the suite's target: success ≥ 0.8", source: "searched: DAPG (Rajeswaran et al. 2018), RL Zoo (no Adroit config)"}]
  adroit-relocate.sac: [{value: "none for SAC from scratch at 500k; the suite's target: success ≥ 0.8", source: "searched: DAPG (Rajeswaran et al. 2018), RL Zoo (no Adroit config)"}]
  mine-field: [{value: "93", source: *optimum}]
  maze: [{value: "−8", source: *optimum}]
  grid-2x2: [{value: "1", source: *optimum}]
  chain: [{value: "7", source: *optimum}]
  coin-loop: [{value: "1 (true return; the coin is worth nothing)", source: *optimum}]
  # RL Zoo's PPO (its Atari config: 8 envs, n_steps 128, lin 2.5e-4, clip lin 0.1) on
  # *NoFrameskip-v4 with SB3's AtariWrapper (max-pooled skip 4, no sticky actions); its own
  # EvalCallback every 10k steps, 10 episodes each, stochastic policy (RL Zoo's deterministic_eval is
  # off for Atari): the mean of the nine evaluations 1.96M-2.04M
  pong.ppo: [{value: "stochastic policy: 17.9 (16.6 – 19.6) at 2M (PongNoFrameskip-v4, one run; 21.0 at 10M)", source: *rlzooagents}]
  breakout.ppo: [{value: "stochastic policy: 62 (43 – 80) at 2M (BreakoutNoFrameskip-v4, one run; 386 at 10M)", source: *rlzooagents}]

# What 1.0 is on the scoreboard (benchmarks/scoreboard.py) for a task without a success signal:
# score = (return - floor) / (reference - floor). A published result at the record's budget where
# one exists: RL Zoo's own trained agents (the SB3 suite beside which this one stands; one run each,
# read as above) for MuJoCo and Atari, TD-MPC2's SAC baseline for dm_control; else the maximum.
scoreboard:
  cartpole.ppo: {reference: 500, what: "the maximum, 500"}
  cartpole.dqn: {reference: 500, what: "the maximum, 500"}
  cartpole.trpo: {reference: 500, what: "the maximum, 500"}
  inverted-pendulum.ppo: {reference: 1000, what: "the maximum, 1,000"}
  inverted-pendulum.trpo: {reference: 1000, what: "the maximum, 1,000"}
  cartpole-swingup.sac: {reference: 845, what: "CURL's ≈ maximum, 845"}
  half-cheetah.sac: {reference: 7294, what: "RL Zoo's SAC agent at 300k, 7,294"}
  hopper.sac: {reference: 1690, what: "RL Zoo's SAC agent at 300k, 1,690"}
  walker.sac: {reference: 626, what: "RL Zoo's SAC agent at 300k, 626"}
  ant.sac: {reference: 2414, what: "RL Zoo's SAC agent at 300k, 2,414"}
  humanoid.sac: {reference: 3314, what: "RL Zoo's SAC agent at 300k, 3,314"}
  walker-walk.sac: {reference: 953, what: "TD-MPC2's SAC at 500k, 953"}
  cheetah-run.sac: {reference: 595, what: "TD-MPC2's SAC at 500k, 595"}
  pong.ppo: {reference: 17.9, floor: -21, what: "RL Zoo's PPO agent at 2M, 17.9 (from -21, the lowest score)"}
  breakout.ppo: {reference: 62, what: "RL Zoo's PPO agent at 2M, 62"}

# References read for configs that have no record yet: each moves up to `references` with its
# record (the tests check that every entry there names a recorded config, and every entry here an
# unvalidated one). None is pending now.
pending: {}
