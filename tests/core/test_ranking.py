"""Ranking (:mod:`multigrasp.ranking`): distinct poses, the approach cone, the tool frame.

Pure tests on hand-made and seeded random poses, then ``detect`` on a ray-cast scene with a
fixed scorer, then the live service over HTTP (conftest's ``server``: a real model), the SDK
(sync and async) and ``multigrasp detect`` with a plot.
"""

from __future__ import annotations

import asyncio
import json
from dataclasses import replace

import httpx
import numpy as np
import pytest
from helpers.scenes import views
from helpers.server import json_request
from multigrasp.detect import DetectOptions, detect
from multigrasp.errors import InputError
from multigrasp.gripper import load_gripper
from multigrasp.ranking import (
    ApproachCone,
    Suppression,
    as_tool_frame,
    frame_angles,
    pose_conflicts,
    select,
    suppress,
)
from multigrasp.testing.scenes import DEFAULT_OBJECTS, TABLE_PLANE
from scipy.spatial.transform import Rotation

SPEC = load_gripper()
CLOUDS, POSES = views(DEFAULT_OBJECTS, [(0.4, -0.6, 0.6), (-0.4, -0.6, 0.6)])
R0 = np.array([[1.0, 0, 0], [0, -1, 0], [0, 0, -1]])  # approach straight down, closing along x
TOOL = np.array(  # a TCP 12 cm beyond the palm along the approach, turned 30° about it
    [
        [np.cos(np.pi / 6), -np.sin(np.pi / 6), 0.0, 0.01],
        [np.sin(np.pi / 6), np.cos(np.pi / 6), 0.0, -0.02],
        [0.0, 0.0, 1.0, 0.12],
        [0.0, 0.0, 0.0, 1.0],
    ]
)


def _turn(rot: np.ndarray, axis: int, deg: float) -> np.ndarray:
    return rot @ Rotation.from_rotvec(np.radians(deg) * np.eye(3)[axis]).as_matrix()


def centred_scorer(crops: np.ndarray) -> np.ndarray:
    """Deterministic stand-in for the network: many points near the closing line score high,
    each type weighted differently so every column matters."""
    near = (np.abs(crops[..., 1]) < 0.02) & (np.abs(crops[..., 2]) < 0.03)
    return np.clip(near.mean(axis=1)[:, None] * 3 * np.linspace(0.6, 1.0, SPEC.n_types)[None], 0, 1)


def _random_poses(m: int, seed: int, spread: float = 0.05) -> tuple[np.ndarray, np.ndarray]:
    """m poses in a ``spread`` cube, their frames within ≈ 30° of three base frames: crowded,
    so many pairs are the same grasp under each rule tested."""
    rng = np.random.default_rng(seed)
    base = Rotation.random(3, random_state=seed).as_matrix()
    turn = Rotation.from_rotvec(rng.normal(0.0, 0.25, (m, 3))).as_matrix()
    return rng.uniform(-spread, spread, (m, 3)), base[np.arange(m) % 3] @ turn


# ---- pure ----------------------------------------------------------------------------------------
def test_frame_angle_counts_the_flip_about_the_approach_as_the_same_frame():
    others = np.array([R0, _turn(R0, 2, 180.0), _turn(R0, 2, 170.0), _turn(R0, 2, 90.0), _turn(R0, 0, 45.0)])
    np.testing.assert_allclose(frame_angles(R0[None], others)[0], [0.0, 0.0, 10.0, 90.0, 45.0], atol=1e-5)


def test_suppression_drops_the_same_grasp_and_keeps_different_ones():
    c0 = np.zeros(3)
    rows = [  # (position, rotation, kept?) in score order: the first is the best
        (c0, R0, True),
        (c0 + [0.012, 0, 0], _turn(R0, 0, 12.0), False),  # 1.2 cm and 12°: the same grasp
        (c0, _turn(R0, 2, 180.0), False),  # GEN's sign flip: the same frame
        (c0, _turn(R0, 2, 90.0), True),  # the 90° sibling closes across the other axis
        (c0, _turn(R0, 0, 30.0), True),  # the same spot, approached 30° away
        (c0 + [0.03, 0, 0], R0, True),  # 3 cm away: another spot
    ]
    pos = np.array([p for p, _, _ in rows])
    rot = np.array([r for _, r, _ in rows])
    kept = suppress(pos, rot, np.arange(len(rows)), Suppression(), limit=100)
    assert kept.tolist() == [i for i, (_, _, k) in enumerate(rows) if k]
    assert suppress(pos, rot, np.arange(len(rows)), Suppression(), limit=2).tolist() == [0, 3]
    # radius 0 / angle 0: one grasp per candidate, nothing suppressed
    assert suppress(pos, rot, np.arange(len(rows)), Suppression(0.0, 0.0), 100).tolist() == list(range(6))


