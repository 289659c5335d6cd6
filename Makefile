# The README's commands. Each creates .venv with python3 -m venv and installs the project with its
# dev and team extras, at the versions of constraints.txt (the lock file), when the venv is missing
# or older than pyproject.toml or constraints.txt. CONSTRAINTS= (empty) installs the newest versions
# pyproject.toml's ranges allow instead.
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
CONSTRAINTS ?= constraints.txt
PIP_CONSTRAINTS := $(if $(CONSTRAINTS),-c $(CONSTRAINTS))

.PHONY: demo demo-data test bench venv services services-stop review-check

$(STAMP): pyproject.toml $(CONSTRAINTS)
	python3 -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet $(PIP_CONSTRAINTS) -e '.[dev,team]'
	touch $(STAMP)

# fatrop's linear algebra, BLASFEO, built for this processor from third_party/blasfeo (planner/blasfeo.py);
# the stamp is touched whatever the script found, which it prints (without AVX2 and FMA there is none).
BLASFEO_STAMP := $(VENV)/.blasfeo
$(BLASFEO_STAMP): scripts/build-blasfeo.sh third_party/README.md | $(STAMP)
	scripts/build-blasfeo.sh $(VENV)
	touch $(BLASFEO_STAMP)

INSTALLED := $(STAMP) $(BLASFEO_STAMP)

venv: $(INSTALLED)

demo: $(INSTALLED)
	$(VENV)/bin/drivefeel ingest data/raw --store data/processed
	$(VENV)/bin/drivefeel train --store data/processed
	$(VENV)/bin/drivefeel export --store data/processed
	$(VENV)/bin/drivefeel --set suite.variations=2 evaluate --plant st --model data/processed/confidence-model.json --passengers data/raw/sim2026-obstacle
	$(VENV)/bin/drivefeel view session sim2026-obstacle --store data/processed --save data/processed/recordings/session-sim2026-obstacle.rrd
	$(VENV)/bin/drivefeel view model --store data/processed --save data/processed/recordings/classifier.rrd
	@echo
	@echo "report:     data/processed/evaluations/paper/report.md"
	@echo "recordings: open each in the Rerun viewer with"
	@echo "  $(VENV)/bin/rerun data/processed/recordings/session-sim2026-obstacle.rrd"
	@echo "  $(VENV)/bin/rerun data/processed/recordings/classifier.rrd"
	@echo "  $(VENV)/bin/rerun data/processed/evaluations/paper/recording.rrd"

# Regenerates the committed demo sessions in data/raw (identical files for the same seed).
demo-data: $(INSTALLED)
	$(VENV)/bin/drivefeel simulate-sessions --out data/raw --drivers 10 --seed 2026 --replace --workers 2

# A throwaway MLflow tracking server on PostgreSQL, on 127.0.0.1, under .services/ (docs/scaling.md).
services: $(INSTALLED)
	VENV=$(VENV) scripts/services.sh start

services-stop:
	VENV=$(VENV) scripts/services.sh stop

# tests/drivefeel/test_team_server.py (marker `server`) needs the services: started here unless
# they already run (then left running), stopped afterwards whatever pytest's result, Ctrl-C included.
# Their MLflow server runs without its job runner (MLflow's GenAI jobs, which drivefeel does not
# use): its nine consumer processes would take half a minute of CPU from the tests as they start.
# The tests run on PYTEST_WORKERS pytest-xdist processes (0: all in one), a whole test file at a
# time per worker (--dist loadfile), so that a file's module fixtures are built once, in the order
# tests/conftest.py collects them (longest files first, --no-loadscope-reorder); the session
# fixtures of tests/conftest.py are built once per run whatever the number of workers.
PYTEST_WORKERS ?= 2
PYTEST_ARGS ?=
test: $(INSTALLED)
	@owned=0; VENV=$(VENV) scripts/services.sh status >/dev/null 2>&1 || owned=1; \
	trap 'if [ $$owned = 1 ]; then VENV=$(VENV) scripts/services.sh stop; fi' EXIT; trap 'exit 130' INT TERM HUP; \
	if [ $$owned = 1 ]; then MLFLOW_SERVER_ENABLE_JOB_EXECUTION=false VENV=$(VENV) scripts/services.sh start >/dev/null || exit 1; fi; \
	$(PY) -m pytest -n $(PYTEST_WORKERS) --dist loadfile --no-loadscope-reorder $(PYTEST_ARGS)

bench: $(INSTALLED)
	$(PY) -m pip install --quiet $(PIP_CONSTRAINTS) -e '.[dev,team,bench]'
	$(PY) bench/ingest.py
	$(PY) bench/plant.py
	$(PY) bench/simulate.py
	$(PY) bench/train.py
	$(PY) bench/planner.py
	$(PY) bench/blasfeo.py
	$(PY) bench/closedloop.py
	$(PY) bench/scenarios.py
	$(PY) bench/sweep.py
	$(PY) bench/layouts.py

# issue 19's browser check (docs/review.md): each recording served with `rerun --serve-web`, opened in
# Debian's Chromium on an Xvfb screen (scripts/install-browser.sh installs both), its views
# screenshotted into REVIEW_OUT (default docs/review/) beside the same layouts without data, and
# checked that the data arrived and is drawn (docs/review.md). RECORDINGS= names other
# .rrd files (default: the three `make demo` writes). Not part of `make test`: it needs the browser.
RECORDINGS ?=
REVIEW_OUT ?= docs/review
review-check: $(INSTALLED)
	scripts/install-browser.sh
	$(PY) -m pip install --quiet $(PIP_CONSTRAINTS) -e '.[dev,team,review]'
	$(PY) scripts/review_check.py --out $(REVIEW_OUT) $(RECORDINGS)
