# One-command entry points. `make train TASK=cartpole` and `make test` set everything up themselves.
# torch is installed first from its CPU build (a plain requirement would pull a multi-GB CUDA build).

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
TORCH  := torch==2.13.0

TASK  ?= cartpole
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

.PHONY: install train eval tasks show record replay tune dashboard test bench bench-versus bench-default-job bench-learn clean

install: $(STAMP)

# Re-runs only when pyproject.toml changes; otherwise `make install` returns at once.
$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q $(TORCH)
	$(BIN)/python -m pip install -q -e '.[test]'
	@touch $(STAMP)

# make train TASK=...  or  make train RESUME=<run folder> to continue an interrupted run
train: install
	$(BIN)/zoo train $(if $(RESUME),--resume $(RESUME),$(TASK) $(if $(ALGO),--algo $(ALGO)) \
		$(if $(STEPS),--steps $(STEPS)) $(if $(SEED),--seed $(SEED))) $(ARGS)

eval: install
	@test -n "$(RUN)" || { echo "make eval: set RUN=<run folder>, e.g. make eval RUN=runs/cartpole/ppo/<stamp>-s0"; exit 2; }
	$(BIN)/zoo eval $(RUN) --episodes $(or $(EPISODES),10) $(ARGS)

# make record RUN=<run folder> [EPISODES=3]
record: install
	@test -n "$(RUN)" || { echo "make record: set RUN=<run folder>"; exit 2; }
	$(BIN)/zoo record $(RUN) --episodes $(or $(EPISODES),3) $(ARGS)

# make replay RUN=<run folder>  or  make replay FILE=<file.rrd>  (web viewer on 127.0.0.1 when headless)
replay: install
	$(BIN)/zoo replay $(RUN) $(if $(FILE),--file $(FILE)) $(ARGS)

# make show RUN=<run folder>: a PNG of the learning curve (and value + policy on grid worlds)
show: install
	@test -n "$(RUN)" || { echo "make show: set RUN=<run folder>"; exit 2; }
	$(BIN)/zoo show $(RUN) $(ARGS)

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
	rm -rf runs .pytest_cache