@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("rule", [Suppression(), Suppression(0.04, 45.0), Suppression(0.01, 10.0)])
def test_no_two_returned_poses_are_within_the_radius_and_the_angle(seed, rule):
    """Seeded random poses, crowded so many are the same grasp: no pair kept is within both
    limits, and every pose dropped is the same grasp as a better one kept (greedy, best first)."""
    pos, rot = _random_poses(600, seed)
    scores = np.random.default_rng(seed).uniform(0, 1, (600, SPEC.n_types))
    scores[np.random.default_rng(seed + 9).uniform(size=scores.shape) < 0.3] = -np.inf  # infeasible pairs
    pairs = select(scores, pos, rot, top_k=10_000, ranking="distinct", rule=rule)
    rows = np.array([r for r, _ in pairs])
    assert len(rows) == len(set(rows.tolist())) and 0 < len(rows) < 600
    assert pose_conflicts(pos[rows], rot[rows], rule) == 0
    best = scores.max(axis=1)
    assert all(t == int(np.argmax(scores[r])) for r, t in pairs)  # the best type of each pose
    assert np.all(np.diff(best[rows]) <= 0)  # best first
    dist = np.linalg.norm(pos[:, None] - pos[rows][None], axis=-1)
    same = (dist <= rule.radius) & (frame_angles(rot, rot[rows]) <= rule.angle_deg + 1e-9)
    dropped = np.setdiff1d(np.flatnonzero(np.isfinite(best)), rows)
    for i in dropped:  # a better kept pose is the same grasp
        assert (same[i] & (best[rows] >= best[i])).any()


def test_per_type_is_every_finite_pair_by_score():
    pos, rot = _random_poses(50, 3)
    scores = np.random.default_rng(3).uniform(0, 1, (50, SPEC.n_types))
    scores[::3, 1:] = -np.inf
    pairs = select(scores, pos, rot, top_k=10_000, ranking="per_type")
    finite = np.argwhere(np.isfinite(scores))
    assert len(pairs) == len(finite)
    got = [scores[r, t] for r, t in pairs]
    assert got == sorted(got, reverse=True)
    assert select(scores, pos, rot, top_k=7, ranking="per_type") == pairs[:7]


def test_the_approach_cone_holds_exactly_the_frames_inside_it():
    rots = np.array([_turn(R0, 0, a) for a in (0.0, 10.0, 29.9, 30.1, 60.0, 180.0)])
    cone = ApproachCone(np.array([0.0, 0.0, -2.0]), 30.0).validated()  # any length
    assert cone.contains(rots).tolist() == [True, True, True, False, False, False]
    assert ApproachCone(np.array([0.0, 0.0, 1.0]), 180.0).contains(rots).all()


@pytest.mark.parametrize(
    ("options", "field"),
    [
        ({"ranking": "best"}, "ranking"),
        ({"suppression": Suppression(-0.01, 20.0)}, "suppression.radius"),
        ({"suppression": Suppression(0.02, 200.0)}, "suppression.angle_deg"),
        ({"approach": ApproachCone(np.zeros(3), 30.0)}, "approach.direction"),
        ({"approach": ApproachCone(np.array([0, 0, np.nan]), 30.0)}, "approach.direction"),
        ({"approach": ApproachCone(np.array([0.0, 0, -1]), -1.0)}, "approach.max_angle_deg"),
        ({"tool_frame": np.diag([2.0, 1, 1, 1])}, "tool_frame"),
        ({"tool_frame": ([0, 0, 0.1], [0, 0, 0, 0])}, "tool_frame.quaternion"),
        ({"tool_frame": ([0, 0, 150.0], [0, 0, 0, 1])}, "tool_frame.position"),  # millimetres sent as metres
    ],
)
def test_bad_ranking_options_name_the_field(options, field):
    with pytest.raises(InputError) as e:
        DetectOptions(**options).validated(SPEC)
    assert e.value.field == field


# ---- detect on a rendered scene -------------------------------------------------------------------
def _detect(**kw):
    # every feasible candidate scored (no budget): these tests compare whole lists
    base = {"num_candidates": 300, "table": TABLE_PLANE, "top_k": 10, "seed": 2, "max_scored": 0}
    return detect(CLOUDS, POSES, DetectOptions(**{**base, **kw}), SPEC, centred_scorer)


