"""Object-aware candidates: DBSCAN segments of the table-free cloud, and the filter
that rejects a (candidate, type) whose closing volume holds points of two objects.

Real components: ray-cast depth views of two boxes on a table, the real assembly (table
removal, 3 mm voxels), the DBSCAN of ``multigrasp.segments`` compared label for label with
open3d's ``cluster_dbscan`` (a dev dependency; the serving install has no open3d), the real
gripper geometry through the filters' ``points_between_fingers``, and the live service over HTTP.
"""

from __future__ import annotations

import httpx
import numpy as np
import pytest
from helpers.server import json_request
from multigrasp.cloud import assemble
from multigrasp.detect import DetectOptions, propose
from multigrasp.filters import cloud_collision, points_between_fingers
from multigrasp.gen import Candidates
from multigrasp.gripper import load_gripper
from multigrasp.segments import SegmentOptions, multi_object, segment, segments_held
from multigrasp.testing.scenes import TABLE_PLANE, Box, two_camera_scene

SPEC = load_gripper()
PINCHER = SPEC.type_index("pincher")
# two thin upright boxes side by side, 7 cm apart: both fit between the open fingers of one hand
A = Box((-0.05, 0.0, 0.04), (0.015, 0.03, 0.04))
B = Box((0.05, 0.0, 0.04), (0.015, 0.03, 0.04))
DOWN_X = np.array([[1.0, 0, 0], [0, -1, 0], [0, 0, -1]])  # approach straight down, closing along world x
DOWN_Y = np.array([[0.0, 1, 0], [1, 0, 0], [0, 0, -1]])  # approach straight down, closing along world y


@pytest.fixture(scope="module")
def two_boxes():
    # 320×240 at the full camera's focal length: the same point density, a request under the test server's limits
    clouds, poses = two_camera_scene(objects=(A, B), width=320, height=240, noise=0.0005, seed=3)
    scene = assemble(clouds, poses, table=TABLE_PLANE, voxel_size=0.003)
    return clouds, poses, scene


def _cands(*frames):
    pos = np.array([p for p, _ in frames], float)
    rot = np.array([r for _, r in frames], float)
    return Candidates(pos, rot, np.zeros(len(pos), np.int64))


def test_dbscan_finds_the_two_boxes_and_gives_the_same_labels_every_time(two_boxes):
    _, _, scene = two_boxes
    labels = segment(scene.points)
    ids = np.unique(labels[labels >= 0])
    assert len(ids) == 2
    # each segment is one box: every point of a segment lies on one side of x = 0
    for s in ids:
        x = scene.points[labels == s, 0]
        assert np.all(x < 0) or np.all(x > 0)
    assert (labels < 0).mean() < 0.01  # a rendered surface is core points, not noise
    for _ in range(5):
        np.testing.assert_array_equal(segment(scene.points), labels)


def open3d_labels(points: np.ndarray, eps: float, min_points: int) -> np.ndarray:
    import open3d as o3d

    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.ascontiguousarray(points, np.float64)))
    return np.asarray(cloud.cluster_dbscan(eps=eps, min_points=min_points, print_progress=False), np.int64)


def test_labels_are_open3ds_on_the_scene(two_boxes):
    _, _, scene = two_boxes
    for eps, min_points in ((0.01, 10), (0.006, 12), (0.02, 40)):
        ours = segment(scene.points, SegmentOptions(eps=eps, min_points=min_points))
        np.testing.assert_array_equal(ours, open3d_labels(scene.points, eps, min_points))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_labels_are_open3ds_on_random_clusters_with_noise_and_shared_border_points(seed):
    """Blobs close enough that border points sit between two clusters, sparse noise, points
    in random order: every label (cluster numbering, border assignment, noise) is open3d's."""
    rng = np.random.default_rng(seed)
    centres = rng.uniform(-0.1, 0.1, (6, 3))
    blobs = [c + rng.normal(0, 0.008, (rng.integers(50, 400), 3)) for c in centres]
    points = np.concatenate([*blobs, rng.uniform(-0.15, 0.15, (300, 3))])
    points = points[rng.permutation(len(points))]
    for eps, min_points in ((0.01, 10), (0.015, 5), (0.005, 3), (0.03, 1)):
        ours = segment(points, SegmentOptions(eps=eps, min_points=min_points))
        theirs = open3d_labels(points, eps, min_points)
        np.testing.assert_array_equal(ours, theirs)
    assert len(np.unique(theirs)) > 1


def test_no_points_and_all_noise():
    assert segment(np.zeros((0, 3))).shape == (0,)
    far = np.arange(30, dtype=float)[:, None] * [1.0, 0, 0]  # 1 m apart: no point has a neighbour
    np.testing.assert_array_equal(segment(far), np.full(30, -1))


