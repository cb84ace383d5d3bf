# Fetch robot: every target sets up .venv first, so a fresh machine needs nothing else.
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
PORT ?= 7447
ROUTER ?= tcp/127.0.0.1:$(PORT)
ROBOT ?= robot1
# robots at once in make experiment: auto (four per CPU, at most one per trial) or N; make up
# serves robot1 for auto, else ROBOTS=N (robot1..robotN) or names joined with ','
ROBOTS ?= auto
UP_ROBOTS = $(if $(filter auto,$(ROBOTS)),1,$(ROBOTS))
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
# SECURE=1: the secure profile (docs/security.md): TLS on loopback, a user and password per
# service and person, the access-control list of deploy/graph.yaml. `make certs` makes it.
SECURE ?=
SECURE_DIR ?= .run/secure
CLI_USER ?= cli
CLI_USERS ?= $(CLI_USER)
ifeq ($(SECURE),1)
ROUTER := tls/127.0.0.1:$(PORT)
UP_SECURE := --secure $(SECURE_DIR)
EXP_SECURE := --secure $(SECURE_DIR)
STATUS_SECURE := --zenoh-config $(SECURE_DIR)/clients/runner.json5
ZENOH_CLI_CONFIG := --config $(SECURE_DIR)/clients/$(CLI_USER).json5
UP_NEEDS := certs
endif
export FETCH_ROUTER := $(ROUTER)
ROS2_KEYS ?= ros2dds
ROS2_NAMESPACE ?=
ROS2_ROBOT ?= $(ROBOT)
up ros2: export FETCH_ROS2_KEY_FORM = $(ROS2_KEYS)
up ros2: export FETCH_ROS2_NAMESPACE = $(ROS2_NAMESPACE)
up ros2: export FETCH_ROS2_ROBOT = $(ROS2_ROBOT)
MODE ?= paper
# the fetch-robot command (docs/cli.md), run from the checkout's .venv
CLI := $(PY) -m services.cli
# --router and --scenario only when given (make fetch PORT=... / SCENARIO=...); else the
# running mesh's own
ROUTER_ARG = $(if $(filter command line environment,$(origin ROUTER) $(origin PORT)),--router $(ROUTER))
SCENARIO_ARG = $(if $(filter command line environment,$(origin SCENARIO)),--scenario "$(SCENARIO)")
OUT_ARG = $(if $(OUT),--out "$(OUT)")
BUS = $(if $(ZENOH_CONFIG),--zenoh-config $(ZENOH_CONFIG),--router $(ROUTER))
ZENOH_CLI := $(VENV)/bin/zenoh --mode client $(if $(ZENOH_CONFIG),--config $(ZENOH_CONFIG),$(ZENOH_CLI_CONFIG) --cfg 'connect/endpoints:["$(ROUTER)"]') --cfg 'scouting/multicast/enabled:false'


.PHONY: help setup test lint format up down status logs fetch put replay view ros2 rosbag demo experiment bench clean eval-parser eval-reasoner eval-natural eval-homes docs certs chaos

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
# ROS2=1 also starts the ROS 2 bridge (docs/ros2.md); ROS2=robot starts, instead of the
# simulator, the node that drives a ROS 2 robot. ROS2_KEYS=ros2dds|rmw_zenoh,
# ROS2_NAMESPACE=<ns>, ROS_DOMAIN_ID=<id>, ROS2_ROBOT=<robot id>.
ROS2_UP = $(if $(filter robot,$(ROS2)),--with ros2_robot --without simulator,$(if $(ROS2),--with ros2))
## up: start the mesh in the background (PORT=7447 WORLD=... HOMES=... SCENARIO=fork;
##     ROBOTS=N|names (auto: robot1), SERVICES=, ROUTER_CONFIG=, ZENOH_CONFIG= (docs/hosts.md), SECURE=1, ROS2=1|robot,
##     PLACEMENT=off: no process placed on a core)
up: $(STAMP) $(UP_NEEDS)
	$(CLI) mesh up $(BUS) --port $(PORT) $(if $(SERVICES),--only "$(SERVICES)") \
	  $(if $(ROUTER_CONFIG),--router-config $(ROUTER_CONFIG)) \
	  --world $(WORLD) --homes $(HOMES) --scenario $(SCENARIO) --robots $(UP_ROBOTS) $(UP_SECURE) $(ROS2_UP) \
	  $(if $(PLACEMENT),--placement $(PLACEMENT))

## down: stop the mesh
down: $(STAMP)
	$(CLI) mesh down

## status: the mesh's router, home and scenario, and which services are alive
status: $(STAMP)
	$(CLI) mesh status $(if $(ZENOH_CONFIG),--zenoh-config $(ZENOH_CONFIG),$(ROUTER_ARG)) $(STATUS_SECURE)

## certs: development certificates, passwords and client files of the secure profile (kept
##        when they exist; CLI_USERS="ann bob" names the people who may send instructions)
certs: $(STAMP)
	$(PY) -m shared.secure create $(SECURE_DIR) --port $(PORT) $(foreach u,$(CLI_USERS),--cli-user $(u))