def test_detect_returns_distinct_poses_by_default_and_per_type_restores_the_pair_list():
    distinct, per_type = _detect(top_k=10_000), _detect(top_k=10_000, ranking="per_type")
    d = distinct.grasps
    assert len(d) > 10 and len({g.candidate_index for g in d}) == len(d)
    pos, rot = np.array([g.position for g in d]), np.array([g.rotation for g in d])
    assert pose_conflicts(pos, rot, Suppression()) == 0
    # per_type: every feasible (candidate, type) pair, best first — the paper's list
    prop = per_type.proposal
    scores = centred_scorer(prop.crops)
    pairs = np.argwhere(prop.mask[prop.crop_index])
    assert len(per_type.grasps) == len(pairs) == per_type.counts["after_types"]
    probs = [g.probability for g in per_type.grasps]
    assert probs == sorted(probs, reverse=True)
    assert sorted(probs) == sorted(scores[r, t] for r, t in pairs)
    # the per-type list repeats poses: the distinct one is the best type of each, minus the suppressed
    assert len({g.candidate_index for g in per_type.grasps}) < len(per_type.grasps)
    best = {}
    for g in per_type.grasps:
        best.setdefault(g.candidate_index, g)
    rows = list(prop.crop_index)
    for g in d:
        assert best[g.candidate_index].type_index == g.type_index
        assert best[g.candidate_index].probability == g.probability
        # the pose's types: of its own row and of the rows the finger placement split it into
        same = [
            i
            for i in rows
            if prop.candidates.point_index[i] == prop.candidates.point_index[g.candidate_index]
            and np.array_equal(prop.candidates.rotations[i], g.rotation)
        ]
        feasible = [t for t in range(SPEC.n_types) if prop.mask[same, t].any()]
        assert np.flatnonzero(g.feasible).tolist() == feasible and g.type_index in feasible
        own = scores[rows.index(g.candidate_index)]
        for t in range(SPEC.n_types):
            where = [i for i in same if prop.mask[i, t]]
            want = own[t] if prop.mask[g.candidate_index, t] or not where else scores[rows.index(where[0]), t]
            assert g.probabilities[t] == want
    # the top_k prefix of the full distinct list
    assert [g.candidate_index for g in _detect().grasps] == [g.candidate_index for g in d[:10]]


def test_an_approach_cone_excludes_every_grasp_outside_it_before_scoring():
    cone = ApproachCone(np.array([0.0, 0.0, -1.0]), 25.0)
    free, coned = (
        _detect(top_k=10_000, ranking="per_type"),
        _detect(top_k=10_000, ranking="per_type", approach=cone),
    )
    cos = np.cos(np.radians(25.0))
    assert coned.grasps and all(g.rotation[:, 2] @ [0, 0, -1] >= cos - 1e-12 for g in coned.grasps)
    assert any(g.rotation[:, 2] @ [0, 0, -1] < cos for g in free.grasps)  # the cone has work to do
    # outside the cone nothing is cropped or scored: the pairs left are the free run's inside the cone
    inside = {(g.candidate_index, g.type_index) for g in free.grasps if g.rotation[:, 2] @ [0, 0, -1] >= cos}
    assert {(g.candidate_index, g.type_index) for g in coned.grasps} == inside
    assert coned.counts["after_approach_cone"] == len(inside) < free.counts["after_types"]
    assert coned.counts["scored"] < free.counts["scored"]
    assert "after_approach_cone" not in free.counts
    # a cone nothing lies in: no grasp, the counts say where they went
    up = _detect(approach=ApproachCone(np.array([0.0, 0.0, 1.0]), 10.0), max_retries=0)
    assert up.grasps == [] and up.counts["after_approach_cone"] == 0


