# multigrasp: the grasp detection service on the shipped default model, CPU only.
#   docker build -t multigrasp .
#   docker run -p 8000:8000 multigrasp                      # one worker
#   docker run -p 8000:8000 -e MULTIGRASP_WORKERS=2 multigrasp
# Every setting is an environment variable MULTIGRASP_* (README: settings table).

# ---- stage 1: build a virtual environment with pinned, CPU-only wheels ------------------
FROM python:3.11-slim AS build
ENV PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1 \
    PYTHONDONTWRITEBYTECODE=1
RUN python -m venv /opt/venv
ENV PATH=/opt/venv/bin:$PATH
# CPU build of torch from PyTorch's CPU index first: PyPI's default wheel bundles CUDA (GBs).
RUN pip install --index-url https://download.pytorch.org/whl/cpu torch==2.13.0
WORKDIR /src
COPY pyproject.toml README.md ./
COPY service ./service
COPY client ./client
# torch==2.13.0 is already satisfied, so this pulls only the other pinned dependencies.
RUN pip install . && pip uninstall -y pip setuptools

# ---- stage 2: runtime, non-root, model baked in -------------------------------------------
FROM python:3.11-slim AS runtime
# open3d-cpu links libgomp, libusb-1.0 and (even headless) libGL/libEGL.
# hadolint ignore=DL3008
RUN apt-get update \
 && apt-get install -y --no-install-recommends libgomp1 libusb-1.0-0 libgl1 libegl1 \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 --user-group --home-dir /app --shell /usr/sbin/nologin multigrasp
COPY --from=build /opt/venv /opt/venv
# Compile the numba kernels once at build time (the cache is reused when the host CPU matches,
# recompiled into the same writable directory when it does not): the detection core's, and
# the `paper` network's FPS + kNN grouping and fused gathers (one forward of an untrained net).
RUN NUMBA_CACHE_DIR=/opt/numba-cache /opt/venv/bin/python -c "from multigrasp.detect import warm_up; warm_up()" \
 && NUMBA_CACHE_DIR=/opt/numba-cache /opt/venv/bin/python -c "import torch; from multigrasp.network import build_model; net = build_model('paper', 5).eval(); torch.inference_mode()(net)(torch.rand(2, 1024, 3) * 0.05)" \
 && chown -R 10001:10001 /opt/numba-cache
WORKDIR /app
COPY --chown=root:root models/ /app/models/
# numba's kernel cache and matplotlib need writable directories for the non-root user;
# passive OpenMP waiting and high malloc thresholds for CPU inference
# (multigrasp.commands.serve.CPU_ENV sets the same outside the image; ../shared/notes/pointconv-cpu.md).
ENV PATH=/opt/venv/bin:$PATH \
    PYTHONUNBUFFERED=1 \
    NUMBA_CACHE_DIR=/opt/numba-cache \
    MPLCONFIGDIR=/tmp/matplotlib \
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
