"""The client SDK against the live service: round trips, typed grasps, errors, retries."""

from __future__ import annotations

import asyncio
import socket
import threading
import time

import numpy as np
import pytest
from helpers.server import GUARD_KEY, AdmissionHold, json_request
from multigrasp_client import (
    AsyncGraspClient,
    ConnectionFailed,
    GraspClient,
    GraspResult,
    InvalidRequest,
    Unauthorized,
)

OPTS = {"num_candidates": 60, "top_k": 8, "seed": 5}


def test_round_trip_gives_typed_grasps(server, scene):
    with GraspClient(server.url) as client:
        assert client.health() and client.ready()
        result = client.detect(scene["clouds"], scene["poses"], **OPTS)
    assert isinstance(result, GraspResult) and 0 < len(result) <= 8
    best = result.best
    assert best is result[0] and best.probability == max(g.probability for g in result)
    for g in result:
        assert g.matrix.shape == (4, 4) and g.pregrasp_matrix.shape == (4, 4)
        np.testing.assert_allclose(g.matrix[:3, 3], g.position)
        np.testing.assert_allclose(g.matrix[:3, 2], g.approach, atol=1e-9)
        np.testing.assert_allclose(g.matrix[:3, 0], g.closing, atol=1e-9)
        # the pre-grasp is the grasp pose moved back along the approach, same orientation
        back = g.position - g.pregrasp_position
        assert np.dot(back, g.approach) > 0 and np.linalg.norm(np.cross(back, g.approach)) < 1e-6
        np.testing.assert_allclose(g.pregrasp_matrix[:3, :3], g.matrix[:3, :3], atol=1e-9)
        assert g.probabilities[g.type] == pytest.approx(g.probability)
        assert np.linalg.norm(g.quaternion) == pytest.approx(1.0)
    assert result.request_id and result.model_name and result.counts["points_in"] > 0


def test_binary_and_json_encodings_agree(server, scene):
    with GraspClient(server.url, encoding="npy") as a, GraspClient(server.url, encoding="json") as b:
        ra = a.detect(scene["clouds"], scene["poses"], **OPTS)
        rb = b.detect(scene["clouds"], scene["poses"], **OPTS)
    assert [(g.type, g.candidate_index, g.probability) for g in ra] == [
        (g.type, g.candidate_index, g.probability) for g in rb
    ]


def test_options_pass_through(server, scene):
    with GraspClient(server.url) as client:
        full = client.detect(scene["clouds"], scene["poses"], **OPTS)
        c = full.best.contact_point
        boxed = client.detect(
            scene["clouds"], scene["poses"], target_box=(c - 0.04, c + 0.04), grasp_types=["pincher"], **OPTS
        )
    assert len(boxed) > 0
    for g in boxed:
        assert g.type == "pincher"
        assert np.all(g.contact_point >= c - 0.04 - 1e-9) and np.all(g.contact_point <= c + 0.04 + 1e-9)


def test_async_client_round_trip(server, scene):
    async def go():
        async with AsyncGraspClient(server.url) as client:
            assert await client.ready()
            results = await asyncio.gather(
                *(client.detect(scene["clouds"], scene["poses"], **OPTS) for _ in range(2))
            )
            card = await client.model_card()
        return results, card

    (r1, r2), card = asyncio.run(go())
    assert [g.probability for g in r1] == [g.probability for g in r2]
    assert card["gripper"]["types"]


def test_errors_carry_the_server_message(server, scene):
    with GraspClient(server.url) as client, pytest.raises(InvalidRequest) as info:
        client.detect(scene["clouds"], scene["poses"], grasp_types=["claw"])
    err = info.value
    assert err.status == 422 and err.field == "grasp_types" and "pincher" in err.message
    assert err.request_id


def test_connection_errors_are_retried_then_raised():
    # a port held bound but not listening: connecting is refused for certain (a port merely
    # found free could be taken by another process before the client tries it)
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as held:
        held.bind(("127.0.0.1", 0))
        client = GraspClient(f"http://127.0.0.1:{held.getsockname()[1]}", retries=2, backoff=0.01)
        with pytest.raises(ConnectionFailed, match="3 tries"):
            client.detect([np.zeros((10, 3))], [np.eye(4)])
        client.close()
        once = GraspClient(f"http://127.0.0.1:{held.getsockname()[1]}", retries=0)
        with pytest.raises(ConnectionFailed, match="1 tries"):
            once.detect([np.zeros((10, 3))], [np.eye(4)])
        once.close()


@pytest.mark.parametrize("retries", [-1, 1.5, True, "3"])
def test_a_bad_retry_count_is_refused_up_front(retries):
    with pytest.raises(ValueError, match="retries must be an integer"):
        GraspClient("http://127.0.0.1:9", retries=retries)