def test_the_tool_frame_composes_with_the_palm_pose_exactly(tmp_path):
    plain, tooled = _detect(), _detect(tool_frame=TOOL)
    assert [g.candidate_index for g in plain.grasps] == [g.candidate_index for g in tooled.grasps]
    for g in plain.grasps:  # no tool frame: the TCP is the palm frame
        np.testing.assert_array_equal(g.tool_pose, g.palm_pose)
        np.testing.assert_array_equal(g.tool_pregrasp_pose, g.pregrasp_pose)
    for g in tooled.grasps:
        np.testing.assert_array_equal(g.tool_pose, g.palm_pose @ TOOL)
        np.testing.assert_array_equal(g.tool_pregrasp_pose, g.pregrasp_pose @ TOOL)
    # the same tool frame as position + quaternion, and as the gripper spec's optional [tool] default
    quat = Rotation.from_matrix(TOOL[:3, :3]).as_quat()
    pq = _detect(tool_frame=(TOOL[:3, 3], quat))
    np.testing.assert_allclose(pq.grasps[0].tool_pose, tooled.grasps[0].tool_pose, atol=1e-12)
    toml = tmp_path / "with_tool.toml"
    toml.write_text(
        SPEC.raw_text + f"\n[tool]\nposition = {TOOL[:3, 3].tolist()}\nquaternion = {quat.tolist()}\n"
    )
    spec = load_gripper(toml)
    np.testing.assert_allclose(spec.tool_frame, TOOL, atol=1e-12)
    opts = DetectOptions(num_candidates=300, table=TABLE_PLANE, top_k=10, seed=2)
    by_spec = detect(CLOUDS, POSES, opts, spec, centred_scorer).grasps[0]
    np.testing.assert_array_equal(by_spec.tool_pose, by_spec.palm_pose @ spec.tool_frame)
    override = detect(CLOUDS, POSES, replace(opts, tool_frame=np.eye(4)), spec, centred_scorer)
    np.testing.assert_array_equal(
        override.grasps[0].tool_pose, override.grasps[0].palm_pose
    )  # the request wins
    assert as_tool_frame(None).tolist() == np.eye(4).tolist()


