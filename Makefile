# One-command entry points. `make train TASK=cartpole` and `make test` set everything up themselves.
# torch is installed first from PyTorch's CPU index (PyPI's plain torch is a multi-GB CUDA build): its
# 2.13.0+cpu sorts above PyPI's 2.13.0, so pip takes it. TORCH_INDEX picks another build, e.g.
# make install TORCH_INDEX=https://download.pytorch.org/whl/cu128 for CUDA 12.8; TORCH_INDEX= (empty)
# takes torch from pip's own configuration alone. Only torch itself is looked up there (--no-deps): its
# dependencies come from PyPI with the project's. EXTRAS names the extras installed with the project.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
TORCH  := torch==2.13.0
TORCH_INDEX ?= https://download.pytorch.org/whl/cpu
EXTRAS ?= all,test,docs

TASK  ?= cartpole
# a run folder when RUN is set, else the shipped trained policy of TASK
run_or_policy = $(if $(RUN),$(RUN),--pretrained $(TASK))
ALGO  ?=
STEPS ?=
SEED  ?=
ARGS  ?=
RUN   ?=
EPISODES ?=
TRIALS ?= 20
STORAGE ?=
STUDY ?=
RESUME ?=

export MUJOCO_GL ?= egl

.PHONY: install train eval tasks policies demos show record replay video tune dashboard test lint docs docs-serve ship bench \
	bench-versus bench-default-job bench-faults bench-learn clean

install: $(STAMP)

# Re-runs only when pyproject.toml changes; otherwise `make install` returns at once.
$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q --no-deps $(TORCH) $(if $(TORCH_INDEX),--extra-index-url $(TORCH_INDEX))
	$(BIN)/python -m pip install -q -e '.[$(EXTRAS)]'
	@touch $(STAMP)

# make train TASK=...  or  make train RESUME=<run folder> to continue an interrupted run
train: install
	$(BIN)/zoo train $(if $(RESUME),--resume $(RESUME),$(TASK) $(if $(ALGO),--algo $(ALGO)) \
		$(if $(STEPS),--steps $(STEPS)) $(if $(SEED),--seed $(SEED))) $(ARGS)

# make eval RUN=<run folder>  or  make eval TASK=<task> for its shipped trained policy
eval: install
	$(BIN)/zoo eval $(call run_or_policy) --episodes $(or $(EPISODES),10) $(ARGS)

# make record RUN=<run folder> [EPISODES=3]  (or TASK=<task>: its shipped trained policy)
record: install
	$(BIN)/zoo record $(call run_or_policy) --episodes $(or $(EPISODES),3) $(ARGS)

# make replay TASK=hand-manipulate (a shipped trained policy), RUN=<run folder> or FILE=<file.rrd>
# (the web viewer on 127.0.0.1 when headless)
replay: install
	$(BIN)/zoo replay $(if $(FILE),--file $(FILE),$(call run_or_policy)) $(ARGS)

# make video TASK=hand-manipulate [EPISODES=3]  or  RUN=<run folder>: an MP4 of fresh episodes
video: install
	$(BIN)/zoo video $(call run_or_policy) --episodes $(or $(EPISODES),3) $(ARGS)

# make show RUN=<run folder>: a PNG of the learning curve (and value + policy on grid worlds)
show: install
	$(BIN)/zoo show $(call run_or_policy) $(ARGS)

policies: install
	@$(BIN)/zoo policies

# make ship RUN=<run folder>: a finished run of a validated config becomes its shipped policy (maintainers)
ship: install
	@test -n "$(RUN)" || { echo "make ship: set RUN=<run folder>"; exit 2; }
	$(BIN)/python -m benchmarks.ship $(RUN) $(ARGS)