def test_503_is_retried_until_served(guarded, scene):
    """Four robots at once on a one-slot service without a queue whose slot is held (by a
    request still sending its body, so the refusals are certain, not a race): every robot is
    refused and backs off, and once the slot frees every one gets its grasps, because the
    SDK retries on 503 (the server counted the rejections)."""
    import json

    import httpx
    from multigrasp.testing.metrics import metric_sum

    auth = {"Authorization": f"Bearer {GUARD_KEY}"}

    def overloads() -> float:
        text = httpx.get(f"{guarded.url}/metrics", headers=auth, timeout=60).text
        return metric_sum(text, "multigrasp_rejected_requests_total", reason="overload")

    results, errors = [], []

    def robot():
        try:
            # retries enough for four robots taking turns on one slot on a starved machine
            with GraspClient(
                guarded.url, api_key=GUARD_KEY, retries=2000, backoff=0.05, max_backoff=0.5, timeout=120
            ) as client:
                results.append(client.detect(scene["clouds"], scene["poses"], num_candidates=200, seed=1))
        except Exception as exc:  # noqa: BLE001 — collected and asserted below
            errors.append(exc)

    held = json.dumps(json_request(scene, num_candidates=60, seed=2)).encode()
    threads = [threading.Thread(target=robot, daemon=True) for _ in range(4)]
    with AdmissionHold(guarded.url, held, "application/json", 1, auth) as hold:
        hold.wait_admitted(guarded.url, auth)
        before = overloads()
        for t in threads:
            t.start()
        deadline = time.monotonic() + 300
        while overloads() - before < 4:  # refusals counted by the server while the slot is held
            assert time.monotonic() < deadline and not errors, errors
            time.sleep(0.05)
        assert hold.release() == [200]
    for t in threads:
        t.join(600)
    assert not errors and len(results) == 4
    assert len({tuple(g.probability for g in r) for r in results}) == 1


def test_wrong_key_raises_unauthorized(guarded, scene):
    with GraspClient(guarded.url, api_key="x" * 20) as client, pytest.raises(Unauthorized):
        client.detect(scene["clouds"], scene["poses"], **OPTS)


def test_detect_verb_writes_grasps_and_a_plot(server, scene, tmp_path):
    """``multigrasp detect SCENE.npz --url … --out … --plot …`` end to end."""
    import json

    from helpers.cli import run_cli, save_scene

    path = save_scene(tmp_path / "scene.npz", scene)
    out, png = tmp_path / "grasps.json", tmp_path / "grasps.png"
    r = run_cli(
        "detect",
        str(path),
        "--url",
        server.url,
        "--out",
        str(out),
        "--plot",
        str(png),
        "--k",
        "60",
        "--top-k",
        "5",
        "--seed",
        "5",
    )
    assert r.returncode == 0, r.stdout + r.stderr
    body = json.loads(out.read_text())
    assert 0 < len(body["grasps"]) <= 5
    assert body["grasps"][0]["type"] in r.stdout
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20_000
    bad = run_cli("detect", str(tmp_path / "missing.npz"), "--url", server.url, timeout=120)
    assert bad.returncode == 2 and "missing.npz" in bad.stderr


def test_readme_example_runs_against_the_live_service(server, capsys):
    """The snippet in client/README.md, verbatim but for the URL, on the bundled example scene."""
    import re

    from helpers.paths import ROOT

    text = (ROOT / "client" / "README.md").read_text()
    code = re.search(r"```python\n(.*?)```", text, re.DOTALL).group(1)
    code = code.replace("http://127.0.0.1:8000", server.url)
    namespace: dict = {}
    import os

    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        exec(compile(code, "client/README.md", "exec"), namespace)  # noqa: S102 — our own README
    finally:
        os.chdir(cwd)
    result = namespace["result"]
    assert 0 < len(result) <= 5 and namespace["best"] is result[0]
    printed = capsys.readouterr().out.splitlines()
    assert len(printed) == len(result) and printed[0].startswith(result[0].type)


def test_client_needs_only_numpy_and_httpx(tmp_path):
    """``pip install ./client`` on a robot: importing and using the SDK pulls in neither the
    server package nor torch, open3d, fastapi or pydantic; and it builds as its own wheel."""
    import subprocess
    import sys

    from helpers.paths import ROOT

    code = (
        "import sys, numpy as np, multigrasp_client as m\n"
        "m.encode_request([np.zeros((3, 3))], [np.eye(4)], m.build_options(top_k=1, table='auto'))\n"
        "bad = sorted(k for k in sys.modules if k.split('.')[0] in "
        "('multigrasp', 'torch', 'open3d', 'fastapi', 'pydantic', 'scipy', 'msgpack'))\n"
        "print(','.join(bad))\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=False)
    assert r.returncode == 0 and r.stdout.strip() == "", r.stdout + r.stderr
    w = subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            "--no-deps",
            "--no-build-isolation",
            "-q",
            "-w",
            str(tmp_path),
            str(ROOT / "client"),
        ],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert w.returncode == 0, w.stderr
    wheels = list(tmp_path.glob("multigrasp_client-*.whl"))
    assert len(wheels) == 1
    import zipfile

    names = zipfile.ZipFile(wheels[0]).namelist()
    assert "multigrasp_client/client.py" in names and not any(n.startswith("multigrasp/") for n in names)
    meta = next(n for n in names if n.endswith("METADATA"))
    requires = [
        ln
        for ln in zipfile.ZipFile(wheels[0]).read(meta).decode().splitlines()
        if ln.startswith("Requires-Dist")
    ]
    assert sorted(r.split()[1].split(">")[0] for r in requires) == ["httpx", "numpy"]
