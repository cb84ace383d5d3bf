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
# Several hosts (docs/hosts.md): SERVICES="router parser reasoner" starts a subset;
# ZENOH_CONFIG is the services' client file, ROUTER_CONFIG the router's (all its endpoints).
SERVICES ?=
ZENOH_CONFIG ?=
ROUTER_CONFIG ?=
NAMESPACE ?= replay
REPLAY_OUT ?= results/replays
export FETCH_ROUTER := $(ROUTER)
BUS = $(if $(ZENOH_CONFIG),--zenoh-config $(ZENOH_CONFIG),--router $(ROUTER))
ZENOH_CLI := $(VENV)/bin/zenoh --mode client $(if $(ZENOH_CONFIG),--config $(ZENOH_CONFIG),--cfg 'connect/endpoints:["$(ROUTER)"]') --cfg 'scouting/multicast/enabled:false'


.PHONY: setup test lint format up down status logs fetch replay view demo experiment bench clean eval-parser eval-reasoner eval-natural eval-homes docs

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
up: $(STAMP)
	$(PY) -m services.mesh up $(BUS) $(if $(SERVICES),--only "$(SERVICES)") \
	  $(if $(ROUTER_CONFIG),--router-config $(ROUTER_CONFIG)) \
	  --world $(WORLD) --homes $(HOMES) --scenario $(SCENARIO)

down: $(STAMP)
	$(PY) -m services.mesh down

status: $(STAMP)
	$(PY) -m services.mesh status $(BUS)

logs: $(STAMP)
	$(PY) -m services.mesh logs

# Publish a description with the real zenoh command-line tool (plain UTF-8 is accepted).
fetch: $(STAMP)
	$(ZENOH_CLI) put -k fetch/$(ROBOT)/instruction -v "$(TEXT)"

# Publish a recording's raw samples again, in their original order, into the Zenoh namespace
# NAMESPACE (live services do not hear it), recorded again into REPLAY_OUT (docs/replay.md).
replay: $(STAMP)
	@test -n "$(FILE)" || (echo "usage: make replay FILE=recording.rrd [SPEED=1.0]" && false)
	$(PY) -m services.recorder.replay "$(FILE)" --speed $(SPEED) $(BUS) \
	  --namespace "$(NAMESPACE)" --record $(REPLAY_OUT) --world $(WORLD) --homes $(HOMES)

# Serve Rerun's web viewer (bundled in rerun-sdk, works offline) with one recording, on
# 127.0.0.1 only; open the printed address in a browser.
VIEW_PORT ?= 9090
VIEW_GRPC_PORT ?= 9876
view: $(STAMP)
	@test -n "$(FILE)" || (echo "usage: make view FILE=recording.rrd [VIEW_PORT=9090]" && false)
	@echo "viewer: http://127.0.0.1:$(VIEW_PORT)/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A$(VIEW_GRPC_PORT)%2Fproxy"
	$(VENV)/bin/rerun --web-viewer --bind 127.0.0.1 --web-viewer-port $(VIEW_PORT) --port $(VIEW_GRPC_PORT) "$(FILE)"

# The main job: the paper's experiment through the mesh on an embedded router, both modes.
ROBOTS ?= 1
experiment: $(STAMP)
	$(PY) -m services.experiment --corpus scenarios/corpus/fetch_corpus.jsonl --mode both --robots $(ROBOTS) --out results/experiment

# One fetch trial through the mesh: outcome, recording, record appended to results/demo.
demo: $(STAMP)
	$(PY) -m services.experiment --text "$(TEXT)" --scenario $(SCENARIO) --world $(WORLD) --out results/demo

bench: $(STAMP)
	$(PY) -m bench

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
