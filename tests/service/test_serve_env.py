"""``multigrasp serve`` outside the image gets the same CPU settings the image's ENV gives
(passive OpenMP waiting, high malloc thresholds), without overriding what the user set."""

from __future__ import annotations

import os
from pathlib import Path

from helpers.server import start_server


def _environ(pid: int) -> dict[str, str]:
    raw = Path(f"/proc/{pid}/environ").read_bytes().split(b"\0")
    return dict(item.decode().split("=", 1) for item in raw if b"=" in item)


def test_serve_sets_cpu_env_and_keeps_users_value(model_path, tmp_path, monkeypatch):
    for var in ("OMP_WAIT_POLICY", "MALLOC_MMAP_THRESHOLD_", "MALLOC_TRIM_THRESHOLD_"):
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setenv("MALLOC_TRIM_THRESHOLD_", "12345")  # the user's choice wins
    srv = start_server(model_path, tmp_path)
    try:
        env = _environ(srv.proc.pid)  # the same pid: the command re-executed itself
        assert env["OMP_WAIT_POLICY"] == "PASSIVE"
        assert env["MALLOC_MMAP_THRESHOLD_"] == str(1 << 30)
        assert env["MALLOC_TRIM_THRESHOLD_"] == "12345"
        assert os.environ.get("OMP_WAIT_POLICY") is None  # nothing leaked into the caller
    finally:
        srv.stop()


def test_mirror_average_setting_overrides_the_model_card(model_path, tmp_path, scene):
    """``MULTIGRASP_MIRROR_AVERAGE``: the operator trades the mirror pass's accuracy for half the
    score time; /model says what is in force, and the grasps change with it."""
    import httpx
    from multigrasp_client import GraspClient

    results = {}
    for value in ("true", "false"):
        srv = start_server(model_path, tmp_path / value, env={"MULTIGRASP_MIRROR_AVERAGE": value})
        try:
            card = httpx.get(f"{srv.url}/model", timeout=10).json()
            assert card["scorer"]["mirror_average"] is (value == "true")
            with GraspClient(srv.url) as client:
                res = client.detect(scene["clouds"], scene["poses"], num_candidates=200, seed=1)
            results[value] = [g.probability for g in res]
        finally:
            srv.stop()
    assert results["true"] and results["false"] and results["true"] != results["false"]
