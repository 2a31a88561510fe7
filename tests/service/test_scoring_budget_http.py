"""``max_scored`` over real HTTP (conftest's live ``server``, a real model), through the SDK and
the ``multigrasp detect`` verb: the budget bounds the crops scored, ``0`` / null scores every
feasible candidate, the default is reported in ``counts``, and a bad value is a 422 that names
the field."""

from __future__ import annotations

import json

import httpx
import pytest
from helpers.cli import run_cli, save_scene
from helpers.server import json_request
from multigrasp.budget import DEFAULT_MAX_SCORED
from multigrasp_client import GraspClient

ASK = {"num_candidates": 300, "top_k": 10, "seed": 1, "max_retries": 0}


def _post(server, body: dict) -> httpx.Response:
    return httpx.post(f"{server.url}/grasps", json=body, timeout=120)


def _counts(server, scene, **options) -> dict:
    r = _post(server, json_request(scene, **ASK, **options))
    assert r.status_code == 200, r.text
    return r.json()["counts"]


def test_over_http_the_budget_bounds_the_crops_scored_and_zero_or_null_scores_all(server, scene):
    every, unbounded = _counts(server, scene, max_scored=0), _counts(server, scene, max_scored=None)
    assert every["not_scored_budget"] == unbounded["not_scored_budget"] == 0
    assert every["scored"] == unbounded["scored"] > 20
    for budget in (5, 20):
        got = _counts(server, scene, max_scored=budget)
        assert got["scored"] <= budget and got["scored"] + got["not_scored_budget"] == every["scored"]
        assert got["returned"] > 0
    default = _counts(server, scene)  # the documented default, counted the same way
    assert default["scored"] == min(DEFAULT_MAX_SCORED, every["scored"])
    assert default["scored"] + default["not_scored_budget"] == every["scored"]


@pytest.mark.parametrize("bad", [-1, 2.5, "8", True])
def test_over_http_a_negative_or_non_integer_budget_is_a_422_naming_the_field(server, scene, bad):
    r = _post(server, json_request(scene, **ASK, max_scored=bad))
    assert r.status_code == 422, r.text
    err = r.json()["error"]
    assert err["field"] == "max_scored", err


def test_the_sdk_sends_the_budget(server, scene):
    with GraspClient(server.url) as client:
        few = client.detect(scene["clouds"], scene["poses"], max_scored=6, **ASK)
        every = client.detect(scene["clouds"], scene["poses"], max_scored=0, **ASK)
    assert few.counts["scored"] <= 6 and len(few) > 0
    assert few.counts["scored"] + few.counts["not_scored_budget"] == every.counts["scored"]


def test_the_detect_verb_sends_the_budget_and_reports_a_bad_one(server, scene, tmp_path):

    path = save_scene(tmp_path / "scene.npz", scene)
    out = tmp_path / "g.json"
    args = ["detect", str(path), "--url", server.url, "--out", str(out), "--k", "300", "--seed", "1"]
    r = run_cli(*args, "--max-scored", "6")
    assert r.returncode == 0, r.stdout + r.stderr
    counts = json.loads(out.read_text())["counts"]
    assert counts["scored"] <= 6 < counts["scored"] + counts["not_scored_budget"]
    bad = run_cli(*args, "--max-scored", "-2")
    assert bad.returncode != 0 and "max_scored" in bad.stderr