## logs: the last lines of every service log
logs: $(STAMP)
	$(CLI) mesh logs

## fetch: one fetch on the running mesh; prints the outcome, exits 0 only on success
##        (TEXT="..." SCENARIO=... MODE=paper|verified OUT=results/fetch)
fetch: $(STAMP)
	$(CLI) fetch "$(TEXT)" $(SCENARIO_ARG) --mode $(MODE) $(ROUTER_ARG) $(OUT_ARG) $(EXP_SECURE)

## put: publish TEXT as plain text with the real zenoh CLI (runs the mesh's scenario)
put: $(STAMP)
	$(ZENOH_CLI) put -k fetch/$(ROBOT)/instruction -v "$(TEXT)"

## replay: publish a recording's raw samples again, in order, into the Zenoh namespace
##         NAMESPACE (live services do not hear it), recorded again into REPLAY_OUT
##         (FILE=x.rrd SPEED=1.0; docs/replay.md)
replay: $(STAMP)
	@test -n "$(FILE)" || (echo "usage: make replay FILE=recording.rrd [SPEED=1.0]" && false)
	$(CLI) replay "$(FILE)" --speed $(SPEED) $(ROUTER_ARG) \
	  --namespace "$(NAMESPACE)" --record $(REPLAY_OUT) --world $(WORLD) --homes $(HOMES)

## ros2: the ROS 2 bridge in the foreground, beside a mesh that is up (ROS2=robot: the robot
##       role, with a mesh started without its simulator; docs/ros2.md)
ros2: $(STAMP)
	$(PY) -m services.ros2 --router $(ROUTER) $(if $(filter robot,$(ROS2)),--role robot)

## rosbag: a recording as a ROS 2 bag (/cmd_vel, /odom, /instruction)
##         (FILE=x.rrd OUT=<new dir> STORAGE=sqlite3|mcap)
STORAGE ?= sqlite3
rosbag: $(STAMP)
	@test -n "$(FILE)" -a -n "$(OUT)" || (echo "usage: make rosbag FILE=recording.rrd OUT=<new dir> [STORAGE=sqlite3|mcap]" && false)
	$(PY) -m services.ros2.bag "$(FILE)" "$(OUT)" --storage $(STORAGE)

## view: serve Rerun's web viewer (bundled in rerun-sdk, works offline) with one recording,
##       on 127.0.0.1 only; open the printed address in a browser (FILE=x.rrd VIEW_PORT=9090)
VIEW_PORT ?= 9090
VIEW_GRPC_PORT ?= 9876
view: $(STAMP)
	@test -n "$(FILE)" || (echo "usage: make view FILE=recording.rrd [VIEW_PORT=9090]" && false)
	@echo "viewer: http://127.0.0.1:$(VIEW_PORT)/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A$(VIEW_GRPC_PORT)%2Fproxy"
	$(VENV)/bin/rerun --web-viewer --bind 127.0.0.1 --web-viewer-port $(VIEW_PORT) --port $(VIEW_GRPC_PORT) "$(FILE)"

# The main job: the paper's experiment through the mesh on an embedded router, both modes.
## experiment: the paper's experiment through the mesh, both modes (ROBOTS=auto|N) -> results/experiment
experiment: $(STAMP) $(UP_NEEDS)
	$(CLI) experiment --corpus scenarios/corpus/fetch_corpus.jsonl --mode both --robots $(ROBOTS) --out results/experiment $(EXP_SECURE)

## demo: one fetch on its own embedded mesh (TEXT=... SCENARIO=...) -> results/demo
demo: $(STAMP) $(UP_NEEDS)
	$(CLI) experiment --text "$(TEXT)" --scenario $(SCENARIO) --world $(WORLD) --out results/demo $(EXP_SECURE)

## bench: timing figures, ratios within one run (not a test) -> results/bench/bench.{txt,json}
bench: $(STAMP)
	$(PY) -m bench

## chaos: kill -9 of every service in turn during a 40-trial run against a supervised mesh
##        (make up's): restarts, aborted, retried and lost records (docs/faults.md)
CHAOS_PORT ?= 7450
TRIALS ?= 40
chaos: $(STAMP)
	$(PY) -m services.experiment.chaos --trials $(TRIALS) --port $(CHAOS_PORT) --out results/chaos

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
EVERY_HOME = scenarios/homes:scenarios/homes/generated:scenarios/homes/heldout:scenarios/homes/heldout/generated:scenarios/homes/heldout/generated3:scenarios/homes/heldout/generated4:scenarios/homes/heldout/generated5:scenarios/homes/heldout/generated6:scenarios/homes/heldout/generated8:scenarios/homes/heldout/generated9:scenarios/homes/heldout/generated10:scenarios/homes/heldout/generated11:scenarios/homes/heldout/generated12:scenarios/homes/heldout/generated13:scenarios/homes/heldout/generated14:scenarios/homes/heldout/generated15:scenarios/homes/heldout/generated16:scenarios/homes/heldout/generated17:scenarios/homes/heldout/generated18:scenarios/homes/heldout/generated19:scenarios/homes/heldout/generated20:scenarios/homes/heldout/generated21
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
	$(PY) -m shared.secure deploy
