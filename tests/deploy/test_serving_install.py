"""The serving path stands on the base install: no simulator, plotting, Ray or training code.

The base install (pyproject.toml ``dependencies``) is what the container image holds, so the
service must never import what only the extras bring. Checked on a real service: uvicorn
serving the app on 127.0.0.1 in a fresh interpreter, the README's SDK example sent to it, then
that interpreter's ``sys.modules`` read. (The image test runs the same service where those
packages are not even installed, and checks the verbs that need them name their extra.)
"""

from __future__ import annotations

import json
import subprocess
import sys
import tomllib

from helpers.paths import ROOT
from helpers.server import SERVER_ENV

# modules only the extras install (open3d: dev, for a test fixture), and our sim / train packages. (Not tqdm: torch.hub imports
# it whenever it is installed, and the image test shows serving runs without it.)
EXTRA_ONLY = (
    "pybullet",
    "pybullet_data",
    "matplotlib",
    "ray",
    "open3d",
    "multigrasp.sim",
    "multigrasp.train",
)

SERVE_AND_DETECT = r"""
import json, os, sys, threading, time
import httpx, numpy as np, uvicorn
from multigrasp.net import free_port
from multigrasp.service.app import create_app
from multigrasp_client import GraspClient

port = free_port()
server = uvicorn.Server(uvicorn.Config(create_app, factory=True, host="127.0.0.1", port=port, log_level="warning"))
thread = threading.Thread(target=server.run, daemon=True)
thread.start()
deadline = time.monotonic() + 300
while True:
    try:
        if httpx.get(f"http://127.0.0.1:{port}/readyz", timeout=2).status_code == 200:
            break
    except httpx.HTTPError:
        pass
    if time.monotonic() > deadline or not thread.is_alive():
        sys.exit("the service did not become ready")
    time.sleep(0.2)
scene = np.load("service/multigrasp/examples/scene.npz")
with GraspClient(f"http://127.0.0.1:{port}") as client:
    result = client.detect([scene["points_0"], scene["points_1"]], [scene["camera_pose_0"], scene["camera_pose_1"]],
                           top_k=5, seed=0)
server.should_exit = True
thread.join(60)
print(json.dumps({"grasps": len(list(result)), "modules": sorted(sys.modules)}))
"""


def _loaded(names: list[str]) -> list[str]:
    return sorted({m for m in names for bad in EXTRA_ONLY if m == bad or m.startswith(bad + ".")})


def test_the_service_answers_without_importing_extras():
    env = {
        **SERVER_ENV,
        "MULTIGRASP_MODEL_PATH": str(ROOT / "models" / "default.pt"),
        "PATH": "/usr/bin:/bin",
    }
    r = subprocess.run(
        [sys.executable, "-c", SERVE_AND_DETECT],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    assert r.returncode == 0, r.stderr[-3000:]
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out["grasps"] > 0
    assert "multigrasp.detect" in out["modules"] and "torch" in out["modules"]  # it really served
    assert _loaded(out["modules"]) == [], "the serving process imported extras-only code"


def test_the_serve_command_imports_nothing_from_the_extras():
    """What ``multigrasp serve`` imports before uvicorn starts (``python -X importtime``)."""
    r = subprocess.run(
        [sys.executable, "-X", "importtime", "-c", "import multigrasp.cli, multigrasp.commands.serve"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert r.returncode == 0, r.stderr
    imported = [
        line.rsplit("|", 1)[-1].strip() for line in r.stderr.splitlines() if line.startswith("import time:")
    ]
    assert "multigrasp.commands.serve" in imported
    assert _loaded(imported) == []


def test_the_base_install_lists_no_extras_only_package():
    """pyproject.toml: the base dependencies hold none of the extras' packages."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    base = {dep.split("==")[0].split("[")[0].strip().lower() for dep in project["dependencies"]}
    extras = project["optional-dependencies"]
    assert {"sim", "train", "dev", "cluster"} <= set(extras)
    for name in ("sim", "train", "cluster"):
        only = {dep.split("==")[0].split("[")[0].strip().lower() for dep in extras[name]}
        assert not base & only, (name, base & only)
