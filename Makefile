# Fetch robot: every target sets up .venv first, so a fresh machine needs nothing else.
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
PORT ?= 7447
ROUTER ?= tcp/127.0.0.1:$(PORT)
ROBOT ?= robot1
SCENARIO ?= fork
WORLD ?= scenarios/two_room_home.yaml
HOMES ?= scenarios/homes:scenarios/homes/generated
TEXT ?= the fork is in the living room on the right on the table to the right side behind the couch
SPEED ?= 1.0
MODE ?= paper
export FETCH_ROUTER := $(ROUTER)
ZENOH_CLI := $(VENV)/bin/zenoh --mode client --cfg 'connect/endpoints:["$(ROUTER)"]' --cfg 'scouting/multicast/enabled:false'
# the fetch-robot command (docs/cli.md), run from the checkout's .venv
CLI := $(PY) -m services.cli
# --router and --scenario only when given (make fetch PORT=... / SCENARIO=...); else the
# running mesh's own
ROUTER_ARG = $(if $(filter command line environment,$(origin ROUTER) $(origin PORT)),--router $(ROUTER))
SCENARIO_ARG = $(if $(filter command line environment,$(origin SCENARIO)),--scenario "$(SCENARIO)")
OUT_ARG = $(if $(OUT),--out "$(OUT)")


.PHONY: help setup test lint format up down status logs fetch put replay demo experiment bench clean eval-parser eval-reasoner eval-natural eval-homes docs

## setup: create .venv from the locks (runtime + development) and install the package in it
setup: $(STAMP)

# The development lock includes the runtime one; the package itself (the fetch-robot command
# and the zenoh CLI's msgpack codec) is installed editable, without touching the network.
$(STAMP): requirements.lock requirements-dev.lock pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements-dev.lock
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	$(VENV)/bin/rerun analytics disable >/dev/null
	touch $(STAMP)

## help: list the targets
help:
	@sed -n 's/^## //p' $(MAKEFILE_LIST)

## test: every test (unit, real router + service processes, whole fetches)
test: $(STAMP)
	$(PY) -m pytest -q

## lint: ruff check and ruff format --check
lint: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .

## format: ruff format and ruff check --fix
format: $(STAMP)
	$(VENV)/bin/ruff format .
	$(VENV)/bin/ruff check --fix .

# --- the service mesh (router + six services), in the background ---------------------
# The mesh runs trials in any home of WORLD and HOMES; a plain-text instruction (the zenoh CLI)
# runs SCENARIO of WORLD.
## up: start the mesh in the background (PORT=7447 WORLD=... HOMES=... SCENARIO=fork)
up: $(STAMP)
	$(CLI) mesh up --port $(PORT) --world $(WORLD) --homes $(HOMES) --scenario $(SCENARIO)

## down: stop the mesh
down: $(STAMP)
	$(CLI) mesh down

## status: the mesh's router, home and scenario, and which services are alive
status: $(STAMP)
	$(CLI) mesh status $(ROUTER_ARG)

## logs: the last lines of every service log
logs: $(STAMP)
	$(CLI) mesh logs

## fetch: one fetch on the running mesh; prints the outcome, exits 0 only on success
##        (TEXT="..." SCENARIO=... MODE=paper|verified OUT=results/fetch)
fetch: $(STAMP)
	$(CLI) fetch "$(TEXT)" $(SCENARIO_ARG) --mode $(MODE) $(ROUTER_ARG) $(OUT_ARG)

## put: publish TEXT as plain text with the real zenoh CLI (runs the mesh's scenario)
put: $(STAMP)
	$(ZENOH_CLI) put -k fetch/$(ROBOT)/instruction -v "$(TEXT)"

## replay: publish a recording's raw samples again, in order (FILE=x.rrd SPEED=1.0)
replay: $(STAMP)
	@test -n "$(FILE)" || (echo "usage: make replay FILE=recording.rrd [SPEED=1.0]" && false)
	$(CLI) replay "$(FILE)" --speed $(SPEED) $(ROUTER_ARG)

# The main job: the paper's experiment through the mesh on an embedded router, both modes.
ROBOTS ?= 1
## experiment: the paper's experiment through the mesh, both modes (ROBOTS=1) -> results/experiment
experiment: $(STAMP)
	$(CLI) experiment --corpus scenarios/corpus/fetch_corpus.jsonl --mode both --robots $(ROBOTS) --out results/experiment

## demo: one fetch on its own embedded mesh (TEXT=... SCENARIO=...) -> results/demo
demo: $(STAMP)
	$(CLI) experiment --text "$(TEXT)" --scenario $(SCENARIO) --world $(WORLD) --out results/demo

## bench: timing figures (not a test)
bench: $(STAMP)
	$(PY) -m bench

## clean: remove .run, results and caches
clean:
	rm -rf .run results .pytest_cache .ruff_cache build *.egg-info

## eval-parser: chunk scores of the parser on the corpora
eval-parser: $(STAMP)
	$(PY) -m services.parser.evaluation

## eval-reasoner: grounding scores of the reasoner with perfect perception
eval-reasoner: $(STAMP)
	$(PY) -m services.experiment.grounding_eval

# Whole fetches on the natural descriptions of scenarios/examples/ and examples/homes/ (in
# one process), in the paper's home and every home a record names.
NATURAL ?= $(wildcard scenarios/examples/*.jsonl scenarios/examples/homes/*.jsonl)
EVERY_HOME = scenarios/homes:scenarios/homes/generated:scenarios/homes/heldout:scenarios/homes/heldout/generated
## eval-natural: whole fetches on the natural descriptions (in one process)
eval-natural: $(STAMP)
	@for f in $(NATURAL); do \
	  echo "== $$f"; \
	  $(PY) -m services.experiment --corpus $$f --homes $(EVERY_HOME) --mode both \
	    --in-process --no-progress --out results/natural/$$(basename $$f .jsonl) \
	    | grep succeeded || exit 1; \
	done

# Whole fetches in the hand-written and generated homes, on the in-memory bus and through the
# mesh, both modes: results/homes/report.md and success_per_home.png.
# LIMIT: about this many template descriptions per home (0: all of them).
LIMIT ?= 20
## eval-homes: whole fetches in many homes (LIMIT=20) -> results/homes
eval-homes: $(STAMP)
	$(PY) -m services.experiment.homes_eval --homes $(HOMES) --limit $(LIMIT) --out results/homes

# The README's key table and docs/protocol.md, from deploy/graph.yaml.
## docs: regenerate the key tables from deploy/graph.yaml
docs: $(STAMP)
	$(PY) -m shared.graph_docs
