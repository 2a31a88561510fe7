# multigrasp: the grasp detection service on the shipped default model, CPU only.
#   docker build -t multigrasp .          (`make image`: buildah where no Docker engine runs)
#   docker run -p 8000:8000 multigrasp                      # one worker
#   docker run -p 8000:8000 -e MULTIGRASP_WORKERS=2 multigrasp
# Every setting is an environment variable MULTIGRASP_* (README: settings table).
# Slim: the base install only (what serving needs: no PyBullet, matplotlib, Ray, open3d or
# training code), CPU-only torch, no compilers, pip, caches, headers or test suites. Every
# request field works here: mesh obstacles are checked by the compiled box–triangle test
# (multigrasp.mesh_collision), object segments by scipy's DBSCAN (multigrasp.segments).

# ---- stage 1: a virtual environment with pinned, CPU-only wheels --------------------------
FROM python:3.11-slim AS build
# Where torch comes from. PyPI's default torch wheel bundles CUDA (GBs), so the default is
# PyTorch's CPU index; scripts/build-image.sh passes a local wheel folder where that index
# cannot be reached (e.g. --build-arg TORCH_PIP_ARGS="--find-links /wheels").
ARG TORCH_PIP_ARGS="--index-url https://download.pytorch.org/whl/cpu"
ENV PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1 \
    PYTHONDONTWRITEBYTECODE=1
# binutils: `strip`, for this stage only
# hadolint ignore=DL3008
RUN apt-get update \
 && apt-get install -y --no-install-recommends binutils \
 && rm -rf /var/lib/apt/lists/*
RUN python -m venv /opt/venv
ENV PATH=/opt/venv/bin:$PATH
# hadolint ignore=SC2086,DL3013
RUN pip install $TORCH_PIP_ARGS torch==2.13.0 \
 && python -c "import torch; assert torch.version.cuda is None, 'torch is a CUDA build: use a CPU index'"
WORKDIR /src
COPY pyproject.toml README.md ./
COPY service ./service
COPY client ./client
# The base install (torch==2.13.0 is already satisfied). Then drop what serving never loads:
# pip itself, the simulator and training packages (their verbs name the extra they need),
# torch's C++ headers, test suites and test binaries, and every package's test folders; and
# the static symbol tables of the three largest libraries (~120 MB; their dynamic symbols,
# all that loading and calling them uses, stay).
RUN pip install . \
 && pip uninstall -y pip setuptools wheel \
 && sp=/opt/venv/lib/python3.11/site-packages \
 && rm -rf "$sp"/multigrasp/sim "$sp"/multigrasp/train \
      "$sp"/torch/include "$sp"/torch/test "$sp"/torch/share \
      "$sp"/torch/lib/libtorchbind_test.so "$sp"/torch/lib/libaoti_custom_ops.so \
      "$sp"/torch/lib/libbackend_with_compiler.so "$sp"/torch/lib/libjitbackend_test.so \
 && find "$sp"/torch/bin -mindepth 1 ! -name torch_shm_manager -delete \
 && strip --strip-unneeded "$sp"/torch/lib/libtorch_cpu.so "$sp"/torch/lib/libtorch_python.so \
      "$sp"/llvmlite/binding/libllvmlite.so \
 && find "$sp" -depth -type d \( -name __pycache__ -o -name tests \) -exec rm -rf {} +

# ---- stage 2: runtime, non-root, model baked in -------------------------------------------
FROM python:3.11-slim AS runtime
# libgomp: numba's OpenMP threading layer (torch and scipy bring their own runtimes).
# hadolint ignore=DL3008
RUN apt-get update \
 && apt-get install -y --no-install-recommends libgomp1 \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/* /var/log/apt /var/log/dpkg.log \
 && useradd --system --uid 10001 --user-group --home-dir /app --shell /usr/sbin/nologin multigrasp
COPY --from=build /opt/venv /opt/venv
# Compile the numba kernels once at build time (the cache is reused when the host CPU matches,
# recompiled into the same writable directory when it does not): the detection core's, the
# mesh obstacles' box–triangle test, and the `paper` network's FPS + kNN grouping and fused
# gathers (one forward of an untrained net).
# These runs also leave the bytecode of the modules serving imports (the service's, torch's),
# so a cold start does not compile them again.
RUN NUMBA_CACHE_DIR=/opt/numba-cache /opt/venv/bin/python -c "from multigrasp.detect import warm_up; warm_up()" \
 && NUMBA_CACHE_DIR=/opt/numba-cache /opt/venv/bin/python -c "from multigrasp.mesh_collision import warm_up; warm_up()" \
 && NUMBA_CACHE_DIR=/opt/numba-cache /opt/venv/bin/python -c "import torch; from multigrasp.network import build_model; net = build_model('paper', 5).eval(); torch.inference_mode()(net)(torch.rand(2, 1024, 3) * 0.05)" \
 && /opt/venv/bin/python -c "import multigrasp.cli, multigrasp.commands.serve, multigrasp.service.app, uvicorn.main" \
 && chown -R 10001:10001 /opt/numba-cache
WORKDIR /app
COPY --chown=root:root models/ /app/models/
# numba's kernel cache needs a writable directory for the non-root user; passive OpenMP
# waiting and high malloc thresholds for CPU inference (multigrasp.commands.serve.CPU_ENV
# sets the same outside the image).
ENV PATH=/opt/venv/bin:$PATH \
    PYTHONUNBUFFERED=1 \
    NUMBA_CACHE_DIR=/opt/numba-cache \
    OMP_WAIT_POLICY=PASSIVE \
    MALLOC_MMAP_THRESHOLD_=1073741824 \
    MALLOC_TRIM_THRESHOLD_=1073741824 \
    MULTIGRASP_HOST=0.0.0.0 \
    MULTIGRASP_PORT=8000 \
    MULTIGRASP_MODEL_PATH=/app/models/default.pt \
    MULTIGRASP_WORKERS=1 \
    MULTIGRASP_LOG_JSON=true
USER 10001:10001
EXPOSE 8000
HEALTHCHECK --interval=15s --timeout=3s --start-period=60s --retries=3 \
    CMD ["python", "-c", "import os, urllib.request; urllib.request.urlopen('http://127.0.0.1:%s/healthz' % os.environ.get('MULTIGRASP_PORT', '8000'), timeout=2)"]
ENTRYPOINT ["multigrasp", "serve"]
