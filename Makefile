# proppant-harness: two commands on a fresh Debian machine.
#   make run    set everything up, then run the main job (harness run --re 1000)
#   make test   set everything up, then run the tests
# Setup is idempotent: a second `make setup` only checks stamps (a few seconds).

BUILD ?= $(CURDIR)/build
VENV  := $(CURDIR)/.venv
# every core (pytest-xdist); PYTEST_ARGS= runs the suite in one process
PYTEST_ARGS ?= -n auto --dist worksteal --durations=15

.PHONY: setup system openfoam-source solvers venv run test lint clean slurm slurm-stop

setup: system openfoam-source solvers venv

system:
	@bash scripts/setup-debian.sh

openfoam-source: system
	@bash scripts/fetch-openfoam-source.sh $(BUILD)

solvers: openfoam-source
	@bash scripts/build-solvers.sh $(BUILD)

venv: system
	@bash scripts/setup-venv.sh

run: setup
	@$(VENV)/bin/harness run --re 1000

# Lint, format check and type check first (seconds), then the tests.
test: setup lint
	@$(VENV)/bin/python -m pytest $(PYTEST_ARGS)

lint: venv
	@$(VENV)/bin/ruff check harness tests benchmarks
	@$(VENV)/bin/ruff format --check harness tests benchmarks
	@$(VENV)/bin/mypy

# Removes build products and the venv; run folders under reports/ are kept.
# A single-node Slurm on this machine (installs slurm-wlm, slurmdbd, munge, mariadb; writes its confs,
# starts munged, MariaDB, slurmdbd, slurmctld, slurmd; idempotent), for `--executor slurm` and its tests.
slurm:
	@bash scripts/slurm.sh start

slurm-stop:
	@bash scripts/slurm.sh stop

clean:
	rm -rf $(BUILD) $(VENV)
	find solvers -depth \( -name lnInclude -o -path '*/Make/linux64*' \) -exec rm -rf {} +
