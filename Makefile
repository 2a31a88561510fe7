# Two commands on a fresh machine: `make run` and `make test`.
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
MODEL  ?= models/default.pt
HOST   ?= 127.0.0.1
PORT   ?= 8000

.PHONY: run test install system lint image image-test image-clean

# System libraries: open3d needs libusb-1.0 and libgomp; the test suite runs a real Prometheus.
system:
	@bash scripts/install-system-deps.sh

$(STAMP): pyproject.toml client/pyproject.toml
	@$(MAKE) --no-print-directory system
	python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[sim,train,dev,cluster]'  # everything; serving alone needs only `pip install .`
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
	$(VENV)/bin/ruff format --check service client tests bench
	$(VENV)/bin/ruff check service client tests bench
	$(VENV)/bin/python -m pytest -q -p no:cacheprovider tests/test_architecture.py

# The serving image (docker if an engine answers, else buildah with a cached stand-in base).
IMAGE ?= multigrasp:0.1.0
image:
	bash scripts/build-image.sh $(IMAGE)

# Builds the image from the repo, runs it, checks it against the host (tests/deploy/test_image.py).
image-test: install
	timeout --kill-after=60 25m $(VENV)/bin/python -m pytest -q -m image tests/deploy/test_image.py

# vfs storage copies every layer: drop the built images and containers (keeps the cached base).
image-clean:
	-buildah --storage-driver vfs rm --all
	-buildah --storage-driver vfs rmi --prune
	-buildah --storage-driver vfs rmi $(IMAGE)

# The page's browser libraries (three.js + OrbitControls, fflate), versions pinned by
# web/package-lock.json, bundled into the package so the service needs no npm or network at
# run time. The bundle is committed: run this after changing web/ and commit the result.
UI_VENDOR := service/multigrasp/service/ui/static/vendor
.PHONY: ui
ui:
	cd web && npm ci --no-audit --no-fund
	web/node_modules/.bin/esbuild web/vendor.js --bundle --format=esm --minify --legal-comments=eof \
	  --target=es2020 --outfile=$(UI_VENDOR)/vendor.js
	cat web/node_modules/three/LICENSE web/node_modules/fflate/LICENSE > $(UI_VENDOR)/LICENSES.txt
