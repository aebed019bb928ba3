#!/usr/bin/env bash
# make-venv.sh DIR PACKAGE... : a separate virtual environment for a system the benchmarks compare
# against (RL Zoo 2.9 pins gymnasium < 1.3 while this suite runs 1.4; SBX brings JAX), so the
# suite's own environment is never changed. Idempotent: a stamp file marks a finished install.
set -euo pipefail
VENV=$1; shift
STAMP="$VENV/.installed"
[ -f "$STAMP" ] && exit 0
python3.11 -m venv "$VENV"
"$VENV/bin/pip" install --quiet --upgrade pip
# torch first and pinned: a plain requirement pulls a several-GB CUDA build
"$VENV/bin/pip" install --quiet torch==2.13.0
# the suite's simulator pins too (gymnasium-robotics 1.4.2 breaks with mujoco >= 3.12)
"$VENV/bin/pip" install --quiet "$@" "stable-baselines3>=2.9,<2.10" "sb3-contrib>=2.9,<2.10" \
    mujoco==3.11.0 gymnasium-robotics==1.4.2 "gymnasium[mujoco]"
touch "$STAMP"
