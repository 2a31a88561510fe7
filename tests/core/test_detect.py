"""propose() / detect(): the whole proposal side and the ranking, end to end."""

from __future__ import annotations

import json
import time

import numpy as np
import pytest
from helpers.scenes import views
from multigrasp import cli
from multigrasp.detect import DetectOptions, detect, propose
from multigrasp.errors import InputError
from multigrasp.gripper import load_gripper
from multigrasp.testing.scenes import DEFAULT_OBJECTS, TABLE_PLANE, Box, Sphere

SPEC = load_gripper()
EYES = [(0.4, -0.6, 0.6), (-0.4, -0.6, 0.6)]
CLOUDS, POSES = views(DEFAULT_OBJECTS, EYES)


def centred_scorer(crops: np.ndarray) -> np.ndarray:
    """A fixed, deterministic scorer standing in for the network (which is not part of
    the core): crops with many points near the closing line score high; each type gets
    a different weight so the ranking has to look at every column."""
    near = (np.abs(crops[..., 1]) < 0.02) & (np.abs(crops[..., 2]) < 0.03)
    frac = near.mean(axis=1)
    weights = np.linspace(0.6, 1.0, SPEC.n_types)
    return np.clip(frac[:, None] * 3 * weights[None], 0, 1)


def test_propose_runs_every_stage_and_reports_it():
    prop = propose(CLOUDS, POSES, DetectOptions(num_candidates=80, table=TABLE_PLANE), SPEC)
    rows = prop.counts["placed_rows"]  # the 80 sampled candidates, then their backed-off copies
    assert rows >= 80 and prop.candidates.positions.shape == (rows, 3)
    assert prop.mask.shape == (rows, SPEC.n_types)
    assert prop.crops.shape == (len(prop.crop_index), 1024, 3) and prop.crops.dtype == np.float32
    assert (
        np.all(prop.mask[prop.crop_index].any(axis=1))
        and not prop.mask[np.setdiff1d(np.arange(rows), prop.crop_index)].any()
    )
    for key in (
        "points_in",
        "after_workspace",
        "after_table",
        "after_voxel",
        "generated",
        "after_collision",
        "after_point_count",
        "after_scene",
        "rounds",
    ):
        assert key in prop.counts
    for key in ("assembly_ms", "gen_ms", "filters_ms", "tf_ms", "proposal_ms"):
        assert prop.timings[key] >= 0
    assert prop.rounds == 1 and 0 < prop.counts["after_scene"] < prop.counts["generated"]


def test_detect_ranks_feasible_pairs_by_probability():
    opts = DetectOptions(num_candidates=100, table=TABLE_PLANE, top_k=8, seed=4)
    res = detect(CLOUDS, POSES, opts, SPEC, centred_scorer)
    assert 0 < len(res.grasps) <= 8
    probs = [g.probability for g in res.grasps]
    assert probs == sorted(probs, reverse=True)
    feasible = res.proposal.mask
    for g in res.grasps:
        assert feasible[g.candidate_index, g.type_index]
        assert g.type_name == SPEC.type_names[g.type_index] and g.probabilities.shape == (SPEC.n_types,)
        assert np.allclose(g.palm_pose, SPEC.palm_pose(g.position, g.rotation, g.type_index, g.backoff))
        pre = SPEC.pregrasp_pose(g.position, g.rotation, g.type_index, g.backoff)
        assert np.allclose(g.pregrasp_pose, pre)
        # the palm sits d (+ the placement's back-off) behind the candidate point
        back = g.position - g.palm_pose[:3, 3]
        assert np.allclose(back, (SPEC.palm_offsets[g.type_index] + g.backoff) * g.rotation[:, 2])
    # the best grasp is the max entry of S over feasible pairs
    scores = centred_scorer(res.proposal.crops)
    s = np.where(feasible[res.proposal.crop_index], scores, -1)
    assert res.grasps[0].probability == pytest.approx(s.max())
    assert res.counts["returned"] == len(res.grasps) and res.timings["eval_ms"] >= 0