def test_the_plot_frames_the_grasps_not_stray_points(tmp_path):
    from multigrasp.plot import VIEW_MARGIN, plot_grasps, view_bounds

    res = _detect(top_k=4)
    pts = res.proposal.scene.points
    stray = np.array([[1.2, -0.9, 0.4], [-1.0, 1.1, -0.8]])  # sensor flyers a metre away
    corners = np.array([g.position for g in res.grasps])
    lo, hi = view_bounds(np.r_[pts, stray], corners)
    np.testing.assert_allclose(lo, corners.min(axis=0) - VIEW_MARGIN)
    np.testing.assert_allclose(hi, corners.max(axis=0) + VIEW_MARGIN)
    # no grasps: the robust extent of the points, a handful of flyers do not move it
    lo2, hi2 = view_bounds(np.r_[pts, stray])
    assert np.all(hi2 - lo2 < np.ptp(pts, axis=0) + 2 * VIEW_MARGIN + 1e-9)
    png = plot_grasps(np.r_[pts, stray], res.grasps, SPEC, tmp_path / "g.png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# ---- over HTTP and the SDK ---------------------------------------------------------------------------
ASK = {"num_candidates": 200, "top_k": 10_000, "seed": 5, "max_scored": 0}  # whole lists: no budget


def _post(server, body: dict) -> dict:
    r = httpx.post(f"{server.url}/grasps", json=body, timeout=120)
    assert r.status_code == 200, r.text
    return r.json()


def _pose_key(g: dict) -> tuple:
    return tuple(g["contact_point"] + g["closing"] + g["axis"] + g["approach"])


def _frames(grasps: list[dict]) -> tuple[np.ndarray, np.ndarray]:
    pos = np.array([g["contact_point"] for g in grasps]).reshape(-1, 3)
    rot = np.array([np.c_[g["closing"], g["axis"], g["approach"]] for g in grasps]).reshape(-1, 3, 3)
    return pos, rot


def test_over_http_distinct_is_the_suppressed_best_type_of_each_pose_of_the_per_type_list(server, scene):
    distinct = _post(server, json_request(scene, **ASK))["grasps"]
    per_type = _post(server, json_request(scene, ranking="per_type", **ASK))["grasps"]
    assert len({g["candidate_index"] for g in distinct}) == len(distinct) > 5
    assert pose_conflicts(*_frames(distinct), Suppression()) == 0
    # from the per-type list: each pose's best type, best first (ties: candidate order), then greedy suppression
    by_pose: dict[tuple, list[dict]] = {}  # a sampled point and frame (the placement may split it into rows)
    for g in per_type:
        by_pose.setdefault(_pose_key(g), []).append(g)
    assert len(by_pose) < len(per_type)  # the per-type list repeats poses
    best = sorted((v[0] for v in by_pose.values()), key=lambda g: (-g["probability"], g["candidate_index"]))
    kept = suppress(*_frames(best), np.arange(len(best)), Suppression(), len(best))
    assert [(g["candidate_index"], g["type"]) for g in distinct] == [
        (best[i]["candidate_index"], best[i]["type"]) for i in kept
    ]
    for g in distinct:  # every type's probability at the pose, the feasible ones named, best first
        same = by_pose[_pose_key(g)]
        assert g["feasible_types"] == [x["type"] for x in same] and g["feasible_types"][0] == g["type"]
        assert set(g["probabilities"]) == set(SPEC.type_names)
        for x in same:
            assert g["probabilities"][x["type"]] == pytest.approx(x["probability"], rel=1e-5)
    # a wider suppression keeps fewer, and still none within it
    wide = _post(server, json_request(scene, suppression={"radius": 0.05, "angle_deg": 60}, **ASK))["grasps"]
    assert 0 < len(wide) < len(distinct)
    assert pose_conflicts(*_frames(wide), Suppression(0.05, 60.0)) == 0


def test_over_http_the_cone_and_the_tool_frame(server, scene):
    cone = {"direction": [0.0, 0.0, -1.0], "max_angle_deg": 35.0}
    body = json_request(scene, approach=cone, tool_frame=TOOL.tolist(), ranking="per_type", **ASK)
    out = _post(server, body)
    free = _post(server, json_request(scene, ranking="per_type", **ASK))
    cos = np.cos(np.radians(35.0))
    assert out["grasps"] and all(np.dot(g["approach"], [0, 0, -1]) >= cos - 1e-9 for g in out["grasps"])
    assert any(np.dot(g["approach"], [0, 0, -1]) < cos for g in free["grasps"])
    assert (
        out["counts"]["after_approach_cone"] == len(out["grasps"])
        and out["counts"]["scored"] < free["counts"]["scored"]
    )
    for g in out["grasps"]:
        np.testing.assert_array_equal(
            np.array(g["tool_pose"]["matrix"]), np.array(g["pose"]["matrix"]) @ TOOL
        )
        np.testing.assert_array_equal(
            np.array(g["tool_pregrasp"]["matrix"]), np.array(g["pregrasp"]["matrix"]) @ TOOL
        )
        np.testing.assert_allclose(g["tool_pose"]["position"], np.array(g["tool_pose"]["matrix"])[:3, 3])
    for g in free["grasps"]:  # no tool frame: the TCP pose is the palm pose
        assert g["tool_pose"] == g["pose"] and g["tool_pregrasp"] == g["pregrasp"]


@pytest.mark.parametrize(
    ("extra", "field"),
    [
        ({"ranking": "best"}, "ranking"),
        ({"suppression": {"radius": -1}}, "suppression.radius"),
        ({"approach": {"direction": [0, 0, 0]}}, "approach.direction"),
        ({"approach": {"direction": [0, 0, -1], "max_angle_deg": 200}}, "approach.max_angle_deg"),
        ({"approach": {"max_angle_deg": 30}}, "approach.direction"),
        ({"tool_frame": [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}, "tool_frame"),
        ({"tool_frame": {"position": [0, 0, 0.1], "quaternion": [0, 0, 0, 0]}}, "tool_frame.quaternion"),
        ({"tool_frame": {"position": [0, 0, 1e308], "quaternion": [0, 0, 0, 1]}}, "tool_frame.position"),
    ],
)
def test_over_http_bad_ranking_options_are_a_422_naming_the_field(server, scene, extra, field):
    r = httpx.post(f"{server.url}/grasps", json=json_request(scene, num_candidates=20, **extra), timeout=120)
    assert r.status_code == 422, r.text
    assert r.json()["error"]["field"] == field


def test_the_sdk_sends_the_ranking_options_sync_and_async(server, scene):
    from multigrasp_client import AsyncGraspClient, GraspClient

    quat = Rotation.from_matrix(TOOL[:3, :3]).as_quat()
    kw = {"num_candidates": 200, "top_k": 15, "seed": 5}
    with GraspClient(server.url, timeout=120) as client:
        distinct = client.detect(scene["clouds"], scene["poses"], **kw)
        per_type = client.detect(scene["clouds"], scene["poses"], ranking="per_type", **kw)
        robot = client.detect(
            scene["clouds"],
            scene["poses"],
            approach=((0, 0, -1), 35.0),
            tool_frame=(TOOL[:3, 3], quat),
            distinct_radius=0.03,
            distinct_angle_deg=30.0,
            **kw,
        )

    async def via_async():
        async with AsyncGraspClient(server.url, timeout=120) as client:
            return await client.detect(scene["clouds"], scene["poses"], ranking="per_type", **kw)

    again = asyncio.run(via_async())
    assert [(g.candidate_index, g.type) for g in again] == [(g.candidate_index, g.type) for g in per_type]
    assert len({g.candidate_index for g in distinct}) == len(distinct)
    assert len({g.candidate_index for g in per_type}) < len(per_type)
    for g in distinct:
        assert g.feasible_types[0] == g.type and all(t in g.probabilities for t in g.feasible_types)
        assert [t for t, _ in g.alternatives()] == list(g.feasible_types[1:])
        np.testing.assert_array_equal(g.tool_matrix, g.matrix)
    assert robot.grasps and all(g.approach @ [0, 0, -1] >= np.cos(np.radians(35.0)) - 1e-9 for g in robot)
    assert (
        pose_conflicts(
            np.array([g.contact_point for g in robot]),
            np.array([g.matrix[:3, :3] for g in robot]),
            Suppression(0.03, 30.0),
        )
        == 0
    )
    tool = as_tool_frame((TOOL[:3, 3], quat))
    for g in robot:
        np.testing.assert_array_equal(g.tool_matrix, g.matrix @ tool)
        np.testing.assert_array_equal(g.tool_pregrasp_matrix, g.pregrasp_matrix @ tool)
    with pytest.raises(ValueError, match="ranking"):
        GraspClient(server.url).detect(scene["clouds"], scene["poses"], ranking="best")


def test_the_detect_verb_prints_alternatives_and_the_tcp_and_frames_its_plot(server, scene, tmp_path):
    from helpers.cli import run_cli, save_scene

    path = save_scene(tmp_path / "scene.npz", scene)
    out, png = tmp_path / "grasps.json", tmp_path / "grasps.png"
    tool = [str(v) for v in TOOL.ravel()]
    args = ["detect", str(path), "--url", server.url, "--out", str(out), "--k", "200", "--seed", "5"]
    r = run_cli(*args, "--plot", str(png), "--approach", "0", "0", "-1", "35", "--tool-frame", *tool)
    assert r.returncode == 0, r.stdout + r.stderr
    body = json.loads(out.read_text())
    assert body["grasps"] and "TCP position" in r.stdout and "also feasible" in r.stdout
    g = body["grasps"][0]
    np.testing.assert_array_equal(np.array(g["tool_pose"]["matrix"]), np.array(g["pose"]["matrix"]) @ TOOL)
    x, y, z = g["tool_pose"]["position"]
    assert f"{x:+.3f} {y:+.3f} {z:+.3f}" in r.stdout
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    per_type = run_cli(*args, "--per-type", "--top-k", "10000", "--out", str(tmp_path / "p.json"))
    assert per_type.returncode == 0, per_type.stderr
    pairs = json.loads((tmp_path / "p.json").read_text())["grasps"]
    assert len({p["candidate_index"] for p in pairs}) < len(pairs)
    wide = run_cli(*args, "--distinct", "0.05", "60", "--top-k", "10000", "--out", str(tmp_path / "w.json"))
    assert wide.returncode == 0, wide.stderr
    spread = json.loads((tmp_path / "w.json").read_text())["grasps"]
    assert spread and pose_conflicts(*_frames(spread), Suppression(0.05, 60.0)) == 0
    assert pose_conflicts(*_frames(pairs), Suppression(0.05, 60.0)) > 0  # the rule had poses to drop


def test_the_client_readmes_robot_example_runs_against_the_live_service(server, capsys, monkeypatch):
    """client/README.md's second snippet (top-down, a TCP), after its first (the scene), verbatim
    but for the URL."""
    import re

    from helpers.paths import ROOT

    text = (ROOT / "client" / "README.md").read_text()
    first, robot = re.findall(r"```python\n(.*?)```", text, re.DOTALL)[:2]
    namespace: dict = {}
    monkeypatch.chdir(ROOT)
    for code in (first, robot):
        capsys.readouterr()
        code = code.replace("http://127.0.0.1:8000", server.url)
        exec(compile(code, "client/README.md", "exec"), namespace)  # noqa: S102 — our own README
    result, tcp = namespace["result"], namespace["tcp"]
    assert 0 < len(result) <= 5
    for g in result:
        assert g.approach @ [0, 0, -1] >= np.cos(np.radians(30.0)) - 1e-9
        np.testing.assert_array_equal(g.tool_matrix, g.matrix @ tcp)
    printed = capsys.readouterr().out.splitlines()
    assert len(printed) == len(result) and printed[0].startswith(result[0].type)
