"""The container image, built from this repository and run for real (``make image-test``).

No Docker daemon runs on these machines, so the image is built by ``scripts/build-image.sh``
with buildah (vfs storage, chroot isolation, the stand-in ``python:3.11-slim`` base cached by
that script) and run with ``buildah run`` on the host's network: the image's own ENTRYPOINT,
ENV, USER and HEALTHCHECK, read from the built image. The test

* builds the image (a clear failure naming the step when buildah is missing or a step fails);
* checks it holds the base install only (no PyBullet, matplotlib, Ray, tqdm, sim or train
  code), a CPU-only torch, no pip or compiler;
* starts it, waits for /readyz, sends the README's SDK example and compares the grasps with
  those of the same model served on the host; checks the server runs as uid 10001; runs the
  image's HEALTHCHECK command inside it;
* every documented request field works in it: the example with a triangle-mesh obstacle and
  with ``segments`` (neither PyBullet nor open3d is in the image) answers as on the host;
* checks the verbs that need an extra say which one;
* stops it with SIGTERM while a request is in flight: the request completes, the process
  exits 0 and its log says so;
* removes its containers and the image (vfs copies every layer), keeping the cached base.

Deselected from ``make test`` (``-m 'not image'``); ``.ci/run`` runs ``make image-test``.
``MULTIGRASP_IMAGE=TAG`` runs the checks on an image built before (kept afterwards).
Timings are printed (and written to ``$MULTIGRASP_IMAGE_REPORT`` as JSON when set, which
``bench/image.py`` does), never asserted.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import threading
import time
from pathlib import Path

import httpx
import numpy as np
import psutil
import pytest
from helpers.paths import ROOT
from helpers.server import SERVER_ENV, json_lines, start_server
from multigrasp.net import free_port

pytestmark = [pytest.mark.image, pytest.mark.timeout(2400)]

TAG = "localhost/multigrasp:image-test"
BUILD_TIMEOUT_S = 1500
MIN_FREE_GB = 12  # vfs: the build's stages, the image and a working container are full copies
EXAMPLE = ROOT / "service" / "multigrasp" / "examples" / "scene.npz"
REPORT: dict = {}


def buildah(*args: str, timeout: float = 300, check: bool = True) -> subprocess.CompletedProcess:
    r = subprocess.run(
        ["buildah", "--storage-driver", "vfs", *args],
        capture_output=True,
        text=True,
        timeout=timeout,
        check=False,
    )
    if check and r.returncode != 0:
        pytest.fail(f"buildah {' '.join(args[:2])} failed ({r.returncode}): {r.stderr[-2000:]}")
    return r


def _write_report() -> None:
    path = os.environ.get("MULTIGRASP_IMAGE_REPORT")
    if path:
        Path(path).write_text(json.dumps(REPORT, indent=2))


@pytest.fixture(scope="module")
def image():
    """The image built from the working tree; removed afterwards. ``MULTIGRASP_IMAGE=TAG``
    tests an image already built (by ``make image``) instead, and keeps it."""
    if shutil.which("buildah") is None:
        pytest.fail(
            "buildah is not installed: apt-get install -y buildah debootstrap (no Docker daemon runs here)"
        )
    given = os.environ.get("MULTIGRASP_IMAGE")
    if given:
        REPORT["image_size"] = json.loads(buildah("images", "--json", given).stdout)[0]["size"]
        yield given
        _write_report()
        return
    free_gb = shutil.disk_usage(ROOT).free / 1e9
    if free_gb < MIN_FREE_GB:
        pytest.fail(
            f"only {free_gb:.1f} GB free on {ROOT}; the vfs build needs ~{MIN_FREE_GB} GB "
            "(`make image-clean` drops old images and containers)"
        )
    t0 = time.monotonic()
    try:
        r = subprocess.run(
            ["bash", str(ROOT / "scripts" / "build-image.sh"), TAG],
            cwd=ROOT,
            env={**os.environ, "ENGINE": "buildah"},
            capture_output=True,
            text=True,
            timeout=BUILD_TIMEOUT_S,
            check=False,
        )
    except subprocess.TimeoutExpired as exc:
        pytest.fail(
            f"the image build took over {BUILD_TIMEOUT_S} s; last output:\n{(exc.stderr or b'')[-3000:]}"
        )
    if r.returncode != 0:
        steps = [line for line in r.stderr.splitlines() if line.startswith("build-image:")]
        pytest.fail(
            f"the image build failed ({r.returncode}): {steps[-1] if steps else ''}\n{r.stderr[-4000:]}"
        )
    REPORT["build_s"] = round(time.monotonic() - t0, 1)
    info = json.loads(buildah("images", "--json", TAG).stdout)[0]
    REPORT["image_size"] = info["size"]
    print(f"\nimage {TAG}: {info['size']}, built in {REPORT['build_s']} s")
    yield TAG
    buildah("rmi", "--force", TAG, check=False)
    _write_report()


class Container:
    """``buildah run`` of the image's ENTRYPOINT in a working container of it (host network)."""

    def __init__(self, image: str, log_path: Path, env: dict[str, str]):
        self.image, self.log_path, self.env = image, log_path, env
        self.config = json.loads(buildah("inspect", "--type", "image", image).stdout)["Docker"]["config"]
        self.name = buildah("from", "--pull=never", image).stdout.strip()
        self.port = int(env["MULTIGRASP_PORT"])
        self.url = f"http://127.0.0.1:{self.port}"
        self.proc: subprocess.Popen | None = None

    def run(self, *argv: str, timeout: float = 120) -> subprocess.CompletedProcess:
        """A command inside this container, as the image's USER, with the image's and our env."""
        envs = [a for k, v in self.env.items() for a in ("--env", f"{k}={v}")]
        return buildah(
            "run",
            "--isolation",
            "chroot",
            "--network",
            "host",
            *envs,
            self.name,
            "--",
            *argv,
            timeout=timeout,
            check=False,
        )

    def start(self) -> float:
        """Start the ENTRYPOINT; returns seconds until /readyz answered 200."""
        envs = [a for k, v in self.env.items() for a in ("--env", f"{k}={v}")]
        cmd = [
            "buildah",
            "--storage-driver",
            "vfs",
            "run",
            "--isolation",
            "chroot",
            "--network",
            "host",
            *envs,
            self.name,
            "--",
            *self.config["Entrypoint"],
            *(self.config.get("Cmd") or []),
        ]
        t0 = time.monotonic()
        with open(self.log_path, "wb") as log:
            self.proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
        deadline = t0 + 300
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                pytest.fail(
                    f"the container exited with {self.proc.returncode}:\n{self.log_path.read_text()[-3000:]}"
                )
            try:
                if httpx.get(f"{self.url}/readyz", timeout=2).status_code == 200:
                    return time.monotonic() - t0
            except httpx.HTTPError:
                pass
            time.sleep(0.25)
        pytest.fail(f"the container was not ready after 300 s:\n{self.log_path.read_text()[-3000:]}")

    def server_process(self) -> psutil.Process:
        """The service's own process (a host process under buildah's chroot helper)."""
        for child in psutil.Process(self.proc.pid).children(recursive=True):
            cmd = child.cmdline()
            if cmd and "serve" in cmd and "buildah" not in Path(cmd[0]).name:
                return child
        raise AssertionError("no multigrasp process under buildah run")

    def logs(self) -> list[dict]:
        return json_lines(self.log_path)

    def remove(self) -> None:
        """Stop what still runs (the service first: killing buildah alone would orphan it),
        then delete the working container."""
        if self.proc is not None and self.proc.poll() is None:
            procs = psutil.Process(self.proc.pid).children(recursive=True)
            for p in procs:
                p.terminate()
            _, alive = psutil.wait_procs(procs, timeout=30)
            for p in alive:
                p.kill()
            try:
                self.proc.wait(30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(30)
        buildah("rm", self.name, check=False)


def container_env() -> dict[str, str]:
    return {**SERVER_ENV, "MULTIGRASP_PORT": str(free_port())}


@pytest.fixture(scope="module")
def container(image, tmp_path_factory):
    c = Container(image, tmp_path_factory.mktemp("image") / "container.log", container_env())
    try:
        REPORT.setdefault("cold_start_to_ready_s", []).append(round(c.start(), 2))
        print(f"\ncold start to /readyz: {REPORT['cold_start_to_ready_s'][-1]} s")
        yield c
    finally:
        c.remove()


# a triangle-mesh wall through the middle of the example's table: it blocks some approaches
WALL = {
    "type": "mesh",
    "vertices": [[-0.3, 0.0, 0.0], [0.3, 0.0, 0.0], [0.3, 0.0, 0.3], [-0.3, 0.0, 0.3]],
    "faces": [[0, 1, 2], [0, 2, 3]],
}


def detect_example(url: str, **options):
    from multigrasp_client import GraspClient

    scene = np.load(EXAMPLE)
    with GraspClient(url, timeout=300) as client:
        return client.detect(
            [scene["points_0"], scene["points_1"]],
            [scene["camera_pose_0"], scene["camera_pose_1"]],
            top_k=5,
            seed=0,
            **options,
        )


@pytest.fixture(scope="module")
def host(tmp_path_factory):
    """The same model served on this machine (the full install), to compare answers with."""
    server = start_server(ROOT / "models" / "default.pt", tmp_path_factory.mktemp("host"))
    yield server
    server.stop()


def assert_same_grasps(inside, outside) -> None:
    assert len(inside) == len(outside) > 0
    assert [g.type for g in inside] == [g.type for g in outside]
    np.testing.assert_allclose([g.probability for g in inside], [g.probability for g in outside], atol=1e-4)
    np.testing.assert_allclose(
        np.stack([g.matrix for g in inside]), np.stack([g.matrix for g in outside]), atol=1e-5
    )


def test_image_holds_the_base_install_only(container):
    probe = (
        "import importlib.util as u, json, shutil, torch; "
        "print(json.dumps({'present': [m for m in ('pybullet', 'matplotlib', 'ray', 'tqdm', 'open3d', 'multigrasp.sim', "
        "'multigrasp.train', 'pip') if u.find_spec(m.split('.')[0]) and u.find_spec(m)], "
        "'tools': [t for t in ('gcc', 'cc', 'g++', 'make', '/opt/venv/bin/pip') if shutil.which(t)], "
        "'cuda': torch.version.cuda, 'torch': torch.__version__}))"
    )
    r = container.run("python", "-c", probe)
    assert r.returncode == 0, r.stderr
    found = json.loads(r.stdout.strip().splitlines()[-1])
    assert found["present"] == [] and found["tools"] == [], found
    assert found["cuda"] is None and found["torch"].startswith("2.13.0"), found
    r = container.run(
        "sh",
        "-c",
        "du -sm /opt/venv/lib/python3.11/site-packages/* | sort -rn | head -12; "
        "du -sm /usr /opt /app 2>/dev/null",
    )
    REPORT["largest"] = r.stdout.split("\n")
    print("\nlargest in the image (MB):\n" + r.stdout)


def test_container_serves_the_example_as_the_host_does(container, host):
    assert_same_grasps(detect_example(container.url), detect_example(host.url))


@pytest.mark.parametrize(
    "options",
    [{"obstacles": [WALL]}, {"segments": True}, {"obstacles": [WALL], "segments": {"eps": 0.012}}],
    ids=["mesh", "segments", "both"],
)
def test_mesh_obstacles_and_segments_work_in_the_image_as_on_the_host(container, host, options):
    """The image has neither PyBullet nor open3d (test above); these fields still answer 200,
    filter what they filter, and give the host's grasps and counts."""
    inside, outside = detect_example(container.url, **options), detect_example(host.url, **options)
    plain = detect_example(container.url)
    assert_same_grasps(inside, outside)
    counts = inside.counts
    assert counts == outside.counts
    if "obstacles" in options:  # the wall rejects candidates that the plain request keeps
        assert 0 < counts["after_scene"] < plain.counts["after_scene"]
    if "segments" in options:
        assert counts["segments"] > 1 and counts["after_segments"] < counts["after_scene"]


def test_container_runs_as_uid_10001(container):
    assert container.config["User"].split(":")[0] == "10001"
    uids = container.server_process().uids()
    assert (uids.real, uids.effective) == (10001, 10001)


def test_the_images_healthcheck_passes_inside_it(container):
    test = container.config["Healthcheck"]["Test"]
    assert test[0] == "CMD"
    r = container.run(*test[1:], timeout=60)
    assert r.returncode == 0, r.stderr


def test_verbs_that_need_an_extra_name_it(container):
    for argv, extra, package in (
        (["multigrasp", "datagen", "--shards", "1"], "sim", "pybullet"),
        (["multigrasp", "train"], "train", "tqdm"),
        (["multigrasp", "propose", "/app/x.npz", "--plot", "/tmp/x.png"], "sim", "matplotlib"),
    ):
        r = container.run(*argv)
        assert r.returncode == 2, (argv, r.stdout, r.stderr)
        assert f"[{extra}] extra" in r.stderr and package in r.stderr and "pip install" in r.stderr, r.stderr


def test_sigterm_drains_in_flight_requests_and_logs_the_exit(image, tmp_path):
    c = Container(image, tmp_path / "drain.log", container_env())
    try:
        REPORT.setdefault("cold_start_to_ready_s", []).append(round(c.start(), 2))
        server = c.server_process()
        results: list = []
        t = threading.Thread(target=lambda: results.append(detect_example(c.url)), daemon=True)
        t.start()
        deadline = time.monotonic() + 60
        while not any(
            conn.status == psutil.CONN_ESTABLISHED and conn.laddr and conn.laddr.port == c.port
            for conn in server.net_connections(kind="tcp")
        ):
            assert time.monotonic() < deadline, "the request never reached the container"
            time.sleep(0.01)
        server.send_signal(signal.SIGTERM)  # what `docker stop` sends the container's process
        t.join(300)
        assert results and len(results[0]) > 0  # the in-flight request completed
        rc = c.proc.wait(120)
        messages = [e.get("msg", "") for e in c.logs()]
        for said in (
            "Shutting down",
            "Waiting for application shutdown",
            "Application shutdown complete",
            "Finished server process",
        ):
            assert any(said in m for m in messages), (said, messages[-10:])
        # After its graceful shutdown uvicorn re-raises the SIGTERM it caught, so the process
        # ends "terminated" (Docker reports 143); buildah run reports that as its status 1.
        assert rc == 0 or "subprocess exited on terminated" in c.log_path.read_text(), rc
        r = c.run(*c.config["Healthcheck"]["Test"][1:], timeout=60)
        assert r.returncode != 0  # the health check does fail once the service is gone
    finally:
        c.remove()
