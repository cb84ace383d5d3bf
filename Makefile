# Fetch robot: every target sets up .venv first, so a fresh machine needs nothing else.
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
PORT ?= 7447
ROUTER ?= tcp/127.0.0.1:$(PORT)
ROBOT ?= robot1
ROBOTS ?= 1
SCENARIO ?= fork
WORLD ?= scenarios/two_room_home.yaml
HOMES ?= scenarios/homes:scenarios/homes/generated
TEXT ?= the fork is in the living room on the right on the table to the right side behind the couch
SPEED ?= 1.0
export FETCH_ROUTER := $(ROUTER)
ZENOH_CLI := $(VENV)/bin/zenoh --mode client --cfg 'connect/endpoints:["$(ROUTER)"]' --cfg 'scouting/multicast/enabled:false'


.PHONY: setup test lint format up down status logs fetch replay demo experiment bench chaos clean eval-parser eval-reasoner eval-natural eval-homes docs

setup: $(STAMP)

$(STAMP): requirements.lock pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.lock
	$(VENV)/bin/rerun analytics disable >/dev/null
	touch $(STAMP)

test: $(STAMP)
	$(PY) -m pytest -q

lint: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .

format: $(STAMP)
	$(VENV)/bin/ruff format .
	$(VENV)/bin/ruff check --fix .

# --- the service mesh (router + six services), in the background ---------------------
# The mesh runs trials in any home of WORLD and HOMES; a plain-text instruction (the zenoh CLI)
# runs SCENARIO of WORLD.
# ROBOTS: the robots the mesh serves, N (robot1..robotN) or names joined with ','.
up: $(STAMP)
	$(PY) -m services.mesh up --port $(PORT) --world $(WORLD) --homes $(HOMES) --scenario $(SCENARIO) --robots $(ROBOTS)

down: $(STAMP)
	$(PY) -m services.mesh down

status: $(STAMP)
	$(PY) -m services.mesh status --router $(ROUTER)

logs: $(STAMP)
	$(PY) -m services.mesh logs

# Publish a description with the real zenoh command-line tool (plain UTF-8 is accepted).
fetch: $(STAMP)
	$(ZENOH_CLI) put -k fetch/$(ROBOT)/instruction -v "$(TEXT)"

# Publish a recording's raw samples again, in their original order.
replay: $(STAMP)
	@test -n "$(FILE)" || (echo "usage: make replay FILE=recording.rrd [SPEED=1.0]" && false)
	$(PY) -m services.recorder.replay "$(FILE)" --speed $(SPEED) --router $(ROUTER)

# The main job: the paper's experiment through the mesh on an embedded router, both modes.
experiment: $(STAMP)
	$(PY) -m services.experiment --corpus scenarios/corpus/fetch_corpus.jsonl --mode both --robots $(ROBOTS) --out results/experiment

# One fetch trial through the mesh: outcome, recording, record appended to results/demo.
demo: $(STAMP)
	$(PY) -m services.experiment --text "$(TEXT)" --scenario $(SCENARIO) --world $(WORLD) --out results/demo

bench: $(STAMP)
	$(PY) -m bench

# kill -9 of every service in turn during a 40-trial run against a supervised mesh (make up's):
# restarts, aborted, retried and lost records (docs/faults.md). CHAOS_PORT: the mesh's port.
CHAOS_PORT ?= 7450
TRIALS ?= 40
chaos: $(STAMP)
	$(PY) -m services.experiment.chaos --trials $(TRIALS) --port $(CHAOS_PORT) --out results/chaos

clean:
	rm -rf .run results .pytest_cache .ruff_cache

eval-parser: $(STAMP)
	$(PY) -m services.parser.evaluation

eval-reasoner: $(STAMP)
	$(PY) -m services.experiment.grounding_eval

# Whole fetches on the natural descriptions of scenarios/examples/ and examples/homes/ (in
# one process), in the paper's home and every home a record names.
NATURAL ?= $(wildcard scenarios/examples/*.jsonl scenarios/examples/homes/*.jsonl)
EVERY_HOME = scenarios/homes:scenarios/homes/generated:scenarios/homes/heldout:scenarios/homes/heldout/generated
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
eval-homes: $(STAMP)
	$(PY) -m services.experiment.homes_eval --homes $(HOMES) --limit $(LIMIT) --out results/homes

# The README's key table and docs/protocol.md, from deploy/graph.yaml.
docs: $(STAMP)
	$(PY) -m shared.graph_docs
