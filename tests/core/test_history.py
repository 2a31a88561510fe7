"""Grasp history: a recent failure lowers the same grasp's probability, nothing else.

Pure tests of :mod:`multigrasp.history` on hand-made frames (the real gripper's palm offsets),
then the same rule through the live service over HTTP (conftest's ``server``: a real model),
through the SDK (sync and async, a :class:`Grasp` from an earlier result as the failure) and
through ``multigrasp detect --failed``; malformed entries get a 422 naming the field.
"""

from __future__ import annotations

import asyncio
import json

import httpx
import numpy as np
import pytest
from helpers.server import json_request
from multigrasp.errors import InputError
from multigrasp.gripper import load_gripper
from multigrasp.history import DEFAULT_FACTOR, MAX_FAILURES, apply, from_failures, matches
from scipy.spatial.transform import Rotation

SPEC = load_gripper()
PINCHER = SPEC.type_index("pincher")
C0 = np.array([0.05, -0.02, 0.06])
R0 = np.array([[1.0, 0, 0], [0, -1, 0], [0, 0, -1]])  # approach straight down, closing along world x


def _turn(rot: np.ndarray, axis: int, deg: float) -> np.ndarray:
    """``rot`` turned by ``deg`` about its own column ``axis`` (0 closing, 1 axis, 2 approach)."""
    return rot @ Rotation.from_rotvec(np.radians(deg) * np.eye(3)[axis]).as_matrix()


def _failure(c=C0, rot=R0, t=PINCHER):
    """A failure as the service returned it: the palm pose of candidate (c, rot) for type t."""
    return SPEC.palm_pose(np.asarray(c, float), rot, t), SPEC.type_names[t]


def _history(*failures, **kw):
    return from_failures(list(failures), SPEC.type_names, SPEC.palm_offsets, **kw)


# candidates around the failure: (position, rotation, lowered for the failure's type?)
CANDIDATES = [
    (C0, R0, True),  # the failed grasp itself
    (C0 + [0.012, 0.0, 0.0], _turn(R0, 0, 12.0), True),  # 1.2 cm and 12° away: the same grasp
    (C0, _turn(R0, 2, 180.0), True),  # flipped about the approach: GEN's sign choice, the same frame
    (C0, _turn(R0, 2, 170.0), True),  # the flip, 10° off
    (C0 + [0.05, 0.0, 0.0], R0, False),  # 5 cm away: another spot
    (C0, _turn(R0, 0, 45.0), False),  # the same spot approached from 45° away
    (C0, _turn(R0, 2, 90.0), False),  # the 90° sibling GEN makes at every point: closes across the other axis
]


def test_a_failure_lowers_same_type_candidates_near_it_and_nothing_else():
    pos = np.array([c for c, _, _ in CANDIDATES])
    rot = np.array([r for _, r, _ in CANDIDATES])
    lowered = np.array([x for _, _, x in CANDIDATES])
    scores = np.random.default_rng(0).uniform(0.2, 0.9, (len(pos), SPEC.n_types))
    h = _history(_failure())
    np.testing.assert_allclose(
        h.points[0], C0, atol=1e-12
    )  # the candidate point, recovered from the palm pose
    out, n = apply(scores, pos, rot, h)
    expected = scores.copy()
    expected[lowered, PINCHER] *= DEFAULT_FACTOR
    np.testing.assert_allclose(out, expected, rtol=0, atol=1e-15)
    assert n == lowered.sum()
    # the other types are untouched at every candidate, the failed one included
    others = [t for t in range(SPEC.n_types) if t != PINCHER]
    np.testing.assert_array_equal(out[:, others], scores[:, others])


def test_the_failures_own_type_is_what_matters():
    """A failed basic power grasp says nothing about a pincher at the same pose."""
    power = SPEC.type_index("basic_power")
    h = _history(_failure(t=power))
    m = matches(C0[None], R0[None], SPEC.n_types, h)
    assert m[0, power] == 1 and m[0].sum() == 1


def test_each_matching_failure_multiplies_once_and_feasible_limits_the_count():
    h = _history(_failure(), _failure(c=C0 + [0.005, 0, 0]), factor=0.5)
    scores = np.full((1, SPEC.n_types), 0.8)
    out, n = apply(scores, C0[None], R0[None], h)
    assert out[0, PINCHER] == pytest.approx(0.8 * 0.25)
    assert n == 1  # one pair lowered (twice)
    _, n = apply(scores, C0[None], R0[None], h, feasible=np.zeros((1, SPEC.n_types), bool))
    assert n == 0  # an infeasible pair cannot be returned, so it is not counted
    out, n = apply(scores, C0[None], R0[None], _history(_failure(), factor=1.0))
    np.testing.assert_array_equal(out, scores)
    assert n == 0


def test_radius_and_angle_are_the_limits():
    near = C0 + [0.015, 0.0, 0.0]
    assert matches(near[None], R0[None], SPEC.n_types, _history(_failure(), radius=0.02))[0, PINCHER] == 1
    assert matches(near[None], R0[None], SPEC.n_types, _history(_failure(), radius=0.01))[0, PINCHER] == 0
    tilted = _turn(R0, 1, 30.0)
    assert matches(C0[None], tilted[None], SPEC.n_types, _history(_failure(), angle_deg=20))[0, PINCHER] == 0
    assert matches(C0[None], tilted[None], SPEC.n_types, _history(_failure(), angle_deg=35))[0, PINCHER] == 1


