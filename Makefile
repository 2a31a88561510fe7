# Two commands on a fresh machine: `make run` and `make test`.
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
MODEL  ?= models/default.pt
HOST   ?= 127.0.0.1
PORT   ?= 8000

.PHONY: run test install system lint

# System libraries: open3d needs libusb-1.0 and libgomp; the test suite runs a real Prometheus.
system:
	@bash scripts/install-system-deps.sh

$(STAMP): pyproject.toml client/pyproject.toml
	@$(MAKE) --no-print-directory system
	python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[dev,cluster]'  # cluster: Ray, for the --ray test
	touch $(STAMP)

install: $(STAMP)

run: install
	@if [ -f $(MODEL) ]; then \
	  $(VENV)/bin/multigrasp serve --host $(HOST) --port $(PORT) --model $(MODEL); \
	else \
	  echo "no shipped model at $(MODEL) yet: proposing candidates on the bundled example scene"; \
	  $(VENV)/bin/multigrasp propose service/multigrasp/examples/scene.npz --k 400 --out candidates.json --plot candidates.png; \
	fi

test: install
	# a hard ceiling under CI's 90 minutes, so a hang shows up as a failure with its output
	timeout --kill-after=60 75m $(VENV)/bin/python -m pytest -q

lint: install
	$(VENV)/bin/ruff check service client tests bench