# make demos: the demonstration datasets the configs in hyperparams/demos/ name, made once from DAPG's
# release in data/dapg/ (25 episodes of each Adroit policy, the 25 human door demonstrations)
demos: install
	@for t in door hammer pen relocate; do \
		$(BIN)/zoo demos --if-missing --import-dapg data/dapg/$$t-v0.pickle --task adroit-$$t --episodes 25 \
			--out adroit-$$t/dapg-expert || exit 1; done
	$(BIN)/zoo demos --if-missing --import-dapg data/dapg/door-v0_demos.pickle --task adroit-door --out adroit-door/dapg-human
	@$(BIN)/zoo demos --list

tasks: install
	@$(BIN)/zoo tasks

# STORAGE=postgresql+psycopg://user:pw@host/db STUDY=name make tune ... on several machines share one study
tune: install
	$(BIN)/zoo tune $(TASK) $(if $(ALGO),--algo $(ALGO)) --trials $(TRIALS) $(if $(STEPS),--steps $(STEPS)) \
		$(if $(STORAGE),--storage '$(STORAGE)') $(if $(STUDY),--study $(STUDY)) $(ARGS)

# make dashboard STUDY=<name or runs/tune/<name>>  or  make dashboard STORAGE=postgresql+psycopg://...
dashboard: install
	$(BIN)/zoo dashboard $(STUDY) $(if $(STORAGE),--storage '$(STORAGE)') $(ARGS)

test: install
	@scripts/system-deps.sh
	$(BIN)/python -m pytest -n auto --dist worksteal --durations=25 $(ARGS)

# ruff (the rules and their reasons: pyproject.toml) and the import-layer contract, which make test runs
# too, and mypy on zoo/ and tasks/ (pyproject.toml's [tool.mypy]), which CI runs after the tests
lint: install
	$(BIN)/ruff check zoo tasks tests benchmarks scripts examples
	$(BIN)/python -m pytest -q tests/test_architecture.py
	$(BIN)/mypy

# the documentation site (MkDocs Material) into site/: the generated pages (CLI reference, policies
# table, record figures) first, then --strict, which fails on a broken link or anchor
docs: install
	$(BIN)/python -m benchmarks.docs_pages --write
	NO_MKDOCS_2_WARNING=1 $(BIN)/python -m mkdocs build --strict --quiet

docs-serve: docs
	$(BIN)/python -m mkdocs serve -a 127.0.0.1:8000

bench: install
	@scripts/system-deps.sh
	$(BIN)/python -m benchmarks.throughput
	$(BIN)/python -m benchmarks.tune_storage
	$(BIN)/python -m benchmarks.record_overhead
	$(BIN)/python -m benchmarks.machinery
	$(BIN)/python -m benchmarks.startup
	$(BIN)/python -m benchmarks.onnx_export
	$(BIN)/python -m benchmarks.randomize_overhead
	$(BIN)/python -m benchmarks.joint_reads
	$(BIN)/python -m benchmarks.update_rate
	$(BIN)/python -m benchmarks.conv_layout
	$(BIN)/python -m benchmarks.versus
	$(BIN)/python -m benchmarks.default_job

# SIGKILL at 12 points of a run, each resumed to its end (about 5 minutes): docs/benchmarks/faults.md
bench-faults: install
	$(BIN)/python -m benchmarks.faults $(ARGS)

# a validation record of one shipped config: make bench-learn TASK=cartpole ALGO=ppo [SEEDS=3] [STEPS=N]
SEEDS ?= 3
bench-learn: install
	@scripts/system-deps.sh
	$(BIN)/python -m benchmarks.learn $(TASK) $(ALGO) --seeds $(SEEDS) $(if $(STEPS),--steps $(STEPS)) $(ARGS)

# time to solve against RL Zoo 2.9 and plain SB3 alone (about 40 minutes at 3 seeds)
bench-versus: install
	@scripts/system-deps.sh
	$(BIN)/python -m benchmarks.versus $(ARGS)

# the whole default job against RL Zoo's, whole processes (cartpole, fetch-reach: about 25 minutes at 3 seeds)
bench-default-job: install
	@scripts/system-deps.sh
	$(BIN)/python -m benchmarks.default_job $(ARGS)

clean:
	rm -rf runs .pytest_cache site