@pytest.mark.parametrize(
    ("failures", "kw", "field"),
    [
        ([(np.eye(4), "fist")], {}, "history.failures[0].type"),
        ([(np.eye(4), "pincher"), (np.eye(3), "pincher")], {}, "history.failures[1].pose"),
        (
            [(np.diag([1.0, 1, -1, 1]), "pincher")],
            {},
            "history.failures[0].pose",
        ),  # a reflection, not a rotation
        ([(np.eye(4), "pincher")] * (MAX_FAILURES + 1), {}, "history.failures"),
        ([(np.eye(4), "pincher")], {"factor": 1.5}, "history.factor"),
        ([(np.eye(4), "pincher")], {"angle_deg": 200.0}, "history.angle_deg"),
        ([(np.eye(4), "pincher")], {"radius": -0.01}, "history.radius"),
    ],
)
def test_malformed_failures_name_the_field(failures, kw, field):
    with pytest.raises(InputError) as e:
        _history(*failures, **kw)
    assert e.value.field == field


# ---- over HTTP -------------------------------------------------------------------------------------
# every (candidate, type) pair, so each pair's probability can be compared before and after
ASK = {"num_candidates": 200, "top_k": 10000, "min_probability": 0.0, "seed": 5, "ranking": "per_type"}


def _by_pair(grasps: list[dict]) -> dict[tuple[int, str], dict]:
    return {(g["candidate_index"], g["type"]): g for g in grasps}


def _frames(grasps: list[dict]) -> tuple[np.ndarray, np.ndarray]:
    pos = np.array([g["contact_point"] for g in grasps])
    rot = np.array([np.c_[g["closing"], g["axis"], g["approach"]] for g in grasps])
    return pos, rot


def _check_lowered(before: list[dict], after: list[dict], failed: list[dict]) -> int:
    """Every pair the rule matches comes back at factor^matches of its probability, every
    other pair unchanged (same seed: same candidates, same crops); returns how many were lowered."""
    h = from_failures([(f["pose"], f["type"]) for f in failed], SPEC.type_names, SPEC.palm_offsets)
    pos, rot = _frames(before)
    m = matches(pos, rot, SPEC.n_types, h)[np.arange(len(before)), [g["type_index"] for g in before]]
    a = _by_pair(after)
    assert set(a) == set(_by_pair(before))  # min_probability 0: nothing drops out
    for g, k in zip(before, m):
        got = a[(g["candidate_index"], g["type"])]["probability"]
        assert got == pytest.approx(g["probability"] * DEFAULT_FACTOR**k, rel=1e-5, abs=1e-7), (g["type"], k)
    return int((m > 0).sum())


def _pose_of(g: dict) -> dict:
    return {"position": g["pose"]["position"], "quaternion": g["pose"]["quaternion"]}


def test_over_http_a_failure_lowers_same_type_grasps_near_it_and_leaves_the_rest(server, scene):
    body = json_request(scene, **ASK)
    before = httpx.post(f"{server.url}/grasps", json=body, timeout=120).json()
    top = before["grasps"][0]
    failed = [{"pose": _pose_of(top), "type": top["type"]}]
    r = httpx.post(f"{server.url}/grasps", json={**body, "history": {"failures": failed}}, timeout=120)
    assert r.status_code == 200, r.text
    after = r.json()
    n = _check_lowered(before["grasps"], after["grasps"], failed)
    assert n >= 1  # at least the failed grasp itself
    assert after["counts"]["history_failures"] == 1 and after["counts"]["history_downweighted"] == n
    assert "history_failures" not in before["counts"]
    # the failed pair itself: half its probability; the same candidate's other types: unchanged
    a = _by_pair(after["grasps"])
    assert a[(top["candidate_index"], top["type"])]["probability"] == pytest.approx(
        top["probability"] / 2, rel=1e-5
    )
    same_spot = [
        g for g in before["grasps"] if g["candidate_index"] == top["candidate_index"] and g is not top
    ]
    for g in same_spot:
        assert a[(g["candidate_index"], g["type"])]["probability"] == pytest.approx(
            g["probability"], rel=1e-5
        )
    # the 4×4 form of the pose is the same failure
    as_matrix = [{"pose": top["pose"]["matrix"], "type": top["type"]}]
    again = httpx.post(
        f"{server.url}/grasps", json={**body, "history": {"failures": as_matrix}}, timeout=120
    ).json()
    assert again["counts"]["history_downweighted"] == n