def test_the_proposal_time_leaves_out_eval_in_every_round():
    """``proposal_ms`` is the proposal side only (what a user compares with the ≤ 80 ms goal):
    with a scorer that takes a while, and the retries that a high threshold forces, the
    proposal and EVAL times add up to no more than the whole, whatever the machine's load."""

    def slow_unsure_scorer(crops: np.ndarray) -> np.ndarray:
        time.sleep(0.2)
        return np.full((len(crops), SPEC.n_types), 0.5)

    opts = DetectOptions(num_candidates=40, table=TABLE_PLANE, min_probability=0.9, max_retries=2)
    res = detect(CLOUDS, POSES, opts, SPEC, slow_unsure_scorer)
    t = res.timings
    assert res.rounds == 3 and t["eval_ms"] >= 3 * 200
    assert 0 < t["proposal_ms"] and t["proposal_ms"] + t["eval_ms"] <= t["total_ms"] + 1e-6


def test_grasp_type_subset_min_probability_and_same_seed():
    opts = DetectOptions(num_candidates=100, table=TABLE_PLANE, grasp_types=["pincher"], top_k=50, seed=1)
    res = detect(CLOUDS, POSES, opts, SPEC, centred_scorer)
    assert res.grasps and {g.type_name for g in res.grasps} == {"pincher"}
    again = detect(CLOUDS, POSES, opts, SPEC, centred_scorer)
    assert [(g.candidate_index, g.type_index, g.probability) for g in res.grasps] == [
        (g.candidate_index, g.type_index, g.probability) for g in again.grasps
    ]
    picky = detect(
        CLOUDS,
        POSES,
        DetectOptions(num_candidates=100, table=TABLE_PLANE, min_probability=0.5),
        SPEC,
        centred_scorer,
    )
    assert all(g.probability >= 0.5 for g in picky.grasps)


def test_nothing_feasible_gives_an_empty_result_whose_counts_say_why():
    speck = np.random.default_rng(0).normal(0, 0.001, (6, 3)) + [0.0, 0.0, 0.5]  # six points
    res = detect([speck], [np.eye(4)], DetectOptions(num_candidates=20, table=None), SPEC, centred_scorer)
    assert res.grasps == []
    assert res.counts["after_point_count"] == 0  # nothing between the fingers
    assert res.rounds == 3 and res.num_candidates == 80  # two retries, doubling k
    empty = detect(
        CLOUDS, POSES, DetectOptions(workspace=((5, 5, 5), (6, 6, 6)), table=None), SPEC, centred_scorer
    )
    assert empty.grasps == [] and empty.counts["after_workspace"] == 0


def test_target_mask_and_box_select_one_object():
    sphere = Sphere((0.0, 0.0, 0.05), 0.05)
    clouds, poses = views([sphere, Box((0.2, 0.0, 0.03), (0.03, 0.03, 0.03))], EYES)
    masks = []
    for c, p in zip(clouds, poses):
        world = c @ p[:3, :3].T + p[:3, 3]
        masks.append(np.linalg.norm(world - sphere.center, axis=1) < sphere.radius + 0.002)
    prop = propose(
        clouds, poses, DetectOptions(num_candidates=40, table=TABLE_PLANE, target_mask=masks), SPEC
    )
    assert np.all(
        np.linalg.norm(prop.candidates.sampled_points - sphere.center, axis=1) < sphere.radius + 0.005
    )
    box = ((0.15, -0.1, 0.0), (0.3, 0.1, 0.1))
    prop = propose(clouds, poses, DetectOptions(num_candidates=40, table=TABLE_PLANE, target_box=box), SPEC)
    assert np.all(prop.candidates.sampled_points[:, 0] > 0.15)


@pytest.mark.parametrize(
    ("options", "field"),
    [
        ({"grasp_types": ["claw"]}, "grasp_types"),
        ({"top_k": 0}, "top_k"),
        ({"num_candidates": 1}, "num_candidates"),
        ({"min_probability": 2.0}, "min_probability"),
        ({"obstacles": [{"type": "cone"}]}, "obstacles[0]"),
        ({"n_points": 0}, "n_points"),
        ({"max_retries": -1}, "max_retries"),
    ],
)
def test_bad_options_are_input_errors(options, field):
    with pytest.raises(InputError) as err:
        propose(CLOUDS, POSES, DetectOptions(**options), SPEC)
    assert err.value.field == field