def test_a_pincher_straddling_both_boxes_is_rejected_and_one_on_a_single_box_is_kept(two_boxes):
    _, _, scene = two_boxes
    pts = scene.points
    labels = segment(pts)
    top = A.center[2] + A.half[2]
    straddle = ([0.0, 0.0, top], DOWN_X)  # centred in the gap, closing across both boxes
    single = ([A.center[0], 0.0, top], DOWN_Y)  # on box A's top, closing along it
    cands = _cands(straddle, single)
    on_a, on_b = pts[pts[:, 0] < 0], pts[pts[:, 0] > 0]
    in_a = points_between_fingers(on_a, cands, SPEC)[:, PINCHER]
    in_b = points_between_fingers(on_b, cands, SPEC)[:, PINCHER]
    # the set-up is what it says: the straddler's closing volume holds both boxes, without the
    # open fingers touching either (so only the new filter can reject it); the single grasp
    # holds box A and nothing of B
    assert in_a[0] > 0 and in_b[0] > 0
    assert not cloud_collision(pts, cands, SPEC)[0, PINCHER]
    assert in_a[1] >= SPEC.min_points_between_fingers and in_b[1] == 0
    held = segments_held(pts, labels, cands, SPEC)
    assert held[0, PINCHER] == 2 and held[1, PINCHER] == 1
    rejected = multi_object(pts, labels, cands, SPEC)
    assert rejected[0, PINCHER] and not rejected[1, PINCHER]
    # only the examined rows are judged
    assert not multi_object(pts, labels, cands, SPEC, rows=np.array([1])).any()


def test_the_option_filters_in_the_pipeline_and_reports_counts(two_boxes):
    clouds, poses, _ = two_boxes
    base = DetectOptions(table=TABLE_PLANE, num_candidates=200, seed=1)
    off = propose(clouds, poses, base, SPEC)
    on = propose(
        clouds,
        poses,
        DetectOptions(table=TABLE_PLANE, num_candidates=200, seed=1, segments=SegmentOptions()),
        SPEC,
    )
    assert "after_segments" not in off.counts and "segments_ms" not in off.timings
    assert on.counts["segments"] == 2
    assert on.counts["after_scene"] == off.counts["after_scene"]  # same candidates, same paper filters
    assert on.counts["after_segments"] == int(on.mask.sum()) < on.counts["after_scene"]
    assert on.timings["segments_ms"] > 0 and on.timings["filters_ms"] >= on.timings["segments_ms"]
    # exactly the pairs whose volume holds both boxes were removed
    pts = on.scene.points
    a = points_between_fingers(pts[pts[:, 0] < 0], on.candidates, SPEC) > 0
    b = points_between_fingers(pts[pts[:, 0] > 0], on.candidates, SPEC) > 0
    np.testing.assert_array_equal(on.mask, off.mask & ~(a & b))


def test_bad_segment_parameters_name_the_field():
    from multigrasp.errors import InputError

    with pytest.raises(InputError) as e:
        SegmentOptions(eps=0.0).validated()
    assert e.value.field == "segments.eps"
    with pytest.raises(InputError) as e:
        SegmentOptions(min_points=0).validated()
    assert e.value.field == "segments.min_points"


# ---- over HTTP ------------------------------------------------------------------------------------
def _straddlers(grasps: list[dict], points: np.ndarray) -> int:
    """Returned grasps whose closing volume holds points of both boxes (the real geometry)."""
    if not grasps:
        return 0
    rot = np.array([np.c_[g["closing"], g["axis"], g["approach"]] for g in grasps])
    cands = Candidates(np.array([g["contact_point"] for g in grasps]), rot, np.zeros(len(grasps), np.int64))
    types = np.array([g["type_index"] for g in grasps])
    rows = np.arange(len(grasps))
    a = points_between_fingers(points[points[:, 0] < 0], cands, SPEC)[rows, types] > 0
    b = points_between_fingers(points[points[:, 0] > 0], cands, SPEC)[rows, types] > 0
    return int((a & b).sum())


def test_over_http_segments_on_returns_no_grasp_that_holds_both_boxes(server, two_boxes):
    from multigrasp_client import GraspClient

    clouds, poses, scene = two_boxes  # the server assembles the same cloud: same table, same voxels
    ask = {"table": TABLE_PLANE, "num_candidates": 200, "top_k": 10000, "seed": 1, "ranking": "per_type"}
    ask["max_scored"] = 0  # whole lists compared: every feasible candidate scored
    with GraspClient(server.url, timeout=120) as client:
        off = client.detect(clouds, poses, **ask).raw
        on = client.detect(clouds, poses, segments=True, **ask).raw
        tuned = client.detect(clouds, poses, segments={"eps": 0.012, "min_points": 8}, **ask).raw
    assert _straddlers(off["grasps"], scene.points) > 0  # without the option such grasps come back
    assert _straddlers(on["grasps"], scene.points) == 0
    assert _straddlers(tuned["grasps"], scene.points) == 0
    c = on["counts"]
    assert c["segments"] == 2 and c["after_segments"] < c["after_scene"] == off["counts"]["after_scene"]
    assert len(on["grasps"]) == c["after_types"] and "segments" in on["timings_ms"]
    assert "after_segments" not in off["counts"]
    # what it keeps is what it had, less the straddlers (the probabilities may move a little: the
    # crops' resampling phases depend on which candidates are cropped)
    before = {(g["candidate_index"], g["type"]) for g in off["grasps"]}
    after = {(g["candidate_index"], g["type"]) for g in on["grasps"]}
    assert after < before and len(before - after) == off["counts"]["after_types"] - c["after_types"]


@pytest.mark.parametrize(
    ("segments", "field"),
    [
        ({"eps": 0}, "segments.eps"),
        ({"eps": 0.5}, "segments.eps"),
        ({"min_points": 0}, "segments.min_points"),
        ({"eps": 0.01, "minpoints": 5}, "segments.minpoints"),
        ("yes please", "segments"),
    ],
)
def test_bad_segments_options_get_a_422_naming_the_field(server, scene, segments, field):
    r = httpx.post(f"{server.url}/grasps", json=json_request(scene, segments=segments), timeout=60)
    assert r.status_code == 422, r.text
    assert r.json()["error"]["field"] == field