def test_the_sdk_sends_an_earlier_results_grasp_as_a_failure_sync_and_async(server, scene):
    from multigrasp_client import AsyncGraspClient, GraspClient

    with GraspClient(server.url, timeout=120) as client:
        first = client.detect(scene["clouds"], scene["poses"], **ASK)
        failed = first.grasps[:2]
        second = client.detect(scene["clouds"], scene["poses"], failed_grasps=failed, **ASK)
        dropped = client.detect(
            scene["clouds"],
            scene["poses"],
            failed_grasps=failed,
            history_factor=0.0,
            history_radius=0.005,
            **{**ASK, "min_probability": 1e-9},
        )

    async def via_async():
        async with AsyncGraspClient(server.url, timeout=120) as client:
            return await client.detect(scene["clouds"], scene["poses"], failed_grasps=failed, **ASK)

    third = asyncio.run(via_async())
    as_json = [{"pose": _pose_of(g), "type": g["type"]} for g in first.raw["grasps"][:2]]
    n = _check_lowered(first.raw["grasps"], second.raw["grasps"], as_json)
    assert second.counts["history_failures"] == 2 and second.counts["history_downweighted"] == n >= 2
    assert [(g.candidate_index, g.type) for g in third] == [(g.candidate_index, g.type) for g in second]
    assert [g.probability for g in third] == pytest.approx([g.probability for g in second], rel=1e-5)
    # factor 0 removes the failed pairs themselves (min_probability > 0), a 5 mm radius little else
    gone = {(g.candidate_index, g.type) for g in failed}
    assert not gone & {(g.candidate_index, g.type) for g in dropped.grasps}
    assert dropped.counts["history_downweighted"] >= 2


@pytest.mark.parametrize(
    ("history", "field"),
    [
        ({"failures": [{"pose": [[1, 0, 0]], "type": "pincher"}]}, "history.failures[0].pose"),
        (
            {"failures": [{"pose": {"position": [0, 0, 0], "quaternion": [0, 0, 0, 0]}, "type": "pincher"}]},
            "history.failures[0].pose.quaternion",
        ),
        (
            {"failures": [{"pose": np.diag([1.0, 1, -1, 1]).tolist(), "type": "pincher"}]},
            "history.failures[0].pose",
        ),
        (
            {
                "failures": [
                    {"pose": np.eye(4).tolist(), "type": "pincher"},
                    {"pose": np.eye(4).tolist(), "type": "fist"},
                ]
            },
            "history.failures[1].type",
        ),
        ({"failures": [{"pose": np.eye(4).tolist()}]}, "history.failures[0].type"),
        (
            {"failures": [{"pose": np.eye(4).tolist(), "type": "pincher"}] * (MAX_FAILURES + 1)},
            "history.failures",
        ),
        ({"failures": [], "factor": 1.5}, "history.factor"),
        ({"failures": [], "factor": -0.1}, "history.factor"),
        ({"failures": [], "angle_deg": 181}, "history.angle_deg"),
        ({"failures": [], "radius": -1}, "history.radius"),
        ({"failures": [], "radious": 0.01}, "history.radious"),
    ],
)
def test_malformed_history_gets_a_422_naming_the_field(server, scene, history, field):
    r = httpx.post(f"{server.url}/grasps", json=json_request(scene, history=history), timeout=60)
    assert r.status_code == 422, r.text
    assert r.json()["error"]["field"] == field, r.json()


def test_the_sdk_rejects_a_failure_it_cannot_send():
    from multigrasp_client import build_options

    with pytest.raises(ValueError, match=r"failed_grasps\[0\]"):
        build_options(failed_grasps=["pincher"])
    with pytest.raises(ValueError, match=r"failed_grasps\[1\]\.pose"):
        build_options(failed_grasps=[(np.eye(4), "pincher"), (np.eye(3), "pincher")])
    opts = build_options(failed_grasps=[(np.eye(4), "pincher")], history_factor=0.25)
    assert opts["history"] == {"failures": [{"pose": np.eye(4).tolist(), "type": "pincher"}], "factor": 0.25}


def test_cli_detect_sends_failed_grasps_from_a_file_and_segments(server, scene, tmp_path, capsys):
    from multigrasp.cli import main

    scene_file = tmp_path / "scene.npz"
    np.savez(
        scene_file,
        **{f"points_{i}": c for i, c in enumerate(scene["clouds"])},
        **{f"camera_pose_{i}": p for i, p in enumerate(scene["poses"])},
    )
    first, second = tmp_path / "first.json", tmp_path / "second.json"
    common = [
        str(scene_file),
        "--url",
        server.url,
        "--k",
        "200",
        "--top-k",
        "50",
        "--seed",
        "5",
        "--timeout",
        "120",
    ]
    assert main(["detect", *common, "--out", str(first)]) == 0
    before = json.loads(first.read_text())
    failed = tmp_path / "failed.json"
    failed.write_text(json.dumps(before["grasps"][:1]))  # entries of a response, as they came
    assert main(["detect", *common, "--failed", str(failed), "--segments", "--out", str(second)]) == 0
    after = json.loads(second.read_text())
    assert after["counts"]["history_failures"] == 1 and after["counts"]["history_downweighted"] >= 1
    assert "segments" in after["counts"] and "segments" not in before["counts"]
    capsys.readouterr()
    failed.write_text(json.dumps([{"type": "pincher"}]))
    assert main(["detect", *common, "--failed", str(failed), "--out", str(second)]) == 2
    assert "--failed" in capsys.readouterr().err