def test_a_scorer_with_the_wrong_shape_is_caught():
    with pytest.raises(ValueError, match="scorer returned shape"):
        detect(
            CLOUDS,
            POSES,
            DetectOptions(num_candidates=40, table=TABLE_PLANE),
            SPEC,
            lambda c: np.zeros((1, 2)),
        )


def test_propose_command_writes_candidates_and_a_plot(tmp_path, capsys):
    scene = tmp_path / "scene.npz"
    np.savez(scene, points_0=CLOUDS[0], points_1=CLOUDS[1], camera_pose_0=POSES[0], camera_pose_1=POSES[1])
    out, png = tmp_path / "c.json", tmp_path / "c.png"
    rc = cli.main(
        ["propose", str(scene), "--k", "60", "--out", str(out), "--plot", str(png), "--table", "0,0,1,0"]
    )
    assert rc == 0 and png.stat().st_size > 20000
    doc = json.loads(out.read_text())
    assert len(doc["candidates"]) == doc["counts"]["placed_rows"] >= 60  # sampled, then backed-off rows
    assert [r["candidate"] for r in doc["candidates"][:60]] == list(range(60))
    assert doc["gripper"]["types"] == SPEC.type_names
    row = doc["candidates"][0]
    assert set(row["feasible"]) == set(SPEC.type_names) and len(row["quaternion"]) == 4
    for r in doc["candidates"]:
        for name, ok in r["feasible"].items():
            assert ok != bool(r["infeasible_because"].get(name))  # every infeasible pair says why
    feasible = {r["candidate"] for r in doc["candidates"] if any(r["feasible"].values())}
    assert len(feasible) == doc["counts"]["feasible_candidates"]
    bad = tmp_path / "bad.ply"
    bad.write_bytes(b"ply\nformat ascii 1.0\n")
    assert cli.main(["propose", str(bad), "--out", str(out)]) == 2
    assert "error" in capsys.readouterr().err


def test_propose_command_respects_declared_obstacles(tmp_path):
    scene = tmp_path / "scene.npz"
    np.savez(scene, points_0=CLOUDS[0], points_1=CLOUDS[1], camera_pose_0=POSES[0], camera_pose_1=POSES[1])
    slab = [{"type": "box", "center": [0.0, 0.0, 0.3], "half_extents": [0.5, 0.5, 0.01]}]  # a shelf above
    (tmp_path / "obst.json").write_text(json.dumps(slab))
    base = ["propose", str(scene), "--k", "60", "--table", "0,0,1,0"]
    assert cli.main([*base, "--out", str(tmp_path / "a.json")]) == 0
    assert (
        cli.main([*base, "--out", str(tmp_path / "b.json"), "--obstacles", str(tmp_path / "obst.json")]) == 0
    )
    free = json.loads((tmp_path / "a.json").read_text())["counts"]["after_scene"]
    shelf = json.loads((tmp_path / "b.json").read_text())
    assert shelf["counts"]["after_scene"] < free
    assert any(
        "scene_collision" in why for r in shelf["candidates"] for why in r["infeasible_because"].values()
    )


def test_plots_of_ranked_grasps_in_both_call_forms(tmp_path):
    from multigrasp.plot import plot_grasps

    res = detect(
        CLOUDS, POSES, DetectOptions(num_candidates=60, table=TABLE_PLANE, top_k=4), SPEC, centred_scorer
    )
    pts = res.proposal.scene.points
    a = plot_grasps(pts, res.grasps, SPEC, tmp_path / "a.png", title="top grasps")
    g = res.grasps
    b = plot_grasps(
        pts,
        np.array([x.position for x in g]),
        np.array([x.rotation for x in g]),
        np.array([x.type_index for x in g]),
        SPEC,
        tmp_path / "b.png",
        probabilities=np.array([x.probability for x in g]),
    )
    for png in (a, b):
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20000
