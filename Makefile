# fspk — `make run` flies the default scenario, `make test` runs the test suite.
# Both set up what is missing first (venv, ROS 2 Jazzy wheels, fspk_msgs, fspk), idempotently.

VENV    ?= .venv
PY      := $(VENV)/bin/python
STAMPS  := $(VENV)/.fspk
SCENARIO ?= config/scenarios/approach_engine_failure.yaml
# every section's node in one process: the same frames, bit for bit, as separate processes,
# 1.4x as fast on two cores (docs/performance.md); RUN_FLAGS= flies them one process each
RUN_FLAGS ?= --composed
MSG_SRC := fspk_msgs/CMakeLists.txt fspk_msgs/package.xml $(wildcard fspk_msgs/msg/*.msg fspk_msgs/srv/*.srv)
TF2_SRC := $(wildcard tools/interfaces/tf2_msgs/* tools/interfaces/tf2_msgs/msg/*.msg)

.PHONY: setup run test bench clean-venv
# the sources of the compiled kernels (fspk_core/numerics/compiled.py: KERNEL_SOURCES)
KERNEL_SRC := $(wildcard fspk_core/numerics/*.py fspk_aero/*.py fspk_airframe/*.py \
	fspk_autopilot/*.py fspk_cockpit/*.py fspk_engine/*.py fspk_gear/*.py \
	fspk_instruments/*.py fspk_visual/*.py)

setup: $(STAMPS)/kernels

$(PY):
	tools/make_venv.sh $(VENV)

$(STAMPS)/deps: tools/requirements.txt tools/requirements-ros.txt tools/fix_ros_cmake.py | $(PY)
	$(PY) -m pip install -q -r tools/requirements.txt -r tools/requirements-ros.txt
	$(PY) tools/fix_ros_cmake.py
	@mkdir -p $(STAMPS) && touch $@

$(STAMPS)/tf2: $(STAMPS)/deps $(TF2_SRC) tools/build_msgs.sh
	tools/build_msgs.sh $(VENV) tools/interfaces/tf2_msgs
	@touch $@

$(STAMPS)/msgs: $(STAMPS)/tf2 $(MSG_SRC) tools/build_msgs.sh
	tools/build_msgs.sh $(VENV)
	@touch $@

$(STAMPS)/project: $(STAMPS)/msgs pyproject.toml $(wildcard fspk_*/__init__.py)
	$(PY) -m pip install -q --no-deps --no-build-isolation -e .
	@touch $@

# every kernel compiled into its cache once, here, so that no run compiles one
$(STAMPS)/kernels: $(STAMPS)/project $(KERNEL_SRC)
	$(VENV)/bin/fspk compile
	@touch $@

run: setup
	$(VENV)/bin/fspk run $(RUN_FLAGS) $(SCENARIO)

test: setup
	$(PY) -m pytest -q -n 2 --dist loadgroup tests

# fspk bench's optional extra (JSBSim beside fspk's figures), installed by the set-up that
# needs it; without it fspk bench leaves the JSBSim figures out and says so
$(STAMPS)/bench: $(STAMPS)/project tools/requirements-bench.txt
	$(PY) -m pip install -q -r tools/requirements-bench.txt
	@touch $@

bench: $(STAMPS)/bench
	$(VENV)/bin/fspk bench

clean-venv:
	rm -rf $(VENV)
